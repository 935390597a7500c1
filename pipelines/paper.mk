# make paper: the study. Six initial thicknesses, states weekly 22 -> 40 GW,
# surfaces zoomed by both BLL models, GI and SPANGY per state, the study's
# table and figures in $(R). `make paper HI="2.48" GA="22 26 29"` narrows it;
# `make -j2 paper` runs two thicknesses side by side; an interrupted run
# resumes where it stopped (every file is written atomically).
# Layout: $(W)/Hi<h>-s<spacing>/GA<g>/{state.vtu, surface-wang.vtu, surface-tallinen.vtu,
# gi.json, spangy.json, spangy-band6.json, seconds.txt}. The volume fit uses one thickness
# (VOL_HI): volume-fit takes one sample per GA and set, and the volume
# barely depends on Hi (within 0.1% at 22 GW).
include pipelines/common.mk
PIPELINE := paper
.DEFAULT_GOAL := all

HI     ?= 0.74 1.48 1.98 2.48 2.98 5.96
GA     ?= 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40
VOL_HI ?= 2.48
MORPHO_GA ?= 29 32 34 36 40
W      ?= build/work/paper$(brain_suffix)
include pipelines/lock.mk
R      ?= results/paper$(brain_suffix)
Q      := --quiet --force
# THREADS=n: --threads n for mesh-prep, grow and spangy (empty: the tools'
# default). The sbatch array recipe sets it from SLURM_CPUS_PER_TASK
# (scripts/slurm/paper-array.sbatch); with EXEC=slurm each job gets it anyway.
THREADS ?=
T      := $(if $(THREADS),--threads $(THREADS))
# SPANGY twice per state (docs/design.md section 5.8): spangy.json with the
# study's N = 1500 (tables table.*, folding_power.md), and spangy-band6.json
# with N chosen from the surface (--eigenpairs band6: band 6 covered up to
# 2048 lambda_1 on every surface; tables table-band6.*,
# folding_power-band6.md). At N = 1500 lambda_1500 / lambda_1 is 977-1065 on
# the default brain (P1 eigenvalues converge from above), so band 6 (from
# 1024 lambda_1) is missing on fine surfaces and a sliver on coarse ones
# (results/paper/SPANGY_N.md).
SPANGY_OPTS ?= --eigenpairs 1500
SPANGY_BAND6_OPTS ?= --eigenpairs band6

# A BRAIN tet mesh is remeshed from its boundary (mesh-prep --remesh; a
# surface is meshed anyway), so every run has the spacing its folder names.
# Mesh resolution per thickness: surface spacing a = Hi / CORTEX_ELEMENTS
# (model units, 1 unit = 59 mm), i.e. CORTEX_ELEMENTS elements across the
# initial cortex, clamped to [SPACING_MIN, SPACING_MAX]: below SPACING_MIN
# the run does not fit this machine's budget, above SPACING_MAX the surface
# is too coarse to show folds. The ratio comes from the speed-versus-accuracy
# study (results/convergence/README.md); SPACING_<hi> overrides one
# thickness. Each run lives in a folder named by its spacing, so a change of
# resolution starts afresh and never mixes meshes.
CORTEX_ELEMENTS ?= 1.35
SPACING_MIN ?= 0.022
SPACING_MAX ?= 0.06
spacing_rule = $(shell awk -v h=$(1) -v r=$(CORTEX_ELEMENTS) -v lo=$(SPACING_MIN) -v hi=$(SPACING_MAX) \
  'BEGIN { a = h / 59 / r; if (a < lo) a = lo; if (a > hi) a = hi; printf "%.4g", a }')
spacing = $(or $(SPACING_$(1)),$(call spacing_rule,$(1)))
# Slurm job names (EXEC=slurm, pipelines/common.mk): foldkit[-brain]-Hi<h>-<step>
job := foldkit$(brain_suffix)
# Hi<h>-s<a>/GA<g> -> Hi<h>-spangy-<g> (Hi<h>-spangy<2>-<g> with a suffix <2>, e.g. -band6)
spangy_job = $(firstword $(subst -s, ,$(dir $(1))))-spangy$(2)-$(patsubst GA%,%,$(notdir $(1)))
# Run folder of a thickness
run = $(W)/Hi$(1)-s$(call spacing,$(1))

define hi_rules
$(call run,$(1))/GA$(firstword $(GA))/state.vtu: $(BIN)/mesh-prep $(brain_prereq)
	@mkdir -p $$(@D)
	@$(call step,Hi $(1): mesh-prep $(BRAIN_LABEL) (surface spacing $(call spacing,$(1))))
	@$(call heavy,$(job)-Hi$(1)-mesh-prep,mesh-prep,$(call spacing,$(1))) /usr/bin/time -f "%e" -o $$(@D)/seconds.txt $(BIN)/mesh-prep $(brain_args) $(if $(BRAIN),--remesh) --surface-spacing $(call spacing,$(1)) $(T) $(Q) -o $$@
endef

define grow_rule
$(call run,$(1))/GA$(3)/state.vtu: $(call run,$(1))/GA$(2)/state.vtu $(BIN)/grow
	@mkdir -p $$(@D)
	@$(call step,Hi $(1): grow $(2) -> $(3) GW)
	@$(call heavy,$(job)-Hi$(1)-grow-$(2)-$(3),grow,$$<) /usr/bin/time -f "%e" -o $$(@D)/seconds.txt $(BIN)/grow $$< --to-ga $(3) --thickness-mm $(1) $(T) $(Q) -o $$@
endef

$(foreach h,$(HI),$(eval $(call hi_rules,$(h))))
$(foreach h,$(HI),$(foreach p,$(call pairs,$(GA)),$(eval $(call grow_rule,$(h),$(word 1,$(subst :, ,$(p))),$(word 2,$(subst :, ,$(p)))))))

%/surface-wang.vtu: %/state.vtu $(BIN)/surface-extract
	@$(BIN)/surface-extract $< --bll-model wang $(Q) -o $@
%/surface-tallinen.vtu: %/state.vtu $(BIN)/surface-extract
	@$(BIN)/surface-extract $< --bll-model tallinen $(Q) -o $@
%/gi.json: %/surface-wang.vtu $(BIN)/gi
	@$(BIN)/gi $< $(Q) -o $@
%/spangy.json: %/surface-wang.vtu $(BIN)/spangy
	@$(call step,spangy $(*:$(W)/%=%))
	@$(call heavy,$(job)-$(call spangy_job,$(*:$(W)/%=%)),spangy,$<) $(BIN)/spangy $< $(SPANGY_OPTS) $(T) $(Q) -o $@
%/spangy-band6.json: %/surface-wang.vtu $(BIN)/spangy
	@echo "[paper] spangy band6 $(*:$(W)/%=%)"
	@$(call heavy,$(job)-$(call spangy_job,$(*:$(W)/%=%),-band6),spangy,$<) $(BIN)/spangy $< $(SPANGY_BAND6_OPTS) $(T) $(Q) -o $@
# One scale for every picture (0.17 mm per pixel), so growth shows.
%/lateral.png: %/surface-wang.vtu $(BIN)/render
	@$(BIN)/render $< --view lateral --width 720 --height 480 --fixed-scale 0.17 $(Q) -o $@

dirs      := $(foreach h,$(HI),$(foreach g,$(GA),$(call run,$(h))/GA$(g)))
rows      := $(foreach h,$(HI),$(foreach g,$(GA),$(h),$(call run,$(h))/GA$(g)/surface-wang.vtu,$(call run,$(h))/GA$(g)/gi.json,$(call run,$(h))/GA$(g)/spangy.json))
rows_band6 := $(subst /spangy.json,/spangy-band6.json,$(rows))
measures  := $(foreach d,$(dirs),$(d)/surface-wang.vtu $(d)/gi.json $(d)/spangy.json $(d)/spangy-band6.json)
vol_wang  := $(foreach h,$(filter $(VOL_HI),$(HI)),$(foreach g,$(GA),$(call run,$(h))/GA$(g)/surface-wang.vtu))
vol_tall  := $(vol_wang:%-wang.vtu=%-tallinen.vtu)
morpho    := $(foreach h,$(HI),$(foreach g,$(filter $(MORPHO_GA),$(GA)),$(call run,$(h))/GA$(g)/lateral.png))

all: $(R)/table.csv $(R)/folding_power.md $(R)/table-band6.csv $(R)/folding_power-band6.md \
     $(R)/volume_fit.json $(R)/morphology.png $(R)/runtimes.csv \
     $(R)/gi.png $(R)/b6_power.png $(R)/folding_power.png $(R)/folding_power-band6.png $(R)/summary.json
	@cat $(R)/folding_power.md $(R)/folding_power-band6.md

$(R)/table.csv $(R)/folding_power.md &: $(measures) $(BIN)/study-table
	@mkdir -p $(R)
	@$(BIN)/study-table $(rows) $(Q) --csv $(R)/table.csv --markdown $(R)/table.md.tmp --folding-table $(R)/folding_power.md.tmp > /dev/null
	@for f in table folding_power; do { echo "Brain: $(BRAIN_LABEL)"; echo; cat $(R)/$$f.md.tmp; } > $(R)/$$f.md && rm $(R)/$$f.md.tmp; done

# The same tables from the surface-chosen N (spangy-band6.json).
$(R)/table-band6.csv $(R)/folding_power-band6.md &: $(measures) $(BIN)/study-table
	@mkdir -p $(R)
	@$(BIN)/study-table $(rows_band6) $(Q) --csv $(R)/table-band6.csv --markdown $(R)/table-band6.md.tmp --folding-table $(R)/folding_power-band6.md.tmp > /dev/null
	@for f in table-band6 folding_power-band6; do { echo "Brain: $(BRAIN_LABEL); SPANGY N chosen per surface (--eigenpairs band6: band 6 up to 2048 lambda_1)"; echo; cat $(R)/$$f.md.tmp; } > $(R)/$$f.md && rm $(R)/$$f.md.tmp; done

$(R)/volume_fit.json: $(vol_wang) $(vol_tall) $(BIN)/volume-fit
	@mkdir -p $(R)
	@$(BIN)/volume-fit --set wang $(vol_wang) --set tallinen $(vol_tall) --chart $(R)/volume.png $(Q) -o $@

$(R)/morphology.png: $(morpho) $(BIN)/montage
	@mkdir -p $(R)
	@$(BIN)/montage $(morpho) --columns $(words $(filter $(MORPHO_GA),$(GA))) \
	  $(foreach h,$(HI),--row-label "Hi $(h) mm") $(foreach g,$(filter $(MORPHO_GA),$(GA)),--col-label "GA $(g)") \
	  --title "Lateral view, Wang BLL zoom, same scale" $(Q) -o $@

plot = gnuplot -e "table='$(or $(5),$(R)/table.csv)'; out='$(1)'; col=$(2); ylab='$(3)'; his='$(HI)'; logy=$(4)" pipelines/plots/by_thickness.gp
$(R)/gi.png: $(R)/table.csv pipelines/plots/by_thickness.gp
	@$(call plot,$@.tmp.png,6,3D gyrification index,0) && mv $@.tmp.png $@
$(R)/b6_power.png: $(R)/table.csv pipelines/plots/by_thickness.gp
	@$(call plot,$@.tmp.png,13,B6 power,1) && mv $@.tmp.png $@
$(R)/folding_power.png: $(R)/table.csv pipelines/plots/by_thickness.gp
	@$(call plot,$@.tmp.png,14,folding power B4+B5+B6,1) && mv $@.tmp.png $@
$(R)/folding_power-band6.png: $(R)/table-band6.csv pipelines/plots/by_thickness.gp
	@$(call plot,$@.tmp.png,14,folding power B4+B5+B6 (N per surface; band 6 to 2048 l1),1,$(R)/table-band6.csv) && mv $@.tmp.png $@

$(R)/runtimes.csv: $(foreach d,$(dirs),$(d)/state.vtu)
	@mkdir -p $(R)
	@{ echo "Hi_mm,GA,seconds"; for h in $(HI); do for g in $(GA); do \
	   echo "$$h,$$g,$$(tail -n1 $(W)/Hi$$h-s$$(echo $(foreach h,$(HI),$(h):$(call spacing,$(h))) | tr ' ' '\n' | grep "^$$h:" | cut -d: -f2)/GA$$g/seconds.txt)"; done; done; } > $@.tmp && mv $@.tmp $@

$(R)/summary.json: $(R)/table.csv $(R)/runtimes.csv $(R)/volume_fit.json pipelines/paper/summary.sh
	@pipelines/paper/summary.sh $(R)/table.csv $(R)/runtimes.csv $(R)/volume_fit.json \
	  "$(foreach h,$(HI),$(h):$(call spacing,$(h)))" > $@.tmp && mv $@.tmp $@

# States and their measures only (no tables): for running a subset of HI
# side by side with other makes.
measures: $(measures) $(morpho)

.PHONY: all measures

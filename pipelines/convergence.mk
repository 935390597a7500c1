# make -f pipelines/convergence.mk BIN=$(pwd)/build/bin
# Growth simulation: accuracy against cost (issue 7). The default brain grown
# 22 -> 29 -> 34 GW over a grid of surface spacings for three initial
# thicknesses (2.48 mm, thin 1.48, thick 5.96), and, on one mesh, over
# --dt-scale and --density (mass scaling). Every run is measured at 29 and
# 34 GW (Wang BLL surface: volume, GI, SPANGY band powers) and compared with
# the finest spacing of its thickness. Runs use one thread each (make -j2 runs
# two side by side); the cost is CPU seconds of mesh-prep and grow (user +
# sys, steadier than wall time on a shared machine; for a one-thread run they
# are its wall time on a quiet machine).
# Layout: $(W)/<case>/{GA22,GA29,GA34}.vtu, prep.time, grow<ga>.time,
# grow<ga>.json (grow --report), surf<ga>.vtu, gi<ga>.json, spangy<ga>.json,
# table.csv (study-table rows), run.json; $(R)/runs.csv collects them.
include pipelines/common.mk
PIPELINE := convergence
.DEFAULT_GOAL := all

# SET=fine: the issue-13 ladder instead of the issue-7 grid: finer spacings
# at the largest step the grid justifies (dt-scale 3, with grow's adaptive
# sub-steps where a fold snaps through), and the two finest dt-scale 1
# meshes to check that step; results in results/convergence/fine.
SET ?= grid
ifeq ($(SET),fine)
W ?= build/work/convergence-fine
R ?= results/convergence/fine
else
W ?= build/work/convergence
R ?= results/convergence
endif
include pipelines/lock.mk
Q := --quiet --force --threads 1
SPANGY_OPTS ?= --eigenpairs 1500
COLLECT := pipelines/convergence/collect.sh

# The ladder of issue 13 is measured at 29, 32 and 34 GW (29 -> 32 -> 34
# chains to the bytes of 29 -> 34); the issue-7 grid at 29 and 34.
# FROM34: the state the last segment starts from.
ifeq ($(SET),fine)
MEASURED_GA := 29 32 34
FROM34 := 32
else
MEASURED_GA := 29 34
FROM34 := 29
endif

# case name -> Hi (mm), surface spacing (model units), dt-scale, density.
# s<spacing>: spacing ladder; *_dt<x>, *_rho<x>: variations on the 0.05 mesh.
LADDER_2.48 ?= 0.08 0.065 0.05 0.04 0.032 0.027 0.022
LADDER_1.48 ?= 0.05 0.04 0.032 0.027 0.022
LADDER_5.96 ?= 0.08 0.065 0.05 0.04 0.032
DT_SCALES   ?= 0.5 1.5 2 3
DENSITIES   ?= 0.0025 0.04 0.16
VARY_SPACING ?= 0.05

# Runs that stop with grow's blow-up error (a result: see README.md and
# failures.txt) are left out of the collection; the finest Hi 2.48 mm mesh
# then runs at half the time step (FINE_EXTRA).
FAILED     ?= H2.48_s0.022
FINE_EXTRA ?= H2.48_s0.022_dt0.5
ladder_cases = $(foreach s,$(LADDER_$(1)),H$(1)_s$(s))
FINE_DT ?= 3
FINE_LADDER_2.48 ?= 0.032 0.027 0.022 0.018 0.015
FINE_HI ?= 2.48
FINE_DT1 ?= H2.48_s0.027 H2.48_s0.022
# FINE_HC (mm): a contact distance fixed in the model's length instead of
# 0.2 a (grow --contact-distance-mm; cases H<hi>_s<spacing>_dt<x>_hc<mm>).
FINE_HC ?=
fine_cases = $(foreach s,$(FINE_LADDER_$(1)),H$(1)_s$(s)_dt$(FINE_DT)$(if $(FINE_HC),_hc$(FINE_HC)))
ifeq ($(SET),fine)
CASES := $(foreach h,$(FINE_HI),$(call fine_cases,$(h))) $(FINE_DT1)
else
CASES := $(filter-out $(FAILED),$(call ladder_cases,2.48) \
  $(foreach d,$(DT_SCALES),H2.48_s$(VARY_SPACING)_dt$(d)) \
  $(foreach r,$(DENSITIES),H2.48_s$(VARY_SPACING)_rho$(r)) \
  $(call ladder_cases,1.48) $(call ladder_cases,5.96)) $(FINE_EXTRA)
endif

# Fields of a case name: H<hi>_s<spacing>[_dt<x>|_rho<x>]
hi_of      = $(patsubst H%,%,$(word 1,$(subst _, ,$(1))))
spacing_of = $(patsubst s%,%,$(word 2,$(subst _, ,$(1))))
var_of     = $(word 3,$(subst _, ,$(1)))
dt_of      = $(or $(patsubst dt%,%,$(filter dt%,$(call var_of,$(1)))),1)
rho_of     = $(or $(patsubst rho%,%,$(filter rho%,$(call var_of,$(1)))),0.01)
hc_of      = $(patsubst hc%,%,$(filter hc%,$(subst _, ,$(1))))
hc_opt     = $(if $(call hc_of,$(1)),--contact-distance-mm $(call hc_of,$(1)))
TIME = /usr/bin/time -f "%e %U %S" -o

define case_rules
$(W)/$(1)/GA22.vtu: $(BIN)/mesh-prep
	@mkdir -p $$(@D)
	@$(call step,$(1): mesh-prep (surface spacing $(call spacing_of,$(1))))
	@$(TIME) $$(@D)/prep.time $(BIN)/mesh-prep --surface-spacing $(call spacing_of,$(1)) $(Q) -o $$@
$(W)/$(1)/GA29.vtu: $(W)/$(1)/GA22.vtu $(BIN)/grow
	@$(call step,$(1): grow 22 -> 29 GW)
	@$(TIME) $$(@D)/grow29.time $(BIN)/grow $$< --to-ga 29 --thickness-mm $(call hi_of,$(1)) \
	  --dt-scale $(call dt_of,$(1)) --density $(call rho_of,$(1)) $(call hc_opt,$(1)) --report $$(@D)/grow29.json $(Q) -o $$@
$(W)/$(1)/GA32.vtu: $(W)/$(1)/GA29.vtu $(BIN)/grow
	@$(call step,$(1): grow 29 -> 32 GW)
	@$(TIME) $$(@D)/grow32.time $(BIN)/grow $$< --to-ga 32 --report $$(@D)/grow32.json $(Q) -o $$@
$(W)/$(1)/GA34.vtu: $(W)/$(1)/GA$(FROM34).vtu $(BIN)/grow
	@$(call step,$(1): grow $(FROM34) -> 34 GW)
	@$(TIME) $$(@D)/grow34.time $(BIN)/grow $$< --to-ga 34 --report $$(@D)/grow34.json $(Q) -o $$@
$(W)/$(1)/table.csv: $(foreach g,$(MEASURED_GA),$(W)/$(1)/surf$(g).vtu $(W)/$(1)/gi$(g).json $(W)/$(1)/spangy$(g).json) $(BIN)/study-table
	@$(BIN)/study-table $(foreach g,$(MEASURED_GA),$(call hi_of,$(1)),$(W)/$(1)/surf$(g).vtu,$(W)/$(1)/gi$(g).json,$(W)/$(1)/spangy$(g).json) \
	  --csv $$@ $(Q) > /dev/null
$(W)/$(1)/run.json: $(W)/$(1)/table.csv $(W)/$(1)/GA34.vtu pipelines/convergence/run_json.sh
	@pipelines/convergence/run_json.sh $(W)/$(1) $(1) $(call hi_of,$(1)) $(call spacing_of,$(1)) \
	  $(call dt_of,$(1)) $(call rho_of,$(1)) $(call hc_of,$(1)) > $$@.tmp && mv $$@.tmp $$@
endef
$(foreach c,$(CASES),$(eval $(call case_rules,$(c))))

$(W)/%/surf29.vtu: $(W)/%/GA29.vtu $(BIN)/surface-extract
	@$(BIN)/surface-extract $< --bll-model wang $(Q) -o $@
$(W)/%/surf32.vtu: $(W)/%/GA32.vtu $(BIN)/surface-extract
	@$(BIN)/surface-extract $< --bll-model wang $(Q) -o $@
$(W)/%/gi32.json: $(W)/%/surf32.vtu $(BIN)/gi
	@$(BIN)/gi $< $(Q) -o $@
$(W)/%/spangy32.json: $(W)/%/surf32.vtu $(BIN)/spangy
	@$(BIN)/spangy $< $(SPANGY_OPTS) $(Q) -o $@
$(W)/%/surf34.vtu: $(W)/%/GA34.vtu $(BIN)/surface-extract
	@$(BIN)/surface-extract $< --bll-model wang $(Q) -o $@
$(W)/%/gi29.json: $(W)/%/surf29.vtu $(BIN)/gi
	@$(BIN)/gi $< $(Q) -o $@
$(W)/%/gi34.json: $(W)/%/surf34.vtu $(BIN)/gi
	@$(BIN)/gi $< $(Q) -o $@
$(W)/%/spangy29.json: $(W)/%/surf29.vtu $(BIN)/spangy
	@$(BIN)/spangy $< $(SPANGY_OPTS) $(Q) -o $@
$(W)/%/spangy34.json: $(W)/%/surf34.vtu $(BIN)/spangy
	@$(BIN)/spangy $< $(SPANGY_OPTS) $(Q) -o $@

ifeq ($(SET),fine)
all: $(R)/runs.csv $(R)/convergence.md $(R)/richardson.md results/convergence/speed_accuracy.png
else
all: $(R)/runs.csv $(R)/convergence.md $(R)/ladder_GA34.png $(R)/richardson.md
endif

$(R)/runs.csv: $(CASES:%=$(W)/%/run.json) $(COLLECT)
	@mkdir -p $(R)
	@VARY=$(VARY_SPACING) $(COLLECT) $(CASES:%=$(W)/%/run.json) > $@.tmp && mv $@.tmp $@

# Error against cost of every option (issue 13): both grids of the default
# brain against one best estimate per measure, and the slab's element study.
ifeq ($(SET),fine)
SLAB_TABLE := results/validation/elements_table.tsv
results/convergence/speed_accuracy.png: results/convergence/runs.csv $(R)/runs.csv $(SLAB_TABLE) \
    pipelines/convergence/speed_accuracy.sh pipelines/convergence/speed_accuracy.gp $(BIN)/richardson
	@pipelines/convergence/speed_accuracy.sh $(BIN) results/convergence/runs.csv $(R)/runs.csv $(SLAB_TABLE) $@
endif

$(R)/convergence.md: $(R)/runs.csv pipelines/convergence/table.sh
	@VARY=$(VARY_SPACING) pipelines/convergence/table.sh $(R)/runs.csv > $@.tmp && mv $@.tmp $@

# Order of convergence, extrapolated value and GCI of every spacing ladder.
$(R)/richardson.md: $(R)/runs.csv pipelines/convergence/richardson.sh $(BIN)/richardson
	@pipelines/convergence/richardson.sh $(BIN) $(R)/runs.csv > $@.tmp && mv $@.tmp $@

# Fold positions: the Hi 2.48 mm ladder at 34 GW side by side, one scale.
LADDER_CASES := $(filter-out $(FAILED),$(call ladder_cases,2.48)) $(FINE_EXTRA)
LADDER_PNGS := $(LADDER_CASES:%=$(W)/%/lateral34.png)
$(R)/ladder_GA34.png: $(LADDER_PNGS) $(BIN)/montage
	@$(BIN)/montage $(LADDER_PNGS) --columns 4 $(foreach c,$(LADDER_CASES),--label "$(subst _, ,$(c))") \
	  --title "Hi 2.48 mm at 34 GW, lateral view: surface spacing ladder" $(Q) -o $@
$(W)/%/lateral34.png: $(W)/%/surf34.vtu $(BIN)/render
	@$(BIN)/render $< --view lateral --width 640 --height 420 --fixed-scale 0.25 $(Q) -o $@

runs: $(CASES:%=$(W)/%/run.json)

.PHONY: all runs

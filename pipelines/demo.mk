# make demo: the built-in default brain at a coarse resolution (mesh-prep's
# default spacing 0.05: Hi/a = 0.86), one thickness, 22 -> 34 GW in
# segments, measured at every GA. States go to $(W), tables, charts and
# pictures to $(R); both default to the untracked build/ tree, so a run never
# dirties the clone. The curated copy in results/demo is refreshed only on
# purpose: `make demo-results` (R=results/demo).
include pipelines/common.mk
PIPELINE := demo
.DEFAULT_GOAL := all

HI        ?= 2.48
GA        ?= 22 24 26 28 29 30 32 34
PICTURES  ?= 22 29 32 34
W         ?= build/work/demo$(brain_suffix)
include pipelines/lock.mk
R         ?= build/demo$(brain_suffix)
PREP_OPTS ?=
# --dt-scale 3: on this mesh (spacing 0.05) the measures at 29 and 34 GW
# agree with dt-scale 0.5 and 1 within 0.1% at a third of the cost, and the
# stable limit there is about 11 (results/convergence/README.md,
# results/stability/grow.md).
GROW_OPTS ?= --dt-scale 3
SPANGY_OPTS ?= --eigenpairs 1500
Q         := --quiet --force
# Slurm job names (EXEC=slurm, pipelines/common.mk): foldkit-demo[-brain]-<step>
job       := foldkit-demo$(brain_suffix)
# $(call opt_value,--opt,WORDS): the word after --opt in WORDS (for the
# mesh-prep estimate: its --surface-spacing, mesh-prep's default 0.05 else)
opt_value = $(if $(filter $(1),$(firstword $(2))),$(word 2,$(2)),$(if $(2),$(call opt_value,$(1),$(wordlist 2,999,$(2)))))

STATES   := $(GA:%=$(W)/state-GA%.vtu)
SURFACES := $(GA:%=$(W)/surface-GA%.vtu)
GIS      := $(GA:%=$(W)/gi-GA%.json)
SPECTRA  := $(GA:%=$(W)/spangy-GA%.json)
PNGS     := $(PICTURES:%=$(R)/surface-GA%.png)

all: $(R)/table.md $(R)/volume_fit.json $(PNGS) $(R)/brain.txt $(W)/series.pvd
	@cat $(R)/table.txt

$(R)/brain.txt: $(brain_prereq)
	@mkdir -p $(@D)
	@echo "brain: $(BRAIN_LABEL)$(if $(BRAIN_OPTS),; mesh-prep options $(BRAIN_OPTS))" > $@

$(W)/state-GA$(firstword $(GA)).vtu: $(BIN)/mesh-prep $(brain_prereq)
	@mkdir -p $(@D)
	@$(call step,mesh-prep: $(BRAIN_LABEL) at GA $(firstword $(GA)))
	@$(call heavy,$(job)-mesh-prep,mesh-prep,$(or $(call opt_value,--surface-spacing,$(PREP_OPTS)),0.05)) $(BIN)/mesh-prep $(brain_args) $(PREP_OPTS) $(Q) -o $@

define grow_rule
$(W)/state-GA$(2).vtu: $(W)/state-GA$(1).vtu $(BIN)/grow
	@$(call step,grow $(1) -> $(2) GW (Hi $(HI) mm))
	@$(call heavy,$(job)-grow-$(1)-$(2),grow,$$<) $(BIN)/grow $$< --to-ga $(2) --thickness-mm $(HI) $(GROW_OPTS) $(Q) -o $$@
endef
$(foreach p,$(call pairs,$(GA)),$(eval $(call grow_rule,$(word 1,$(subst :, ,$(p))),$(word 2,$(subst :, ,$(p))))))

$(W)/surface-GA%.vtu: $(W)/state-GA%.vtu $(BIN)/surface-extract
	@$(call step,surface-extract GA $*)
	@$(BIN)/surface-extract $< $(Q) -o $@

$(W)/gi-GA%.json: $(W)/surface-GA%.vtu $(BIN)/gi
	@$(BIN)/gi $< $(Q) -o $@

$(W)/spangy-GA%.json: $(W)/surface-GA%.vtu $(BIN)/spangy
	@$(call step,spangy GA $*)
	@$(call heavy,$(job)-spangy-$*,spangy,$<) $(BIN)/spangy $< $(SPANGY_OPTS) $(Q) -o $@

$(R)/surface-GA%.png: $(W)/surface-GA%.vtu $(BIN)/render
	@mkdir -p $(@D)
	@$(BIN)/render $< --view lateral $(Q) -o $@

$(R)/volume_fit.json: $(SURFACES) $(BIN)/volume-fit
	@mkdir -p $(@D)
	@$(call step,volume-fit)
	@$(BIN)/volume-fit $(SURFACES) --chart $(R)/volume.png $(Q) -o $@

# ParaView time series over GA (open it in ParaView and press play); file=
# paths are relative to the .pvd, which sits beside the surfaces in $(W), so
# the curated copy in results/demo (make demo-results) never holds a dangling one.
$(W)/series.pvd: $(SURFACES) $(BIN)/series
	@mkdir -p $(@D)
	@$(BIN)/series $(SURFACES) $(Q) -o $@

$(R)/table.md: $(SURFACES) $(GIS) $(SPECTRA) $(BIN)/study-table
	@mkdir -p $(@D)
	@$(BIN)/study-table $(foreach g,$(GA),$(HI),$(W)/surface-GA$(g).vtu,$(W)/gi-GA$(g).json,$(W)/spangy-GA$(g).json) \
	  $(Q) --markdown $@.tmp --csv $(R)/table.csv > $(R)/table.txt.tmp
	@{ echo "Brain: $(BRAIN_LABEL)"; echo; cat $@.tmp; } > $@ && rm $@.tmp
	@{ echo "brain: $(BRAIN_LABEL)"; cat $(R)/table.txt.tmp; } > $(R)/table.txt && rm $(R)/table.txt.tmp

.PHONY: all

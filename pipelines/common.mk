# Shared by the pipeline fragments: tool paths, and the rule template that
# chains grow segments GA_1 -> GA_2 -> ... one file per state.
BIN ?= $(abspath build/bin)
.DELETE_ON_ERROR:
.PRECIOUS: %.vtu %.json %.png %.txt %.csv %.md
.SUFFIXES:

# Consecutive pairs of a list: $(call pairs,22 24 26) -> 22:24 24:26
pairs = $(join $(filter-out $(lastword $(1)),$(1)),$(addprefix :,$(wordlist 2,999,$(1))))

# The reference brain. Empty: the built-in default brain. Otherwise a closed
# surface (.gii .vtu .vtk .stl .off), meshed by mesh-prep, or a tet mesh
# (.mesh, tet .vtu), used as is. It is a prerequisite of the first state, so
# editing the file rebuilds the run; run and result folders carry its name,
# so two brains never share a folder. BRAIN_OPTS: extra mesh-prep options
# for it (e.g. --hemispheres 2 --midplane-axis x for a whole RAS brain).
BRAIN      ?=
BRAIN_OPTS ?=
ifneq ($(BRAIN),)
ifeq ($(wildcard $(BRAIN)),)
$(error BRAIN=$(BRAIN): no such file)
endif
endif
BRAIN_NAME  := $(if $(BRAIN),$(basename $(notdir $(BRAIN))),default)
BRAIN_LABEL := $(if $(BRAIN),$(BRAIN_NAME) ($(abspath $(BRAIN))),built-in default brain)
# Suffix of run and result folders: none for the built-in brain.
brain_suffix := $(if $(BRAIN),-$(BRAIN_NAME))
brain_prereq := $(if $(BRAIN),$(abspath $(BRAIN)))
brain_args   := $(if $(BRAIN),$(abspath $(BRAIN)) $(BRAIN_OPTS))

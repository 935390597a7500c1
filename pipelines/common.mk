# Shared by the pipeline fragments: tool paths, and the rule template that
# chains grow segments GA_1 -> GA_2 -> ... one file per state.
BIN ?= $(abspath build/bin)
.DELETE_ON_ERROR:
.PRECIOUS: %.vtu %.json %.png %.txt %.csv %.md
.SUFFIXES:

# Consecutive pairs of a list: $(call pairs,22 24 26) -> 22:24 24:26
pairs = $(join $(filter-out $(lastword $(1)),$(1)),$(addprefix :,$(wordlist 2,999,$(1))))

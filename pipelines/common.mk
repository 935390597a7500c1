# Shared by the pipeline fragments: tool paths, and the rule template that
# chains grow segments GA_1 -> GA_2 -> ... one file per state.
BIN ?= $(abspath build/bin)
.DELETE_ON_ERROR:
.PRECIOUS: %.vtu %.json %.png %.txt %.csv %.md
.SUFFIXES:

# Where the heavy steps run. EXEC empty or local: here, as plain commands.
# EXEC=slurm: each heavy recipe (mesh-prep, each grow segment, spangy) runs
# as one Slurm job through scripts/slurm/run.sh, while Make keeps the DAG:
# `make -j8 ... EXEC=slurm` keeps up to eight jobs in the queue. The job
# gets CPUs and memory from the step's size (rules in run.sh, figures in
# docs/design.md section 8) and the tool --threads $SLURM_CPUS_PER_TASK;
# the job's exit status is the recipe's, so a failure stops Make (and
# .DELETE_ON_ERROR applies) and rerunning the same command resumes.
#   RETRIES=n         resubmit a job that Slurm cancelled, preempted or lost
#                     up to n times (a failure of the tool itself is final)
#   SLURM_SUBMIT      srun (default: output streams here) or sbatch (sbatch
#                     --wait, output in $(SLURM_LOGS)/<job>.out)
#   SLURM_OPTS        extra srun/sbatch options, e.g. "--partition long --time 8:00:00"
#   SLURM_MAX_CPUS    cap on the CPUs of one job (8)
#   SLURM_CPUS_<kind>, SLURM_MEM_<kind> (MiB): override the estimate of one
#                     kind: mesh-prep, grow or spangy
#   SLURM_LOGS        folder of job logs and status files ($(W)/slurm)
# $(call heavy,JOB-NAME,KIND,ESTIMATE-INPUT) prefixes a recipe's command;
# it is empty when local, so local recipes run exactly as before.
EXEC           ?=
RETRIES        ?= 0
SLURM_SUBMIT   ?= srun
SLURM_OPTS     ?=
SLURM_MAX_CPUS ?= 8
SLURM_LOGS     ?= $(W)/slurm
FOLDKIT_ROOT   := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
ifeq ($(EXEC),slurm)
heavy = $(FOLDKIT_ROOT)/scripts/slurm/run.sh --name $(1) --estimate $(2) --input $(3) \
  $(if $(SLURM_CPUS_$(2)),--cpus $(SLURM_CPUS_$(2))) $(if $(SLURM_MEM_$(2)),--mem-mb $(SLURM_MEM_$(2))) \
  --max-cpus $(SLURM_MAX_CPUS) --retries $(RETRIES) --submit $(SLURM_SUBMIT) --logs $(SLURM_LOGS) \
  $(if $(SLURM_OPTS),--opts '$(SLURM_OPTS)') --
else ifeq ($(filter-out local,$(EXEC)),)
heavy =
else
$(error EXEC=$(EXEC): use EXEC=slurm, or EXEC=local (the default))
endif

# $(call step,LABEL) prints a step's line: "[PIPELINE k/N, elapsed, ETA]
# LABEL" under scripts/pipeline.sh (make demo, make paper), "[PIPELINE]
# LABEL" when the fragment is run by make -f directly (scripts/progress.sh).
# PIPELINE: the fragment's name, set by each fragment.
step = $(FOLDKIT_ROOT)/scripts/progress.sh step $(PIPELINE) '$(1)'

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

# Included by every pipeline after its work folder W is set: takes an
# exclusive lock on W for the lifetime of this make (scripts/pipeline-lock.sh),
# so a second pipeline started on the same work folder stops at once with a
# clear message instead of racing the first one's files. A make started by
# the locked one (same W, FOLDKIT_LOCKED_W in its environment) already holds it.
# PIPELINE_LOCK_NAME narrows the lock to a part of W: the Slurm array tasks
# (scripts/slurm/paper-array.sbatch) each write one thickness's folders of a
# shared W and lock only "Hi<h>".
ifneq ($(FOLDKIT_LOCKED_W),$(abspath $(W)))
foldkit_lock := $(shell $(FOLDKIT_ROOT)/scripts/pipeline-lock.sh $(abspath $(W)) $$PPID $(or $(PIPELINE_LOCK_NAME),all))
ifneq ($(foldkit_lock),locked)
$(error work folder $(abspath $(W)) is in use by another pipeline ($(foldkit_lock)); wait for it to finish or choose another W=)
endif
export FOLDKIT_LOCKED_W := $(abspath $(W))
endif

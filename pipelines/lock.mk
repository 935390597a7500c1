# Included by every pipeline after its work folder W is set: takes an
# exclusive lock on W for the lifetime of this make (scripts/pipeline-lock.sh),
# so a second pipeline started on the same work folder stops at once with a
# clear message instead of racing the first one's files. A make started by
# the locked one (same W, FOLDKIT_LOCKED_W in its environment) already holds it.
ifneq ($(FOLDKIT_LOCKED_W),$(abspath $(W)))
foldkit_lock := $(shell $(FOLDKIT_ROOT)/scripts/pipeline-lock.sh $(abspath $(W)) $$PPID)
ifneq ($(foldkit_lock),locked)
$(error work folder $(abspath $(W)) is in use by another pipeline ($(foldkit_lock)); wait for it to finish or choose another W=)
endif
export FOLDKIT_LOCKED_W := $(abspath $(W))
endif

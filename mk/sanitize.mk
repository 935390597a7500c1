# Sanitizer builds (docs/design.md section 6). Included at the top of the
# Makefile, before BUILD and OPT get their defaults, so that
#   make test SANITIZE=address,undefined   builds into build-asan and runs the suite
#   make tests-build SANITIZE=thread       builds into build-tsan (clang + libomp)
# keep their objects apart from the release build. Variables only: the targets
# that use them (test-asan-unit, test-tsan) are in mk/sanitize-targets.mk.
comma := ,
ifneq ($(SANITIZE),)
  ifeq ($(SANITIZE),address,undefined)
    BUILD ?= build-asan
  else ifeq ($(SANITIZE),thread)
    BUILD ?= build-tsan
  else
    BUILD ?= build-san-$(subst $(comma),-,$(SANITIZE))
  endif
  # ThreadSanitizer only understands OpenMP's synchronisation through LLVM's
  # libomp and its Archer tool (OMP_TOOL_LIBRARIES=libarcher.so at run time);
  # GCC's libgomp is not instrumented and every barrier would be reported.
  ifneq ($(filter thread,$(subst $(comma), ,$(SANITIZE))),)
    ifeq ($(origin CXX),default)
      CXX := clang++
    endif
    # The sources' GCC-only pragmas (-Wmaybe-uninitialized around Eigen's
    # AVX-512 code) are unknown to clang; it would warn of each.
    SAN_WARN := -Wno-unknown-warning-option
  endif
  # -O1 keeps the suite's run time reasonable and the stacks readable; every
  # finding aborts (no recovery), so a test that trips one fails.
  OPT ?= -O1 -g -fno-omit-frame-pointer -march=native -DNDEBUG \
         -fsanitize=$(SANITIZE) -fno-sanitize-recover=all $(SAN_WARN)
endif

# Sanitizer test targets (docs/design.md section 6); the variables are in
# mk/sanitize.mk.
#   make test SANITIZE=address,undefined   the whole suite under ASan+UBSan (build-asan)
#   make test-asan-unit                    the unit tests only, under ASan+UBSan (CI)
#   make test-tsan                         grow's OpenMP loops and spangy's threads and
#                                          workers under ThreadSanitizer (build-tsan)
.PHONY: units-build test-asan-unit test-tsan tsan-build

units-build: $(UNITS)

test-asan-unit:
	@$(MAKE) --no-print-directory SANITIZE=address,undefined -j$(JOBS) units-build
	@BUILD=build-asan tests/run.sh unit

# The ThreadSanitizer build holds grow and spangy only, linked from the
# library files they use: the closure of their includes
# (scripts/lib-sources.sh, as make demo does), so a file they come to use is
# in without editing a list here, and CGAL (whose compile under clang and
# TSan is the longest of all and runs no threads of ours) stays out. Computed
# in the thread build only (the script takes seconds). The inputs of the
# check are made with the release tools in build/bin.
TSAN_TOOLS := grow spangy
ifeq ($(SANITIZE),thread)
  TSAN_LIB_SRC := $(shell scripts/lib-sources.sh $(TSAN_TOOLS:%=tools/%.cpp))
endif
TSAN_LIBA := $(BUILD)/libfoldkit-tsan.a

$(TSAN_LIBA): $(TSAN_LIB_SRC:%.cpp=$(BUILD)/%.o)
	@rm -f $@ && ar rcs $@ $^

$(BUILD)/tsan-bin/%: $(BUILD)/tools/%.o $(MAIN_OBJ) $(TSAN_LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(MAIN_OBJ) $(TSAN_LIBA) $(LDLIBS) -o $@

tsan-build: $(TSAN_TOOLS:%=$(BUILD)/tsan-bin/%)

test-tsan:
	@$(MAKE) --no-print-directory SANITIZE=thread -j$(JOBS) tsan-build
	@TSAN_BIN=build-tsan/tsan-bin tests/tsan/run.sh

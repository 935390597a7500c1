# libFuzzer targets (tests/fuzz/fuzz_*.cpp, one per reader; docs/design.md
# section 6). Built with clang, -fsanitize=fuzzer,address,undefined, into
# their own folder, from the library files the readers need (no CGAL).
#   make fuzz FUZZ_SECONDS=60   build, write the seed corpora, run every target 60 s
#   make fuzz-build             build the targets and the seed writer only
# Corpora grow in $(FUZZ_BUILD)/corpus/<target>; crashes land in
# $(FUZZ_BUILD)/findings/<target>/. scripts/fuzz-run.sh does the running,
# scripts/fuzz-campaign.sh the long campaign (results/fuzz).
FUZZ_BUILD   ?= build-fuzz
FUZZ_CXX     ?= clang++
FUZZ_SECONDS ?= 60
# The campaign (scripts/fuzz-campaign.sh) builds a second flavour with
# FUZZ_SAN set to UBSan alone and FUZZ_OPT -O2 in its own FUZZ_BUILD: 3 to 13
# times the executions per second, and its corpus is replayed through this
# ASan+UBSan build afterwards (docs/design.md section 6).
FUZZ_SAN     ?= -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_OPT     ?= -O1
FUZZ_FLAGS   := -std=c++20 $(FUZZ_OPT) -g -fno-omit-frame-pointer -Wall -Wextra -Wno-unknown-pragmas \
                -Wno-source-uses-openmp -MMD -MP $(FUZZ_SAN)
FUZZ_CPPFLAGS := -Ilib -Itests -isystem /usr/include/eigen3 -DFOLDKIT_VERSION='"$(VERSION)"'
# The files the readers and the checks reach (the include closure of
# tests/fuzz/*.cpp, plus the format files behind io/formats.hpp).
FUZZ_LIB_SRC := lib/core/atomic_file.cpp lib/core/text_tokens.cpp lib/core/provenance.cpp \
                $(filter-out lib/io/state_io.cpp lib/io/pvd_collection.cpp lib/io/read_surface.cpp, \
                  $(wildcard lib/io/*.cpp)) \
                lib/mesh/mesh.cpp lib/mesh/orientation.cpp lib/mesh/boundary.cpp \
                lib/mesh/edge_topology.cpp lib/mesh/icosphere.cpp lib/mesh/surface_measures.cpp \
                lib/compare/json_compare.cpp lib/compare/json_document.cpp \
                lib/render/png_read.cpp lib/render/png_write.cpp lib/measure/volume_fit.cpp \
                lib/measure/polyfit.cpp lib/model/growth_schedule.cpp
FUZZ_LIB_OBJ := $(FUZZ_LIB_SRC:%.cpp=$(FUZZ_BUILD)/%.o)
FUZZ_LIBA    := $(FUZZ_BUILD)/libfoldkit-fuzz.a
FUZZ_TARGETS := $(patsubst tests/fuzz/fuzz_%.cpp,%,$(filter-out tests/fuzz/fuzz_seeds.cpp,\
                  $(wildcard tests/fuzz/fuzz_*.cpp)))
FUZZ_BINS    := $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/bin/fuzz_%)
FUZZ_LDLIBS  := -lgsl -lgslcblas -lz

.PHONY: fuzz fuzz-build fuzz-list
.SECONDARY: $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/tests/fuzz/fuzz_%.o)

# The library objects carry coverage instrumentation but no libFuzzer main.
$(FUZZ_BUILD)/lib/%.o: lib/%.cpp
	@mkdir -p $(@D)
	@echo "CXX(fuzz) $<"
	@$(FUZZ_CXX) $(FUZZ_CPPFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_BUILD)/tests/fuzz/%.o: tests/fuzz/%.cpp
	@mkdir -p $(@D)
	@echo "CXX(fuzz) $<"
	@$(FUZZ_CXX) $(FUZZ_CPPFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_LIBA): $(FUZZ_LIB_OBJ)
	@rm -f $@ && ar rcs $@ $^

$(FUZZ_BUILD)/bin/fuzz_%: $(FUZZ_BUILD)/tests/fuzz/fuzz_%.o $(FUZZ_LIBA)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_FLAGS) -fsanitize=fuzzer $< $(FUZZ_LIBA) $(FUZZ_LDLIBS) -o $@

# The seed writer is an ordinary program (its own main, no libFuzzer).
$(FUZZ_BUILD)/bin/fuzz_seeds: $(FUZZ_BUILD)/tests/fuzz/fuzz_seeds.o $(FUZZ_LIBA)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link $< $(FUZZ_LIBA) $(FUZZ_LDLIBS) -o $@

fuzz-build: $(FUZZ_BINS) $(FUZZ_BUILD)/bin/fuzz_seeds

fuzz-list:
	@echo $(FUZZ_TARGETS)

fuzz: fuzz-build
	@FUZZ_BUILD=$(FUZZ_BUILD) scripts/fuzz-run.sh time $(FUZZ_SECONDS) $(FUZZ_TARGETS)

-include $(FUZZ_LIB_OBJ:.o=.d) $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/tests/fuzz/fuzz_%.d) $(FUZZ_BUILD)/tests/fuzz/fuzz_seeds.d

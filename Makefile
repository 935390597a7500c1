# foldkit: top-level build. GNU Make only; every tool in tools/ becomes build/bin/<tool>.
#   make            build every tool
#   make demo       build the tools it needs, run pipelines/demo.mk on the built-in
#                   default brain (into build/demo)
#   make test       unit tests, golden and failure tests (prints "N passed, N failed")
#   make bench      benchmarks (Google Benchmark + whole-pipeline timings)
#   make paper      the study (pipelines/paper.mk)
# Override OPT for a debug build: make OPT="-O0 -g".

# SANITIZE=address,undefined|thread: a sanitizer build in its own folder.
include mk/sanitize.mk

CXX      ?= g++
OPT      ?= -O3 -march=native -DNDEBUG
CXXFLAGS ?= $(OPT)
BUILD    ?= build
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
# The version every output records (lib/core/provenance.hpp): git describe of
# this clone; "unknown" when not built from a git clone (e.g. a tarball).
VERSION  := $(or $(shell [ -e .git ] && git describe --always --dirty 2>/dev/null),unknown)

override CXXFLAGS += -std=c++20 -Wall -Wextra -fopenmp -MMD -MP
override CPPFLAGS += -Ilib -isystem /usr/include/eigen3 -DFOLDKIT_VERSION='"$(VERSION)"'
LDLIBS   := -lgsl -lgslcblas -larpack -lcholmod -lz -lgmp -lmpfr -fopenmp

# lib/<layer>/*.cpp (docs/design.md section 1); tool_main.cpp holds main()
# and is linked into the tools only.
MAIN_SRC := lib/core/tool_main.cpp
MAIN_OBJ := $(BUILD)/lib/core/tool_main.o
LIB_SRC  := $(filter-out $(MAIN_SRC),$(wildcard lib/*/*.cpp))
LIB_OBJ  := $(LIB_SRC:%.cpp=$(BUILD)/%.o)
LIBA     := $(BUILD)/libfoldkit.a
TOOLS    := $(basename $(notdir $(wildcard tools/*.cpp)))
BINS     := $(TOOLS:%=$(BUILD)/bin/%)
TOOL_OBJ := $(TOOLS:%=$(BUILD)/tools/%.o)
# Test fixtures (tests/support): linked into unit tests and benchmarks, never
# into the product library.
SUPPORT_OBJ := $(patsubst %.cpp,$(BUILD)/%.o,$(wildcard tests/support/*.cpp))
UNIT_SRC := $(wildcard tests/unit/*.cpp)
UNITS    := $(UNIT_SRC:tests/unit/%.cpp=$(BUILD)/unit/%)
UNIT_OBJ := $(UNIT_SRC:%.cpp=$(BUILD)/%.o)
BENCH_SRC:= $(wildcard tests/bench/*.cpp)
BENCHES  := $(BENCH_SRC:tests/bench/%.cpp=$(BUILD)/bench/%)
BENCH_OBJ:= $(BENCH_SRC:%.cpp=$(BUILD)/%.o)
# make demo builds only the tools pipelines/demo.mk runs (every $(BIN)/<tool>
# it or common.mk names) and the library objects they need
# (scripts/lib-sources.sh, the closure of their includes), into an archive
# of its own so that the full $(LIBA) never lacks an object: 9 of 17 tools,
# 67 of 86 library objects (results/demo/BUILD.md). Recursive (=):
# evaluated only by make demo.
DEMO_TOOLS    = $(sort $(patsubst $$(BIN)/%,%,$(shell grep -ho '$$(BIN)/[a-z0-9-]*' pipelines/demo.mk pipelines/common.mk)))
DEMO_LIB_SRC  = $(shell scripts/lib-sources.sh $(DEMO_TOOLS:%=tools/%.cpp))
# The CGAL files, slowest first (compile CPU in results/demo/BUILD.md): listed
# first, make -j2 starts them first, so that the 160 s tetrahedralise.o runs
# beside the rest of the build instead of alone at its end.
DEMO_SLOW_SRC = lib/meshing/tetrahedralise.cpp lib/measure/convex_hull_area.cpp \
                lib/mesh/check_closed_surface.cpp lib/model/extract_surface.cpp \
                lib/meshing/distance_to_surface.cpp lib/meshing/mesh_prep.cpp
DEMO_LIB_ORDER = $(foreach f,$(DEMO_SLOW_SRC),$(filter $(f),$(DEMO_LIB_SRC))) $(filter-out $(DEMO_SLOW_SRC),$(DEMO_LIB_SRC))
# `$(call timed,WHAT) COMMAND`: runs COMMAND and prints its wall and CPU time
# (user + sys, the figure that stays put on a loaded machine).
timed = /usr/bin/time -f "[demo] $(1): %e s wall, %U s user + %S s sys CPU"

.PHONY: all tools tests-build test bench bench-ci demo demo-tools demo-results paper deps clean format check-layers
.DELETE_ON_ERROR:
# The objects of tools, tests and benchmarks are built by chained pattern
# rules, which make would otherwise treat as intermediate and delete after
# linking (so the next make recompiled them all). Keep them.
.SECONDARY: $(TOOL_OBJ) $(MAIN_OBJ) $(UNIT_OBJ) $(BENCH_OBJ) $(SUPPORT_OBJ)

all: tools
tools: $(BINS)
tests-build: $(BINS) $(UNITS)

$(BUILD)/%.o: %.cpp
	@mkdir -p $(@D)
	@echo "CXX $<"
	@scripts/compile.sh $@ $< $(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

# Tests and benchmarks reach their fixtures as "support/...".
$(BUILD)/tests/%.o: override CPPFLAGS += -Itests

# spangy's shift-invert solves: CHOLMOD's simplicial LDL^T solves about twice as
# fast as Eigen's SimplicialLDLT on a 41k-vertex cortex (lib/spectral/sparse_ldlt.hpp).
$(BUILD)/lib/spectral/sparse_ldlt.o: override CPPFLAGS += -DFOLDKIT_CHOLMOD=1

# GCC 12 false positives at -O3: -Wrestrict on std::string concatenation
# (GCC bug 105329) and -Wmaybe-uninitialized inside Eigen's AVX-512 packet
# reductions. Silenced for these two files only.
$(BUILD)/lib/compare/mesh_compare.o: override CXXFLAGS += -Wno-restrict
$(BUILD)/lib/measure/volume_fit.o: override CXXFLAGS += -Wno-maybe-uninitialized

# Version stamp: $(BUILD)/version.txt is rewritten only when $(VERSION)
# changes, and only provenance.o (which bakes it in) depends on it; the object
# is removed then, because scripts/compile.sh skips an object newer than
# every file of its .d (which cannot list version.txt).
$(shell mkdir -p $(BUILD) && [ "$$(cat $(BUILD)/version.txt 2>/dev/null)" = '$(VERSION)' ] || { echo '$(VERSION)' > $(BUILD)/version.txt; rm -f $(BUILD)/lib/core/provenance.o; })
$(BUILD)/lib/core/provenance.o: $(BUILD)/version.txt
# The force passes, one object per instruction set, chosen at run time
# (lib/model/force_passes.hpp, core/simd_path.hpp): each resets -march so
# that the choice does not depend on OPT (a generic-x86-64 build still gets
# its AVX2 and AVX-512 code, a -march=native build still its scalar one).
$(BUILD)/lib/model/force_passes_scalar.o: override CXXFLAGS += -march=x86-64 -mtune=generic -fno-tree-vectorize
$(BUILD)/lib/model/force_passes_avx2.o: override CXXFLAGS += -march=x86-64-v3 -mtune=generic
$(BUILD)/lib/model/force_passes_avx512.o: override CXXFLAGS += -march=x86-64-v4 -mtune=generic -mprefer-vector-width=512

$(LIBA): $(LIB_OBJ)
	@flock $@.lock sh -c 'rm -f $@.tmp && ar rcs $@.tmp $^ && mv $@.tmp $@'

$(BUILD)/bin/%: $(BUILD)/tools/%.o $(MAIN_OBJ) $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(MAIN_OBJ) $(LIBA) $(LDLIBS) -o $@

$(BUILD)/unit/%: $(BUILD)/tests/unit/%.o $(SUPPORT_OBJ) $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(SUPPORT_OBJ) $(LIBA) -lgtest -lgtest_main -pthread $(LDLIBS) -o $@

$(BUILD)/bench/%: $(BUILD)/tests/bench/%.o $(SUPPORT_OBJ) $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(SUPPORT_OBJ) $(LIBA) -lbenchmark -pthread $(LDLIBS) -o $@

deps:
	@scripts/deps.sh test

# Packages first (a fresh machine has none of them), then build, then run.
test:
	@scripts/deps.sh test
	@$(MAKE) --no-print-directory -j$(JOBS) tests-build
	@BUILD=$(BUILD) tests/run.sh

bench:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) $(BINS) $(BENCHES)
	@BUILD=$(BUILD) tests/bench/run.sh

# Figures for CI's log (tests/bench/ci_figures.sh): a measurement, not a test.
bench-ci:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/bench/bench_grow
	@BUILD=$(BUILD) tests/bench/ci_figures.sh

# Only the tools the demo runs, from their own archive (see DEMO_TOOLS).
demo-tools:
	@$(MAKE) --no-print-directory -j$(JOBS) LIB_SRC="$(DEMO_LIB_ORDER)" \
	  LIBA=$(BUILD)/libfoldkit-demo.a $(DEMO_TOOLS:%=$(BUILD)/bin/%)

# Build and pipeline are timed apart: a first run's time is mostly the build.
demo:
	@scripts/deps.sh
	@$(call timed,build) $(MAKE) --no-print-directory demo-tools
	+@$(call timed,pipeline) env MAKE="$(MAKE)" scripts/pipeline.sh pipelines/demo.mk BIN=$(abspath $(BUILD)/bin)

# Refreshes the curated copy in results/demo (tracked) from the same run.
demo-results:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) tools
	+@MAKE="$(MAKE)" scripts/pipeline.sh pipelines/demo.mk BIN=$(abspath $(BUILD)/bin) R=results/demo

paper:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) tools
	+@MAKE="$(MAKE)" scripts/pipeline.sh pipelines/paper.mk BIN=$(abspath $(BUILD)/bin)

format:
	clang-format -i lib/*/*.hpp lib/*/*.cpp tools/*.cpp tests/unit/*.cpp tests/unit/*.hpp tests/support/*.[ch]pp tests/bench/*.cpp

# The include graph against the layer order (also run by make test).
check-layers:
	@scripts/check-layers.sh

clean:
	rm -rf $(BUILD)

-include $(LIB_OBJ:.o=.d) $(TOOL_OBJ:.o=.d) $(MAIN_OBJ:.o=.d) $(UNIT_OBJ:.o=.d) $(BENCH_OBJ:.o=.d) $(SUPPORT_OBJ:.o=.d)

# Fuzz targets (make fuzz) and the sanitizer test targets, kept apart from
# the build rules above.
include mk/fuzz.mk mk/sanitize-targets.mk

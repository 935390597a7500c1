# foldkit: top-level build. GNU Make only; every tool in tools/ becomes build/bin/<tool>.
#   make            build every tool
#   make demo       run pipelines/demo.mk on the built-in default brain
#   make test       unit tests, golden and failure tests (prints "N passed, N failed")
#   make bench      benchmarks (Google Benchmark + whole-pipeline timings)
#   make paper      the study (pipelines/paper.mk)
# Override OPT for a debug build: make OPT="-O0 -g".

CXX      ?= g++
OPT      ?= -O3 -march=native -DNDEBUG
CXXFLAGS ?= $(OPT)
BUILD    ?= build
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
VERSION  := $(shell git describe --always --dirty 2>/dev/null || echo unknown)

override CXXFLAGS += -std=c++20 -Wall -Wextra -fopenmp -MMD -MP
override CPPFLAGS += -Ilib -isystem /usr/include/eigen3 -DFOLDKIT_VERSION='"$(VERSION)"'
LDLIBS   := -lgsl -lgslcblas -larpack -lcholmod -lz -lgmp -lmpfr -fopenmp

LIB_SRC  := $(filter-out lib/tool_main.cpp,$(wildcard lib/*.cpp))
LIB_OBJ  := $(LIB_SRC:%.cpp=$(BUILD)/%.o)
LIBA     := $(BUILD)/libfoldkit.a
TOOLS    := $(basename $(notdir $(wildcard tools/*.cpp)))
BINS     := $(TOOLS:%=$(BUILD)/bin/%)
UNIT_SRC := $(wildcard tests/unit/*.cpp)
UNITS    := $(UNIT_SRC:tests/unit/%.cpp=$(BUILD)/unit/%)
BENCH_SRC:= $(wildcard tests/bench/*.cpp)
BENCHES  := $(BENCH_SRC:tests/bench/%.cpp=$(BUILD)/bench/%)

.PHONY: all tools tests-build test bench demo paper deps clean format
.DELETE_ON_ERROR:

all: tools
tools: $(BINS)
tests-build: $(BINS) $(UNITS)

$(BUILD)/%.o: %.cpp
	@mkdir -p $(@D)
	@echo "CXX $<"
	@scripts/compile.sh $@ $< $(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

# spangy's shift-invert solves: CHOLMOD's supernodal LDL^T is 2.5x faster per
# solve than Eigen's simplicial one on a 41k-vertex cortex (lib/sparse_ldlt.cpp).
$(BUILD)/lib/sparse_ldlt.o: override CPPFLAGS += -DFOLDKIT_CHOLMOD=1

# GCC 12 false positives at -O3: -Wrestrict on std::string concatenation
# (GCC bug 105329) and -Wmaybe-uninitialized inside Eigen's AVX-512 packet
# reductions. Silenced for these two files only.
$(BUILD)/lib/mesh_compare.o: override CXXFLAGS += -Wno-restrict
$(BUILD)/lib/volume_fit.o: override CXXFLAGS += -Wno-maybe-uninitialized

$(LIBA): $(LIB_OBJ)
	@flock $@.lock sh -c 'rm -f $@.tmp && ar rcs $@.tmp $^ && mv $@.tmp $@'

$(BUILD)/bin/%: $(BUILD)/tools/%.o $(BUILD)/lib/tool_main.o $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(BUILD)/lib/tool_main.o $(LIBA) $(LDLIBS) -o $@

$(BUILD)/unit/%: $(BUILD)/tests/unit/%.o $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(LIBA) -lgtest -lgtest_main -pthread $(LDLIBS) -o $@

$(BUILD)/bench/%: $(BUILD)/tests/bench/%.o $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(LIBA) -lbenchmark -pthread $(LDLIBS) -o $@

deps:
	@scripts/deps.sh

# Packages first (a fresh machine has none of them), then build, then run.
test:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) tests-build
	@BUILD=$(BUILD) tests/run.sh

bench:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) $(BINS) $(BENCHES)
	@BUILD=$(BUILD) tests/bench/run.sh

demo:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) tools
	@$(MAKE) --no-print-directory -f pipelines/demo.mk BIN=$(abspath $(BUILD)/bin)

paper:
	@scripts/deps.sh
	@$(MAKE) --no-print-directory -j$(JOBS) tools
	@$(MAKE) --no-print-directory -f pipelines/paper.mk BIN=$(abspath $(BUILD)/bin)

format:
	clang-format -i lib/*.hpp lib/*.cpp tools/*.cpp tests/unit/*.cpp tests/bench/*.cpp

clean:
	rm -rf $(BUILD)

-include $(LIB_OBJ:.o=.d) $(BINS:$(BUILD)/bin/%=$(BUILD)/tools/%.d) $(UNITS:$(BUILD)/unit/%=$(BUILD)/tests/unit/%.d) $(BUILD)/lib/tool_main.d $(BENCHES:$(BUILD)/bench/%=$(BUILD)/tests/bench/%.d)

# make -f pipelines/spangy_accuracy.mk BIN=$(pwd)/build/bin
# SPANGY accuracy against cost (issue 7): eigen-solve time and errors against
# the number N of eigenpairs and the mesh resolution, on unit icospheres
# (eigenvalues against l(l+1)), icospheres with a Y_16 bump at subdivisions
# 3..6 (band power against its first-order value and the finest mesh), the
# slam example surface and lh.gii (band powers against the largest N run).
# Runs are serial (one spangy at a time, 2 threads): timings are wall clock
# beside CPU seconds. Existing run files are kept, so an interrupted grid
# resumes; delete $(W) to measure afresh. A failed spangy run is a result
# too: its message goes to $(R)/spangy_accuracy.failures.txt.
include pipelines/common.mk
.NOTPARALLEL:

SHARED ?= $(abspath ../shared)
W      ?= build/work/spangy_accuracy
include pipelines/lock.mk
R      ?= results/convergence
REPS   ?= 1
# Headline runs repeated for medians.
HEAD_REPS ?= 3
RUN    := pipelines/spangy_accuracy/run.sh

# N per unit icosphere subdivision: squares, so lambda_(N-1) closes the
# multiplet l = sqrt(N) - 1; 26 gives lambda_25 of spectra.md's table.
ICO_N_2 ?= 26 100
ICO_N_3 ?= 26 100 400
ICO_N_4 ?= 26 100 400 900 1600
ICO_N_5 ?= 100 400 900
ICO_N_6 ?= 100 400
ICO_S   := 2 3 4 5 6
# Bump r = 1 + E Y_L0: L(L+1) = 272 lies in B4 (128..512 for lambda_1 = 2);
# N = 600 reaches lambda = 600, so B4 is complete on every mesh. E small so
# that H - 1 stays within +-0.08 (first order theory within a few %); no
# z-score clipping (Y_L0 peaks at the poles at z = 4: clipping would cut the
# bump's power by an amount that depends on which vertices sit there).
BUMP_L  ?= 16
BUMP_E  ?= 0.0005
BUMP_S  ?= 3 4 5 6
BUMP_N  ?= 600
SLAM_N  ?= 100 200 400 800 1200 1800 2000 2300
LH_N    ?= 500 1000 2500
HEAD_N  ?= 1500

BUMP := bump-l$(BUMP_L)-e$(BUMP_E)
STAMPS := $(ICO_S:%=$(W)/ico-s%.done) $(BUMP_S:%=$(W)/$(BUMP)-s%.done) \
          $(W)/slam_example_mesh.done $(W)/lh.done

all: $(R)/spangy_accuracy.png $(R)/spangy_accuracy.csv $(R)/spangy_accuracy.failures.txt

$(W)/ico-s%.vtu: $(BIN)/shape-gen
	@mkdir -p $(@D)
	$(BIN)/shape-gen -q -f icosphere --subdivisions $* -o $@
$(W)/$(BUMP)-s%.vtu: $(BIN)/shape-gen
	@mkdir -p $(@D)
	$(BIN)/shape-gen -q -f icosphere --subdivisions $* --bump-l $(BUMP_L) \
	  --bump-amplitude $(BUMP_E) -o $@

$(W)/ico-s%.done: $(W)/ico-s%.vtu $(BIN)/spangy $(RUN)
	$(RUN) $(BIN) ico-s$* $< $(W)/runs $(REPS) $(ICO_N_$*) || true
	@touch $@
$(W)/$(BUMP)-s%.done: $(W)/$(BUMP)-s%.vtu $(BIN)/spangy $(RUN)
	SPANGY_OPTS=--no-clip $(RUN) $(BIN) $(BUMP)-s$* $< $(W)/runs $(REPS) $(BUMP_N) || true
	@touch $@
$(W)/slam_example_mesh.done: $(SHARED)/data/slam_example_mesh.gii $(BIN)/spangy $(RUN)
	$(RUN) $(BIN) slam_example_mesh $< $(W)/runs $(REPS) $(SLAM_N) || true
	$(RUN) $(BIN) slam_example_mesh $< $(W)/runs $(HEAD_REPS) $(HEAD_N) || true
	@touch $@
$(W)/lh.done: $(SHARED)/data/lh.gii $(BIN)/spangy $(RUN)
	$(RUN) $(BIN) lh $< $(W)/runs $(REPS) $(LH_N) || true
	$(RUN) $(BIN) lh $< $(W)/runs $(HEAD_REPS) $(HEAD_N) || true
	@touch $@

$(R)/spangy_accuracy.csv: $(STAMPS) pipelines/spangy_accuracy/collect.jq
	@mkdir -p $(@D)
	jq -s -r -f pipelines/spangy_accuracy/collect.jq $(W)/runs/*.json > $@.tmp
	@mv $@.tmp $@

$(R)/spangy_accuracy.failures.txt: $(R)/spangy_accuracy.csv
	@for f in $(W)/runs/*.failed; do [ -e "$$f" ] || continue; \
	  printf '%s: ' "$$(basename $$f .failed)"; cat "$$f"; done > $@.tmp
	@mv $@.tmp $@

$(R)/spangy_accuracy.png: $(R)/spangy_accuracy.csv pipelines/spangy_accuracy/plot.gp
	gnuplot -e "csv='$<'; out='$@.tmp'" pipelines/spangy_accuracy/plot.gp
	@mv $@.tmp $@

.PHONY: all

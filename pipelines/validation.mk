# make -f pipelines/validation.mk BIN=$(pwd)/build/bin
# Validation of the growth model on the simplest scene (issue 7): a slab with
# a growing top film (scene-slab), grown by grow with the brain's code path,
# measured by wrinkle-measure after each of NSEG chained segments.
#   stiff film, mu_f/mu_s = 10 and 30: wrinkle wavelength and onset strain
#     against the thin-film results; equal stiffness: creasing strain.
# Film mu_f = --mu-grey = 1 (K = 5 as the brain), substrate --mu-white = mu_f/r.
# h = 0.04 model units = 4 cells of 0.01 (--thickness-mm 2.36 = 59 h). Growth
# normal y: the film grows in x and z, so the constraints give the uniaxial
# plane-strain compression of the analytic results (README.md explains).
# Runs are serial, 1 thread each; states go to $(W) (not committed).
include pipelines/common.mk
.NOTPARALLEL:

W   ?= build/work/validation
include pipelines/lock.mk
R   ?= results/validation
RUN := pipelines/validation/run_case.sh
COMMON_GROW := --thickening-mm 0 --mu-grey 1

# case: NSEG T_END "scene options" "grow options"
r10_ARGS := 40 1.0 "--nx 240 --nz 40 --spacing 0.01 --amplitude 1e-4 --growth-normal y" \
  "$(COMMON_GROW) --dt-scale 2 --thickness-mm 2.36 --alpha 0.3333 --mu-white 0.1 --no-contact"
r30_ARGS := 24 1.0 "--nx 216 --nz 30 --spacing 0.01 --amplitude 1e-4 --growth-normal y" \
  "$(COMMON_GROW) --dt-scale 2 --thickness-mm 2.36 --alpha 0.163 --mu-white 0.033333 --no-contact"
# The same film at half the loading rate on a shorter slab (2 predicted
# wavelengths): is the late onset of r30 a dynamic lag?
r30slow_ARGS := 16 1.0 "--nx 108 --nz 30 --spacing 0.01 --amplitude 1e-4 --growth-normal y" \
  "$(COMMON_GROW) --dt-scale 2 --thickness-mm 2.36 --alpha 0.0815 --mu-white 0.033333 --no-contact"
# The r30 slab with K = 2 instead of 5 (K/mu_s 60 instead of 150): does the
# wavelength move toward the theory when the substrate is less nearly
# incompressible (volumetric locking)?
r30k2_ARGS := 24 1.0 "--nx 216 --nz 30 --spacing 0.01 --amplitude 1e-4 --growth-normal y" \
  "$(COMMON_GROW) --dt-scale 2 --thickness-mm 2.36 --alpha 0.163 --mu-white 0.033333 --bulk 2 --no-contact"
# The r30 case with another imperfection (seed 2): is the wavelength chosen
# by the imperfection's spectrum?
r30s2_ARGS := 24 1.0 "--nx 216 --nz 30 --spacing 0.01 --amplitude 1e-4 --seed 2 --growth-normal y" \
  "$(COMMON_GROW) --dt-scale 2 --thickness-mm 2.36 --alpha 0.163 --mu-white 0.033333 --no-contact"
# Equal stiffness, thicker film (6 cells), contact on (creases self-contact).
# The crease snaps through: one segment after it forms (t = 29/30) grow
# stops with its step-size blow-up error at --dt-scale 2 and at 1 alike, so
# the case ends at t = 28/30 (strain 0.434).
r1_ARGS  := 28 0.9333333333 "--nx 120 --nz 24 --spacing 0.01 --amplitude 1e-4 --growth-normal y" \
  "$(COMMON_GROW) --dt-scale 1 --thickness-mm 3.54 --alpha 0.82 --mu-white 1"
CASES := r10 r30 r1 r30slow r30k2 r30s2

all: $(R)/table.md $(R)/wrinkles.png $(R)/slab_r10.png $(R)/slab_r1.png

$(R)/%.csv:
	$(RUN) $(BIN) $(R) $(W) $* $($*_ARGS)

$(R)/table.md: $(CASES:%=$(R)/%.csv) pipelines/validation/summarise.sh
	pipelines/validation/summarise.sh $(R) > $@.tmp && mv $@.tmp $@

$(R)/wrinkles.png: $(CASES:%=$(R)/%.csv) pipelines/validation/wrinkles.gp
	gnuplot -e "R='$(R)'" pipelines/validation/wrinkles.gp

$(R)/slab_%.png: $(R)/%.csv
	$(BIN)/render -q -f $$(ls -v $(W)/$*/s*.vtu | tail -n1) -o $@ --view lateral \
	  --width 1600 --height 360 --ao 0.5 --elevation 20

.PHONY: all

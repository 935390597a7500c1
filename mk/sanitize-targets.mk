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
# library files they use (no CGAL, whose compile under clang and TSan is the
# longest of all and runs no threads of ours); the inputs of the check are
# made with the release tools in build/bin.
TSAN_LIB_SRC := $(addprefix lib/, core/atomic_file.cpp core/progress.cpp core/text_tokens.cpp \
  io/base64.cpp io/eigenpairs_file.cpp io/format_freesurfer.cpp io/format_gifti.cpp \
  io/format_netgen.cpp io/format_off.cpp io/format_stl.cpp io/format_vtk.cpp io/format_vtu.cpp \
  io/mesh_io.cpp io/state_io.cpp io/xml_scan.cpp io/zlib_codec.cpp mesh/boundary.cpp \
  mesh/edge_topology.cpp mesh/incidence.cpp mesh/mesh.cpp mesh/node_order.cpp mesh/orientation.cpp \
  mesh/spatial_hash.cpp mesh/surface_check.cpp mesh/surface_measures.cpp model/contact.cpp \
  model/elastic_body.cpp model/grow_report.cpp model/growth_schedule.cpp model/param_merge.cpp \
  model/simulation.cpp model/stability_check.cpp model/tet_mechanics.cpp model/tet_stability.cpp \
  spectral/arpack_blas.cpp spectral/eigen_solve.cpp spectral/laplace_beltrami.cpp \
  spectral/mean_curvature.cpp spectral/pinch_check.cpp spectral/process_pool.cpp \
  spectral/spangy_memory.cpp spectral/spangy_report.cpp spectral/sparse_ldlt.cpp \
  spectral/spectrum_bands.cpp measure/zscore_clip.cpp)
TSAN_LIBA := $(BUILD)/libfoldkit-tsan.a

$(TSAN_LIBA): $(TSAN_LIB_SRC:%.cpp=$(BUILD)/%.o)
	@rm -f $@ && ar rcs $@ $^

$(BUILD)/tsan-bin/%: $(BUILD)/tools/%.o $(MAIN_OBJ) $(TSAN_LIBA)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $< $(MAIN_OBJ) $(TSAN_LIBA) $(LDLIBS) -o $@

tsan-build: $(BUILD)/tsan-bin/grow $(BUILD)/tsan-bin/spangy

test-tsan:
	@$(MAKE) --no-print-directory SANITIZE=thread -j$(JOBS) tsan-build
	@TSAN_BIN=build-tsan/tsan-bin tests/tsan/run.sh

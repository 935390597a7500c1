// mesh-prep's decisions (docs/design.md section 4): which mesh a run starts
// from (the built-in default brain, a closed surface or a tet mesh), the
// options of each path, producing the tet mesh, and the summary of the
// prepared state as text and JSON.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshing/prepare_state.hpp"
#include "meshing/tetrahedralise.hpp"
#include "model/state.hpp"

namespace foldkit {

// The options as given on the command line.
struct MeshPrepArgs {
  std::string input;                         // empty: the default brain
  bool half = false;                         // default brain: the left hemisphere only
  double surface_spacing = 0.05;             // model units
  std::optional<double> surface_spacing_mm;  // replaces surface_spacing (1 unit = 59 mm)
  bool surface_spacing_given = false;        // --surface-spacing was on the command line
  double interior_spacing = 0.15, fine_depth = 0.05, grading = 0.5;  // model units
  bool optimise = true;
  double sliver_bound_deg = 12.0;
  DistanceMethod distance = DistanceMethod::Triangle;
  std::string growth_mask = "uniform";  // "uniform" | "basal"
  std::optional<int> hemispheres;       // 1 or 2; default depends on the source
  std::string midplane_axis = "y";      // input with 2 hemispheres: x, y or z
  double midplane_offset = 0;           // model units
  bool remesh = false;  // tet mesh INPUT: re-tetrahedralise its boundary at the spacings
};

enum class MeshSource { DefaultBrain, Surface, TetMesh };

// What a run will do, decided before any meshing.
struct MeshPrepPlan {
  std::string input;   // as given (empty for the default brain)
  std::string source;  // "default brain", "default brain (half)" or the input
  bool half = false;
  TetrahedraliseOptions tet;   // model units: surface spacing converted from mm,
                               // interior spacing at least the surface spacing
  PrepareOptions prepare;      // distance, mask, hemispheres and midplane
  bool spacing_given = false;  // a spacing option was given (ignored for tet meshes)
  bool remesh = false;         // tet mesh input: mesh its boundary surface afresh
};

// "x", "y", "z" -> 0, 1, 2; UsageError "--midplane-axis must be x, y or z,
// not '<a>'" otherwise.
int parse_midplane_axis(const std::string& axis);

// Validates and resolves the options. UsageError for --half with an INPUT,
// a bad midplane axis, and --hemispheres 2 with --half. Hemispheres default
// to 2 for the whole default brain and to 1 for --half or an INPUT; the
// default brain's midplane is y = 0 in its own coordinates, an INPUT's is
// (midplane_axis, midplane_offset) in model units.
MeshPrepPlan plan_mesh_prep(const MeshPrepArgs& args);

// The lengths of a TetrahedraliseOptions (spacings and fine depth, not the
// dimensionless grading) multiplied by `scale`: model units to input units.
TetrahedraliseOptions scale_lengths(const TetrahedraliseOptions& o, double scale);

// Largest half-extent about the centroid along the coordinate axes: maxd of
// docs/design.md section 4 (model = (input - centroid) / maxd).
double largest_half_extent(const Points& V);

// The tet mesh of the points P (#P by 3) and cells C (#C by 4) without the
// nodes no tet uses: V keeps the others in their order, T (#C by 4) indexes
// V. Returns the number of nodes dropped.
std::size_t compact_tet_mesh(const Points& P, const Cells& C, Points& V, Tets& T);

// The tet mesh of the plan: the default brain or a closed surface meshed by
// tetrahedralise_* (the surface checked first; spacings scaled to its
// units), or a tet mesh read as is (unused nodes dropped), or with
// plan.remesh its outward boundary surface, checked as a closed surface
// (an Error names what makes it unusable: open, non-manifold, several
// components, self-intersecting) and meshed afresh like a closed surface. `info` and
// `warn` receive the tool's messages. Errors name the input.
struct TetMesh {
  Points V;  // #V by 3
  Tets T;    // #T by 4
};
TetMesh mesh_prep_input(const MeshPrepPlan& plan,
                        const std::function<void(const std::string&)>& info,
                        const std::function<void(const std::string&)>& warn);

// The four summary lines mesh-prep prints: counts, spacing/BLL/volume,
// quality, hemispheres and output with the time taken.
std::vector<std::string> mesh_prep_summary(const PrepareReport& rep, const MeshQuality& q,
                                           const State& s, const std::string& output,
                                           double seconds);

// The --report JSON (ordered keys, 2-space indent, trailing newline).
std::string mesh_prep_report_json(const std::string& source, const PrepareReport& rep,
                                  const MeshQuality& q, const State& s, double seconds);

}  // namespace foldkit

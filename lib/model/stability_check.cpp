#include "model/stability_check.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "core/format_number.hpp"
#include "model/tet_stability.hpp"

namespace foldkit {

namespace {
std::string num(double v) {
  return format_number(v, "%.10g");
}
}  // namespace

StabilityReport check_stability(const State& s, bool first, const std::string& source) {
  const ModelParams& p = s.params;
  const double a = s.mesh_spacing;
  const TetStability st = with_context(source, [&] { return tet_stability(s.X, s.tets); });
  if (st.nonpositive > 0)
    throw Error(source + ": " + std::to_string(st.nonpositive) +
                " tets have non-positive reference volume (tet " + std::to_string(st.worst_tet) +
                "); the state is not a valid reference mesh");
  const double cfl = cfl_dt_scale(st.min_nodal_length, a, p);
  const DtScaleBounds bound = dt_scale_bounds(st, a, p);
  StabilityReport rep;
  rep.min_altitude_over_a = st.min_altitude / a;
  rep.min_nodal_length_over_a = st.min_nodal_length / a;
  rep.estimate = bound.estimate;
  rep.bound = bound.refuse;
  char line[1024];
  std::snprintf(line, sizeof line,
                "mesh: thinnest tet %ld (altitude %.3g a), thinnest node %ld (nodal CFL length "
                "%.3g a, CFL dt-scale %.3g): stable dt-scale estimated at %.3g, refused above %.3g",
                static_cast<long>(st.worst_tet), st.min_altitude / a,
                static_cast<long>(st.worst_node), st.min_nodal_length / a, cfl, bound.estimate,
                bound.refuse);
  rep.summary = line;
  if (p.dt_scale > bound.refuse) {
    std::snprintf(line, sizeof line,
                  "%s: --dt-scale %.4g is beyond the stability bound of this mesh, %.3g, set "
                  "by its thinnest tet %ld (altitude %.3g a) and node %ld (nodal CFL length "
                  "%.3g a): every measured run beyond the bound blew up (estimated stable: "
                  "%.3g); use a smaller --dt-scale, or remesh (mesh-prep removes slivers unless "
                  "--no-optimise)",
                  source.c_str(), p.dt_scale, bound.refuse, static_cast<long>(st.worst_tet),
                  st.min_altitude / a, static_cast<long>(st.worst_node), st.min_nodal_length / a,
                  bound.estimate);
    rep.refusal = line;
    return rep;
  }
  if (!first) return rep;
  if (p.dt_scale > bound.estimate) {
    std::snprintf(line, sizeof line,
                  "--dt-scale %.4g is above the stable dt-scale estimated for this mesh (%.3g; "
                  "thinnest tet %ld, altitude %.3g a; thinnest node %ld, nodal CFL length %.3g "
                  "a); the run may blow up",
                  p.dt_scale, bound.estimate, static_cast<long>(st.worst_tet), st.min_altitude / a,
                  static_cast<long>(st.worst_node), st.min_nodal_length / a);
    rep.warnings.push_back(line);
  }
  const double ratio = p.thickness_initial / a;
  if (ratio < kMinThicknessOverSpacing) {
    std::snprintf(line, sizeof line,
                  "initial cortical thickness %.3g mm is %.2f mesh spacings (a = %.3g mm): "
                  "below %.1f the cortex is not resolved and may not fold; use a finer mesh "
                  "(mesh-prep --surface-spacing-mm %.2g or less)",
                  p.thickness_initial * kMmPerModelUnit, ratio, a * kMmPerModelUnit,
                  kMinThicknessOverSpacing,
                  p.thickness_initial * kMmPerModelUnit / kMinThicknessOverSpacing);
    rep.warnings.push_back(line);
  }
  if (p.contact && p.contact_stiffness * p.dt_scale * p.dt_scale > kMaxContactStiffnessDt2)
    rep.warnings.push_back(
        "--contact-stiffness " + num(p.contact_stiffness) + " with --dt-scale " + num(p.dt_scale) +
        ": kc dt_scale^2 is above " + num(kMaxContactStiffnessDt2) +
        ", where the contact penalty's oscillation outruns the time step once folds touch "
        "(measured blow-ups above 450); the useful range is kc 10 to 100 at dt-scale 1");
  if (p.contact && p.contact_stiffness < kMinContactStiffness)
    rep.warnings.push_back(
        "--contact-stiffness " + num(p.contact_stiffness) + " is below " +
        num(kMinContactStiffness) +
        ": too soft to stop folds from interpenetrating (measured: 50 intersecting triangle "
        "pairs at 40 GW with kc 0.1, none with 10)");
  return rep;
}

}  // namespace foldkit

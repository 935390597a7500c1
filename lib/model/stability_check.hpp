// grow's checks of a state before the time loop (results/stability/grow.md):
// the mesh's thinnest tet and node against the dt-scale, the cortex
// resolution, the contact stiffness, and contact already active at the start.
#pragma once
#include <string>
#include <vector>

#include "model/state.hpp"

namespace foldkit {

// Below this initial cortical thickness in mesh spacings (Hi / a) the cortex
// is not resolved: the study's run at Hi / a = 0.38 did not fold
// (results/stability/grow.md). Tallinen's own meshes use Hi / a = 0.76.
constexpr double kMinThicknessOverSpacing = 0.5;
// Contact penalty kc / K: its stiffness kc K a^2 / hc on a surface node of
// mass ~ rho a^3 oscillates at omega dt ~ dt_scale sqrt(kc) / 10, so large
// kc dt_scale^2 blows up once folds touch (measured limits: 450 at kc 100,
// 740 at kc 1000; kc 10 at dt-scale 1 is far inside); below kc 1 folds
// interpenetrate (results/stability/grow.md).
constexpr double kMaxContactStiffnessDt2 = 300.0;
constexpr double kMinContactStiffness = 1.0;

struct StabilityReport {
  // Thinnest tet altitude and nodal CFL length over the mesh spacing a, the
  // estimated stable dt-scale and the dt-scale refused above.
  double min_altitude_over_a = 0, min_nodal_length_over_a = 0, estimate = 0, bound = 0;
  std::string summary;  // one line on the thinnest tet and node and the bounds (grow's info)
  // Non-empty when s.params.dt_scale is beyond `bound`: the Error message,
  // naming the thinnest tet and node. Then `warnings` is empty.
  std::string refusal;
  // On the first segment only: dt-scale above `estimate`, an unresolved
  // cortex (Hi / a below kMinThicknessOverSpacing), a contact stiffness
  // outside [kMinContactStiffness, kMaxContactStiffnessDt2 / dt_scale^2].
  std::vector<std::string> warnings;
  // (Surface pairs closer than hc at rest are told by grow from its own
  // simulation's contact lists, Simulation::contact_pairs_now, not built
  // twice here.)
};

// s: a state with its parameters set (s.params), s.X / s.tets its reference
// mesh; first: the run's first segment (warnings are given only then);
// source: the state's name for messages. Throws Error naming source when a
// tet has non-positive reference volume or the mesh is invalid.
StabilityReport check_stability(const State& s, bool first, const std::string& source);

}  // namespace foldkit

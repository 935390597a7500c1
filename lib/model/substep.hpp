// Adaptive sub-stepping of grow's explicit step (docs/design.md section 4.8):
// the pure decisions, separated from the integration loop so that they can
// be tested from hand-made inputs.
//
// A base step t_n -> t_n + dt of the global grid is taken whole unless the
// displacement it would make, max_i |v_i'| dt with v' the velocity after the
// step's kick, exceeds kSubstepTrigger times grow's guard (kMaxStepFraction
// a). Then it is split into sub-steps of dt / 2^k: the level k is the
// smallest one whose predicted sub-step displacement is at most
// kSubstepTarget times the guard (a hysteresis band: entered above the
// trigger, left with a factor 2 to spare, so a motion that keeps speeding up
// within the base step does not deepen at every sub-step), and never less
// than the level the deformed mesh asks for (deformed_level). Within the base
// step the level only deepens (again when a sub-step's prediction exceeds the
// trigger); the next base step decides afresh from its own state, so the
// decision is a function of the state at t_n alone and segments chain byte
// for byte without a stored level. The depth is capped; at the cap a
// sub-step moving a node beyond the guard fails as a plain step does.
#pragma once
#include <functional>
#include <vector>

namespace foldkit {

// Fractions of the guard kMaxStepFraction a (simulation.hpp).
constexpr double kSubstepTrigger = 0.5;
constexpr double kSubstepTarget = 0.25;
// Deepest level: dt / 64. The refusal bound of grow is at most about 3 times
// the measured stable limit (results/stability/grow.md), i.e. two levels; a
// motion that still outruns dt / 64 is a blow-up, not fast physics, and
// costs 64 force evaluations per base step.
constexpr int kMaxSubstepLevel = 6;

// Largest displacement (model units) one step of size h would make from
// velocities v and forces f (both #V x 3, row-major xyz as Points' data()):
// max_i |v_i'| h with v_i' = (v_i + (f_i - gamma Vn0_i v_i) / (rho Vn0_i) h)
// times the velocity mask (mask: #V x 3 factors or null), exactly the
// arithmetic of the step itself. NaN anywhere gives infinity. vn0: #V grown
// reference nodal volumes. Deterministic for any thread count.
double step_displacement(const double* v, const double* f, const std::vector<double>& vn0,
                         const double* mask, double rho, double gamma, double h);

struct SubstepRule {
  double trigger = 0;  // deepen when a predicted (sub-)step moves a node farther, model units
  double target = 0;   // ... down to the first level that moves at most this, model units
  int max_level = kMaxSubstepLevel;
};

// The level of the next sub-step, given the current `level` (0 = whole base
// step) and displacement(k), the predicted largest displacement of a
// sub-step of dt / 2^k from the current state: `level` itself when
// displacement(level) <= trigger, else the smallest deeper level with
// displacement <= target, else rule.max_level. Never shallower than
// `level`; displacement is evaluated only at the levels it needs.
int substep_level(int level, const std::function<double(int)>& displacement,
                  const SubstepRule& rule);

// The level the deformed mesh asks for: the smallest k >= 0 with
// 2^k >= bound_ref / bound_now, at most max_level; bound_ref and bound_now are
// grow's refusal bounds on the dt-scale (tet_stability.hpp) of the reference
// and of the current, deformed mesh. So a run keeps the margin below the
// measured instability envelope it was started with; a mesh that is no
// thinner than its reference asks for 0. A non-positive or NaN bound_now asks
// for max_level.
int deformed_level(double bound_ref, double bound_now, int max_level);

}  // namespace foldkit

// The integration loop of `grow` (docs/design.md section 4, "Integration"): elastic
// forces, self-contact and midplane forces, damping, semi-implicit Euler, on
// the global step grid t_n = n dt.
//
// Per step n (t = n dt):
//   f   = -dE/dx(x_n; t) + contact(x_n)        (elastic_body.hpp, contact.hpp;
//                                               pair stiffness scaled by the
//                                               masses m = rho Vn0(t), rest gaps from X)
//   f  -= gamma Vn0 v                          damping, as Tallinen's code
//   v  += f / m dt,  m = rho Vn0               (Vn0: grown reference nodal volume)
//   v  *= velocity_mask                        (only when the state has one)
//   x  += v dt
// The damping force is gamma Vn0 v (vema.cpp and the BrainGrowth port:
// Ft -= Vt*gamma*Vn0), i.e. a rate gamma / rho = 50 per unit t with the
// default constants; the founding brief wrote gamma m v, which with gamma = 0.5 would be
// 100 times weaker than the model the study ran.
//
// dt = 0.05 dt_scale sqrt(rho a^2 / K), a the mesh spacing.
//
// Failure is loud (Error, nothing written): a non-finite velocity, a node
// moving more than kMaxStepFraction a in one step (explicit integration
// unstable: no stable run moves a node beyond a tenth of a mesh spacing per
// step, since dt keeps the sound speed at about 0.056 a per step), or more
// than kMaxInvertedFraction of the tets with non-positive volume.
//
// Nodes are renumbered internally (node_order.hpp) for locality; store()
// maps back to the state's order. Results are the same bytes for any thread
// count and for any split of a run into segments.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "mesh/node_order.hpp"
#include "model/contact.hpp"
#include "model/elastic_body.hpp"
#include "model/state.hpp"

namespace foldkit {

constexpr double kMaxStepFraction = 0.1;
constexpr double kMaxInvertedFraction = 0.01;

// dt of the model, from the state's parameters and mesh spacing.
double time_step(const ModelParams& p, double mesh_spacing);
// Index of the grid step closest to time t: llround(t / dt). Throws Error
// when t / dt is not finite or above 2^53 (a grid too fine to count).
long long step_of_time(double t, double dt);

// One row of the --log CSV: the state at the start of step `step`.
struct StepLog {
  long long step = 0;
  double t = 0, ga = 0;
  // Model units. kinetic is the time-centred 1/2 m v(n-1/2).v(n+1/2) of
  // the staggered velocities, with which kinetic + elastic is conserved to
  // O(dt^2) by the undamped scheme (1/2 m v(n-1/2)^2 only to O(dt)).
  double kinetic = 0, elastic = 0;
  double max_displacement = 0;    // max |x - X|, model units
  long inverted = 0;              // tets with det <= 0
  std::size_t contact_pairs = 0;  // node-triangle pairs closer than hc
};

class Simulation {
 public:
  // s must have params_set. Starts at grid step `start_step` (normally
  // s.step). Throws Error on inconsistent arrays.
  Simulation(const State& s, long long start_step);

  double dt() const { return dt_; }
  long long step() const { return step_; }
  double time() const { return static_cast<double>(step_) * dt_; }
  Eigen::Index num_tets() const { return body_.num_tets(); }
  Eigen::Index num_points() const { return body_.num_points(); }

  // One step. When log is not null it receives the diagnostics of the
  // state before the step (costs an energy sum and a kinetic-energy sum).
  void advance(StepLog* log = nullptr);

  // Tets with non-positive current volume now.
  long inverted_now() const;

  // Writes x, v, contact_anchor, step and t (= step dt) into s, in the
  // state's node order. GA is left to the caller.
  void store(State& s) const;

 private:
  void fail(const std::string& quantity, double value, double limit) const;

  ModelParams p_;
  double dt_, a_;
  long long step_;
  NodeOrder order_;
  Points X_, x_, v_, normal_, f_;
  Points vmask_;  // #V x 3 velocity factors, or 0 rows (no constraint)
  Tets tets_;
  Eigen::VectorXd y_, mask_;
  ElasticBody body_;
  std::unique_ptr<Contact> contact_;
  std::vector<double> ke_;
  std::vector<double> mass_;  // #V node masses rho Vn0(t), for the contact stiffness bound
};

}  // namespace foldkit

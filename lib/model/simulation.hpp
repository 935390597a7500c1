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
// Adaptive sub-steps (substep.hpp, docs/design.md section 4.8): a base step
// whose nodes would move more than kSubstepTrigger of the guard is split into
// 2^k sub-steps of dt / 2^k (each the scheme above at t = (n + j / 2^k) dt),
// decided from the state alone; outputs stay on the base grid.
//
// Failure is loud (Error, nothing written): a non-finite velocity, a node
// moving more than kMaxStepFraction a in one (sub-)step at the deepest
// allowed sub-step level (explicit integration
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
#include "model/substep.hpp"
#include "model/tet_stability.hpp"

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
  // Deepest sub-step level of this base step (0: taken whole, k: dt / 2^k);
  // known after the step.
  int substep_level = 0;
};

// Sub-stepping over a Simulation's life (grow --report).
struct SubstepStats {
  long long substepped_steps = 0;             // base steps split into sub-steps
  long long substeps = 0;                     // sub-steps taken in those base steps
  int deepest_level = 0;                      // deepest level used (0: none)
  int deepest_deformed_level = 0;             // deepest level the deformed mesh asked for
  long long first_step = -1, last_step = -1;  // first and last sub-stepped base step
  // Smallest ratio of the deformed mesh's refusal bound to the reference's,
  // over the base steps that evaluated it (1 when none did).
  double min_bound_ratio = 1.0;
  // Largest displacement a whole base step made or would have made (the
  // prediction that decides), model units.
  double max_base_displacement = 0.0;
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
  // Surface node-triangle pairs closer than the contact distance hc now
  // (0 without contact), and hc (model units). Builds the contact lists at
  // the current positions if no step has (the first step then reuses them:
  // the same lists it would build, so the same bytes).
  std::size_t contact_pairs_now();
  double contact_distance() const;
  // Proximity-list work of the contact so far (zeros without contact):
  // full rebuilds, partial updates and the surface nodes re-anchored by
  // either (Contact::update), and the wall seconds of the steps' contact
  // work (list checks, rebuilds and updates, the node masses the pair
  // stiffness needs, pair forces; a steady clock around them in every force
  // evaluation, not in the constructor's restart rebuild).
  struct ContactCounts {
    std::size_t rebuilds = 0, updates = 0, reanchored_nodes = 0;
    double wall_s = 0.0;
  };
  ContactCounts contact_counts() const;

  // One base step (sub-stepped when needed). When log is not null it
  // receives the diagnostics of the state before the step (costs an energy
  // sum and a kinetic-energy sum) and the step's sub-step level.
  void advance(StepLog* log = nullptr);

  // Deepest sub-step level allowed, 0 ... kMaxSubstepLevel (default the
  // latter); 0 takes every base step whole, as before sub-stepping existed.
  // A base step that needs a deeper level runs at this one and fails when a
  // sub-step moves a node beyond the guard.
  void set_max_substep_level(int level);
  const SubstepStats& substep_stats() const { return stats_; }

  // Tets with non-positive current volume now.
  long inverted_now() const;

  // Writes x, v, contact_anchor, step and t (= step dt) into s, in the
  // state's node order. GA is left to the caller.
  void store(State& s) const;

 private:
  void fail(const std::string& quantity, double value, double limit) const;
  // f_ at positions x_ and time t (elastic, contact, midplane); checks the
  // inverted fraction. energy: as ElasticBody::forces.
  long compute_forces(double t, double* energy);
  // Kick and drift of every node by h from x_, v_ into x_out, v_out (may be
  // x_, v_ themselves); returns the largest displacement.
  double move_nodes(double h, double* kinetic, Points& x_out, Points& v_out);
  // Predicted largest displacement of a step of h from the current state.
  double predicted_displacement(double h) const;
  // grow's refusal bound of the current (deformed) mesh over the reference's.
  double deformed_bound_ratio();

  ModelParams p_;
  double dt_, a_;
  long long step_;
  NodeOrder order_;
  Points X_, x_, v_, normal_, f_;
  Points vmask_;            // #V x 3 velocity factors, or 0 rows (no constraint)
  Points x_next_, v_next_;  // a whole base step, kept (swapped in) unless it is sub-stepped
  Tets tets_;
  Eigen::VectorXd y_, mask_;
  ElasticBody body_;
  std::unique_ptr<Contact> contact_;
  double contact_wall_s_ = 0.0;  // contact_counts().wall_s
  std::vector<double> ke_;
  std::vector<double>
      mass_;  // #V: rho Vn0(t) on surface nodes (0 elsewhere), for the contact stiffness bound
  int max_level_ = kMaxSubstepLevel;
  double bound_ref_ = 0;  // refusal bound of the reference mesh, computed when first needed
  TetStabilityScratch stability_scratch_;  // deformed_bound_ratio's working arrays
  SubstepStats stats_;
};

}  // namespace foldkit

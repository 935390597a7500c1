#include "model/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "core/format_number.hpp"
#include "mesh/boundary.hpp"
#include "model/growth_schedule.hpp"
#include "model/node_step.hpp"
#include "model/tet_stability.hpp"

namespace foldkit {

double time_step(const ModelParams& p, double mesh_spacing) {
  return 0.05 * p.dt_scale * std::sqrt(p.density * mesh_spacing * mesh_spacing / p.bulk);
}

long long step_of_time(double t, double dt) {
  // Beyond 2^53 steps a double no longer holds every step index (and
  // llround overflows to a meaningless value: a density of 1e-308 once gave
  // a segment of 0 steps), so such a grid is refused rather than rounded.
  const double n = t / dt;
  if (!(std::fabs(n) <= 9007199254740992.0))
    throw Error("time step dt = " + format_number(dt, "%.4g") + " gives " +
                format_number(n, "%.4g") + " steps to t = " + format_number(t, "%.4g") +
                ", more than the 2^53 a run can count; check --density, --bulk, --dt-scale");
  return std::llround(n);
}

namespace {

const State& checked(const State& s) {
  const Eigen::Index nv = s.x.rows(), nt = s.tets.rows();
  auto bad = [](const std::string& what, Eigen::Index got, Eigen::Index want) {
    throw Error("state array '" + what + "' has " + std::to_string(got) + " tuples, expected " +
                std::to_string(want));
  };
  if (nv == 0 || nt == 0) throw Error("state has no points or no tets");
  if (s.X.rows() != nv) bad("reference_position", s.X.rows(), nv);
  if (s.v.rows() != nv) bad("velocity", s.v.rows(), nv);
  if (s.y.size() != nv) bad("distance_to_surface", s.y.size(), nv);
  if (s.contact_anchor.rows() != 0 && s.contact_anchor.rows() != nv)
    bad("contact_anchor", s.contact_anchor.rows(), nv);
  if (s.velocity_mask.rows() != 0 && s.velocity_mask.rows() != nv)
    bad("velocity_mask", s.velocity_mask.rows(), nv);
  if (s.tet_normal.rows() != nt) bad("tet_normal", s.tet_normal.rows(), nt);
  if (s.growth_mask.size() != nt) bad("growth_mask", s.growth_mask.size(), nt);
  if (!s.params_set) throw Error("model parameters are not set in the state");
  if (!(s.mesh_spacing > 0)) throw Error("mesh_spacing must be positive");
  return s;
}

Points permute_rows(const Points& a, const std::vector<int>& old_of_new) {
  Points r(a.rows(), 3);
  for (Eigen::Index i = 0; i < a.rows(); ++i) r.row(i) = a.row(old_of_new[i]);
  return r;
}
Eigen::VectorXd permute_vec(const Eigen::VectorXd& a, const std::vector<int>& old_of_new) {
  Eigen::VectorXd r(a.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) r[i] = a[old_of_new[i]];
  return r;
}
Tets permute_tets(const Tets& t, const NodeOrder& o) {
  Tets r(t.rows(), 4);
  for (Eigen::Index e = 0; e < t.rows(); ++e)
    for (int k = 0; k < 4; ++k) r(e, k) = o.new_of_old[t(o.tet_old_of_new[e], k)];
  return r;
}

std::string ga_text(double t) {
  char buf[64];
  if (t >= 0.0 && t <= t_of_ga(kGaMax))
    std::snprintf(buf, sizeof buf, "GA %.3f", ga_of_t(t));
  else
    std::snprintf(buf, sizeof buf, "t %.6g", t);
  return buf;
}

}  // namespace

Simulation::Simulation(const State& s, long long start_step)
    : p_(checked(s).params),
      dt_(time_step(s.params, s.mesh_spacing)),
      a_(s.mesh_spacing),
      step_(start_step),
      order_(node_order(s.X, s.tets)),
      X_(permute_rows(s.X, order_.old_of_new)),
      x_(permute_rows(s.x, order_.old_of_new)),
      v_(permute_rows(s.v, order_.old_of_new)),
      normal_(permute_rows(s.tet_normal, order_.tet_old_of_new)),
      tets_(permute_tets(s.tets, order_)),
      y_(permute_vec(s.y, order_.old_of_new)),
      mask_(permute_vec(s.growth_mask, order_.tet_old_of_new)),
      body_(X_, tets_, normal_, y_, mask_, p_) {
  if (!(dt_ > 0) || !std::isfinite(dt_)) throw Error("time step is not positive and finite");
  if (p_.contact) {
    contact_ = std::make_unique<Contact>(boundary_faces(tets_), X_.rows(), a_, p_.bulk,
                                         s.hemispheres, s.midplane_axis, s.midplane_offset, X_,
                                         p_.contact_stiffness, p_.contact_distance);
    if (s.contact_anchor.rows() > 0)
      contact_->rebuild(permute_rows(s.contact_anchor, order_.old_of_new));
  }
  if (s.velocity_mask.rows() > 0) vmask_ = permute_rows(s.velocity_mask, order_.old_of_new);
  f_.resize(X_.rows(), 3);
}

void Simulation::fail(const std::string& quantity, double value, double limit) const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "numerical failure at step %lld (%s): %s = %.6g exceeds the limit %.6g; "
                "no output written (try a smaller --dt-scale)",
                step_, ga_text(time()).c_str(), quantity.c_str(), value, limit);
  throw Error(buf);
}

long Simulation::compute_forces(double t, double* energy) {
  const long inverted = body_.forces(x_, t, f_, energy);
  const double inv_limit = kMaxInvertedFraction * static_cast<double>(body_.num_tets());
  if (static_cast<double>(inverted) > inv_limit)
    fail("inverted elements (det <= 0)", static_cast<double>(inverted), inv_limit);
  if (contact_) {
    const auto t0 = std::chrono::steady_clock::now();
    // Node masses at t bound every pair's stiffness (docs/design.md section
    // 4.7); only the surface nodes' are read.
    const std::vector<double>& vn = body_.nodal_volume0();
    mass_.resize(vn.size());
    for (int n : contact_->surface_nodes())
      mass_[static_cast<std::size_t>(n)] = p_.density * vn[static_cast<std::size_t>(n)];
    // Only the nodes that moved are re-anchored and their pairs re-listed
    // (the lists stay those of a full rebuild at the anchors).
    contact_->step_forces(x_, &v_, f_, mass_, kContactReferenceVolume * p_.density * a_ * a_ * a_);
    contact_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return inverted;
}

std::size_t Simulation::contact_pairs_now() {
  if (!contact_) return 0;
  if (contact_->anchor().rows() == 0) contact_->rebuild(x_);
  return contact_->active_pairs(x_);
}

Simulation::ContactCounts Simulation::contact_counts() const {
  if (!contact_) return {};
  return {contact_->rebuilds(), contact_->updates(), contact_->reanchored_nodes(), contact_wall_s_};
}

double Simulation::contact_distance() const {
  return contact_ ? contact_->hc() : 0.0;
}

double Simulation::predicted_displacement(double h) const {
  return step_displacement(v_.data(), f_.data(), body_.nodal_volume0(),
                           vmask_.rows() > 0 ? vmask_.data() : nullptr, p_.density, p_.damping, h);
}

double Simulation::move_nodes(double h, double* kinetic, Points& x_out, Points& v_out) {
  const std::vector<double>& vn0 = body_.nodal_volume0();
  const int nv = static_cast<int>(x_.rows());
  const double gamma = p_.damping, rho = p_.density, dt = h;
  x_out.resize(x_.rows(), 3);
  v_out.resize(v_.rows(), 3);
  const double* xi = x_.data();
  const double* vi = v_.data();
  double* xp = x_out.data();
  double* vp = v_out.data();
  const double* fp = f_.data();
  double vmax2 = 0.0;
  const bool par = nv >= kParallelMinNodes;
  if (kinetic) ke_.assign(nv, 0.0);
  double* kep = kinetic ? ke_.data() : nullptr;
  // Boundary conditions: masked velocity components stay 0 (so do positions).
  const double* mk = vmask_.rows() > 0 ? vmask_.data() : nullptr;
#pragma omp parallel for schedule(static) reduction(max : vmax2) if (par)
  for (int i = 0; i < nv; ++i) {
    const double s = node_step<true>(i, xi, vi, fp, vn0[i], mk, rho, gamma, dt, xp, vp, kep);
    // NaN fails every comparison: keep it visible to the max.
    vmax2 = (s > vmax2 || s != s) ? (s != s ? INFINITY : s) : vmax2;
  }
  if (kinetic) {
    double ke = 0.0;
    for (int i = 0; i < nv; ++i) ke += ke_[i];
    *kinetic = ke;
  }
  return std::sqrt(vmax2) * dt;
}

void Simulation::set_max_substep_level(int level) {
  if (level < 0 || level > kMaxSubstepLevel)
    throw Error("sub-step level cap " + std::to_string(level) + " is outside [0, " +
                std::to_string(kMaxSubstepLevel) + "]");
  max_level_ = level;
}

double Simulation::deformed_bound_ratio() {
  if (!(bound_ref_ > 0)) bound_ref_ = dt_scale_bounds(tet_stability(X_, tets_), a_, p_).refuse;
  const double now =
      dt_scale_bounds(tet_stability(x_, tets_, stability_scratch_, true), a_, p_).refuse;
  return now / bound_ref_;
}

void Simulation::advance(StepLog* log) {
  const double t = time();
  double energy = 0.0;
  const long inverted = compute_forces(t, log ? &energy : nullptr);
  const int nv = static_cast<int>(x_.rows());
  if (log) {
    double md2 = 0.0;
    for (int i = 0; i < nv; ++i) md2 = std::max(md2, (x_.row(i) - X_.row(i)).squaredNorm());
    log->step = step_;
    log->t = t;
    log->ga = (t <= t_of_ga(kGaMax)) ? ga_of_t(t) : NAN;
    log->elastic = energy;
    log->max_displacement = std::sqrt(md2);
    log->inverted = inverted;
    log->contact_pairs = contact_ ? contact_->active_pairs(x_) : 0;
    log->substep_level = 0;
  }
  const double limit = kMaxStepFraction * a_;
  const SubstepRule rule{kSubstepTrigger * limit, kSubstepTarget * limit, max_level_};
  // The whole base step is computed into spare arrays; its displacement
  // decides whether it is kept (NaN: kept, and fails).
  const double whole = move_nodes(dt_, log ? &log->kinetic : nullptr, x_next_, v_next_);
  if (max_level_ > 0) stats_.max_base_displacement = std::max(stats_.max_base_displacement, whole);
  if (max_level_ == 0 || !(whole > rule.trigger)) {
    x_.swap(x_next_);
    v_.swap(v_next_);
    ++step_;
    if (!(whole <= limit)) fail("largest node displacement in one step", whole, limit);
    return;
  }
  // Sub-steps: positions within the base step in units of dt / 2^kMaxSubstepLevel.
  constexpr long long kUnits = 1LL << kMaxSubstepLevel;
  const double ratio = deformed_bound_ratio();
  stats_.min_bound_ratio = std::min(stats_.min_bound_ratio, ratio);
  const int floor_level = deformed_level(1.0, ratio, max_level_);
  stats_.deepest_deformed_level = std::max(stats_.deepest_deformed_level, floor_level);
  auto predicted = [&](int k) { return predicted_displacement(std::ldexp(dt_, -k)); };
  int level = std::max(1, substep_level(floor_level, predicted, rule));
  long long pos = 0, count = 0;
  int deepest = level;
  for (;;) {
    const double h = std::ldexp(dt_, -level);
    const double moved = move_nodes(h, (log && pos == 0) ? &log->kinetic : nullptr, x_, v_);
    ++count;
    pos += kUnits >> level;
    if (!(moved <= limit)) {
      ++step_;  // as a whole step's failure: named by the step it did not reach
      char what[160];
      std::snprintf(what, sizeof what,
                    "largest node displacement in one sub-step of dt/%lld (the deepest level, "
                    "%d)",
                    1LL << level, level);
      fail(what, moved, limit);
    }
    if (pos == kUnits) break;
    compute_forces((static_cast<double>(step_) + static_cast<double>(pos) / kUnits) * dt_, nullptr);
    level = substep_level(level, predicted, rule);
    deepest = std::max(deepest, level);
  }
  ++stats_.substepped_steps;
  stats_.substeps += count;
  stats_.deepest_level = std::max(stats_.deepest_level, deepest);
  if (stats_.first_step < 0) stats_.first_step = step_;
  stats_.last_step = step_;
  if (log) log->substep_level = deepest;
  ++step_;
}

long Simulation::inverted_now() const {
  long n = 0;
  for (Eigen::Index e = 0; e < tets_.rows(); ++e) {
    const Eigen::Vector3d x0 = x_.row(tets_(e, 0)).transpose();
    const Eigen::Vector3d a = x_.row(tets_(e, 1)).transpose() - x0,
                          b = x_.row(tets_(e, 2)).transpose() - x0,
                          c = x_.row(tets_(e, 3)).transpose() - x0;
    if (!(a.dot(b.cross(c)) > 0.0)) ++n;
  }
  return n;
}

void Simulation::store(State& s) const {
  const Eigen::Index nv = x_.rows();
  for (Eigen::Index i = 0; i < nv; ++i) {
    const int old = order_.old_of_new[i];
    s.x.row(old) = x_.row(i);
    s.v.row(old) = v_.row(i);
  }
  if (contact_ && contact_->anchor().rows() == nv) {
    s.contact_anchor.resize(nv, 3);
    for (Eigen::Index i = 0; i < nv; ++i)
      s.contact_anchor.row(order_.old_of_new[i]) = contact_->anchor().row(i);
  }
  s.step = step_;
  s.t = time();
}

}  // namespace foldkit

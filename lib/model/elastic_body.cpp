#include "model/elastic_body.hpp"

#include <omp.h>

#include <string>

#include "core/error.hpp"
#include "model/force_passes.hpp"
#include "model/growth_model.hpp"

namespace foldkit {

ElasticBody::ElasticBody(const Points& X, const Tets& tets, const Points& normal,
                         const Eigen::VectorXd& y, const Eigen::VectorXd& mask,
                         const ModelParams& params, bool isotropic_growth)
    : nv_(X.rows()),
      nt_(tets.rows()),
      ntp_((tets.rows() + kLanes - 1) / kLanes * kLanes),
      tets_(tets),
      inc_(incidence(tets, X.rows())),
      p_(params),
      iso_(isotropic_growth),
      path_(simd_path()) {
  const TetReference ref = tet_reference(X, tets, normal, y, mask);
  nodes_.resize(4 * ntp_);
  vref_.resize(ntp_);
  ybar_.resize(ntp_);
  gr_.resize(ntp_);
  refb_.resize(kForceRefRows * ntp_);
  fallback_.resize(12 * ntp_);
  for (Eigen::Index ep = 0; ep < ntp_; ++ep) {
    const Eigen::Index e = ep < nt_ ? ep : nt_ - 1;  // padding: copies of the last tet
    for (int k = 0; k < 4; ++k) nodes_[4 * ep + k] = tets(e, k);
    vref_[ep] = ref.volume[e];
    ybar_[ep] = ref.ybar[e];
    gr_[ep] = ref.mask[e];
    const double* ai = &ref.ahat_inv[9 * e];
    double* b = &refb_[kForceRefRows * (ep / kLanes) * kLanes] + ep % kLanes;
    const int sr[6] = {0, 0, 0, 1, 1, 2}, sc[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k)
      b[k * kLanes] = ai[3 * sr[k]] * ai[3 * sc[k]] + ai[3 * sr[k] + 1] * ai[3 * sc[k] + 1] +
                      ai[3 * sr[k] + 2] * ai[3 * sc[k] + 2];
    for (int r = 0; r < 3; ++r) b[(6 + r) * kLanes] = ref.w[3 * e + r];
    b[9 * kLanes] = 1.0 / (6.0 * ref.volume[e]);
    for (int k = 0; k < 9; ++k) fallback_[12 * ep + k] = ai[k];
    for (int k = 0; k < 3; ++k) fallback_[12 * ep + 9 + k] = ref.n[3 * e + k];
  }
  vv_.resize(2 * ntp_);
  gm_.resize(ntp_);
  q_.resize(ntp_);
  energy_.resize(ntp_);
  jn_.resize(nv_);
  vn0_.resize(nv_);
  pn_.resize(nv_);
  x4_.resize(4 * nv_);
  slots_.resize(kForceSlot * ntp_ + kForceSlotPad);
}

namespace {
// Threads only pay off on real meshes; tiny test meshes run serially.
constexpr int kParallelMinTets = 4096;
}  // namespace

void ElasticBody::set_simd_path(SimdPath p) {
  if (!simd_path_supported(p))
    throw Error(std::string("ElasticBody: this CPU does not support ") + simd_path_name(p));
  path_ = p;
}

long ElasticBody::forces(const Points& x, double t, Points& f, double* energy) {
  static_assert(kForceBlock == kLanes);
  if (x.rows() != nv_) throw Error("ElasticBody::forces: position count mismatch");
  f.resize(nv_, 3);
  ForcePass c;
  c.x = x.data();
  c.x4 = x4_.data();
  c.nodes = nodes_.data();
  c.nt = static_cast<int>(nt_);
  c.nv = static_cast<int>(nv_);
  c.nb = static_cast<int>(ntp_ / kLanes);
  c.iso = iso_;
  c.want_e = energy != nullptr;
  c.H_inv = 1.0 / cortical_thickness(p_, t);
  c.amp = growth_amplitude(p_, t);
  c.K = p_.bulk;
  c.mug = p_.mu_grey;
  c.muw = p_.mu_white;
  c.off = inc_.offset.data();
  c.sl = inc_.slots.data();
  c.vref = vref_.data();
  c.ybar = ybar_.data();
  c.gr = gr_.data();
  c.refb = refb_.data();
  c.fallback = fallback_.data();
  c.vv = vv_.data();
  c.gm = gm_.data();
  c.q = q_.data();
  c.energy = energy_.data();
  c.jn = jn_.data();
  c.vn0 = vn0_.data();
  c.pn = pn_.data();
  c.out = slots_.data();
  c.f = f.data();
  const bool parallel = c.nt >= kParallelMinTets;
  prepare_force_claims(claims_.data(), c.nt, c.nv, c.nb, parallel ? omp_get_max_threads() : 1);
  c.claims = claims_.data();
  const long inverted = run_force_passes(c, parallel, path_);
  if (energy) {
    double s = 0.0;
    for (int e = 0; e < c.nt; ++e) s += energy_[e];
    *energy = s;
  }
  return inverted;
}

}  // namespace foldkit

#include "model/elastic_body.hpp"

#include <bit>
#include <cstdint>

#include "core/error.hpp"
#include "model/growth_model.hpp"

namespace foldkit {

namespace {
constexpr int kRefRows = 10;  // rows of refb_ per block
}

ElasticBody::ElasticBody(const Points& X, const Tets& tets, const Points& normal,
                         const Eigen::VectorXd& y, const Eigen::VectorXd& mask,
                         const ModelParams& params, bool isotropic_growth)
    : nv_(X.rows()),
      nt_(tets.rows()),
      ntp_((tets.rows() + kLanes - 1) / kLanes * kLanes),
      tets_(tets),
      inc_(incidence(tets, X.rows())),
      p_(params),
      iso_(isotropic_growth) {
  const TetReference ref = tet_reference(X, tets, normal, y, mask);
  nodes_.resize(4 * ntp_);
  vref_.resize(ntp_);
  ybar_.resize(ntp_);
  gr_.resize(ntp_);
  refb_.resize(kRefRows * ntp_);
  fallback_.resize(12 * ntp_);
  for (Eigen::Index ep = 0; ep < ntp_; ++ep) {
    const Eigen::Index e = ep < nt_ ? ep : nt_ - 1;  // padding: copies of the last tet
    for (int k = 0; k < 4; ++k) nodes_[4 * ep + k] = tets(e, k);
    vref_[ep] = ref.volume[e];
    ybar_[ep] = ref.ybar[e];
    gr_[ep] = ref.mask[e];
    const double* ai = &ref.ahat_inv[9 * e];
    double* b = &refb_[kRefRows * (ep / kLanes) * kLanes] + ep % kLanes;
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
  slots_.resize(12 * ntp_);
}

namespace {
constexpr int kParallelMinTets = 4096;

// exp(z) for z in [-746, 40] to a few ulp, branch-free so that it
// vectorises across tets: z = k ln2 + r, |r| <= ln2 / 2, exp(r) by its
// degree-13 Taylor polynomial (truncation below 1e-17), times 2^k built in
// the exponent bits.
inline double exp_small(double z) {
  constexpr double log2e = 1.4426950408889634, ln2_hi = 6.93147180369123816490e-01,
                   ln2_lo = 1.90821492927058770002e-10, shifter = 6755399441055744.0;  // 1.5 2^52
  z = z < -700.0 ? -700.0 : z;
  const double kd = z * log2e + shifter;
  const double k = kd - shifter;
  const double r = (z - k * ln2_hi) - k * ln2_lo;
  double p = 1.0 / 6227020800.0;
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // The low bits of kd hold k (two's complement); 2^k = (k + 1023) << 52.
  const std::uint64_t kb = std::bit_cast<std::uint64_t>(kd);
  const double two_k = std::bit_cast<double>((kb + 1023) << 52);
  return p * two_k;
}

// gm of growth_model.hpp with exp_small (same cut-off beyond z = 40).
inline double grey_matter_fast(double ybar, double H_inv, double gr) {
  const double z = 10.0 * (ybar * H_inv - 1.0);
  const double gm = gr / (1.0 + exp_small(z > 40.0 ? 40.0 : z));
  return z > 40.0 ? 0.0 : gm;
}

// inverse_cbrt (tet_mechanics.hpp) with the first guess's i / 3 done in
// double arithmetic, which vectorises; the guess is as good.
inline double inverse_cbrt_v(double J) {
  const std::int64_t i = std::bit_cast<std::int64_t>(J);
  const std::int64_t i3 = static_cast<std::int64_t>(static_cast<double>(i) * (1.0 / 3.0));
  double y = std::bit_cast<double>(static_cast<std::int64_t>(0x553ef0ff289dd796LL) - i3);
  constexpr double third = 1.0 / 3.0;
  for (int k = 0; k < 4; ++k) y = y * (4.0 - J * y * y * y) * third;
  return y;
}

// The arrays and constants of one forces() call, read by its passes. Each
// pass copies what it uses into locals first, so the loops see plain
// restrict-free pointers exactly as when they were written inline.
struct ForcePass {
  const double* x;   // #V x 3 positions, row-major
  const int* nodes;  // 4 per tet (padded)
  int nt, nv, nb;    // tets, nodes, blocks of kLanes tets
  bool iso, want_e;
  double H_inv, amp, K, mug, muw;
  const int* off;  // incidence offsets (#V + 1)
  const int* sl;   // incidence slots: 4 e + corner
  const double *vref, *ybar, *gr, *refb, *fallback;
  double *vv, *gm, *q, *energy, *jn, *vn0, *pn;
  double* out;  // 12 per tet: corner forces
  double* f;    // #V x 3 forces, row-major
};

constexpr int kBlock = 8;  // = ElasticBody::kLanes

// Pass 1 (tets): current and grown reference volumes, gm; adds the
// inverted tets to `inverted`. Called inside the parallel region.
inline void tet_volumes(const ForcePass& c, long& inverted) {
  const double* xp = c.x;
  const int* tp = c.nodes;
  const double *vref = c.vref, *ybar = c.ybar, *gr = c.gr;
  double *vv = c.vv, *gmv = c.gm;
  const double H_inv = c.H_inv, amp = c.amp;
  const int nt = c.nt, nb = c.nb;
  const bool iso = c.iso;
#pragma omp for schedule(static) reduction(+ : inverted)
  for (int b = 0; b < nb; ++b) {
    const int e0 = b * kBlock;
    long inv = 0;
#pragma omp simd reduction(+ : inv)
    for (int l = 0; l < kBlock; ++l) {
      const int e = e0 + l;
      const int* nd = tp + 4 * e;
      const double* p0 = xp + 3 * nd[0];
      const double* p1 = xp + 3 * nd[1];
      const double* p2 = xp + 3 * nd[2];
      const double* p3 = xp + 3 * nd[3];
      const double a00 = p1[0] - p0[0], a01 = p1[1] - p0[1], a02 = p1[2] - p0[2];
      const double a10 = p2[0] - p0[0], a11 = p2[1] - p0[1], a12 = p2[2] - p0[2];
      const double a20 = p3[0] - p0[0], a21 = p3[1] - p0[1], a22 = p3[2] - p0[2];
      const double det = a00 * (a11 * a22 - a12 * a21) + a01 * (a12 * a20 - a10 * a22) +
                         a02 * (a10 * a21 - a11 * a20);
      vv[2 * e] = det * (1.0 / 6.0);
      const double gm = grey_matter_fast(ybar[e], H_inv, gr[e]);
      const double g = tangential_growth(amp, gm);
      vv[2 * e + 1] = (iso ? g * g * g : g * g) * vref[e];
      gmv[e] = gm;
      inv += (!(det > 0.0) && e < nt) ? 1 : 0;
    }
    inverted += inv;
  }
}

// Pass 2 (nodes): nodal volume ratios J_n and grown reference volumes Vn0.
inline void nodal_volumes(const ForcePass& c) {
  const int *off = c.off, *sl = c.sl;
  const double* vv = c.vv;
  double *vn0 = c.vn0, *jn = c.jn;
  const int nv = c.nv;
#pragma omp for schedule(static)
  for (int i = 0; i < nv; ++i) {
    double s = 0.0, s0 = 0.0;
    for (int k = off[i]; k < off[i + 1]; ++k) {
      const int e = sl[k] >> 2;
      s += vv[2 * e];
      s0 += vv[2 * e + 1];
    }
    vn0[i] = 0.25 * s0;
    jn[i] = s / s0;
  }
}

// Pass 3 (tets): volumetric factor q_e = V0 K (Jv - 1) / 4, and the
// volumetric energy when wanted.
inline void volumetric_factors(const ForcePass& c) {
  const int* tp = c.nodes;
  const double *jn = c.jn, *vv = c.vv;
  double *qv = c.q, *ev = c.energy;
  const double K = c.K;
  const int nt = c.nt;
  const bool want_e = c.want_e;
#pragma omp for schedule(static)
  for (int e = 0; e < nt; ++e) {
    const int* nd = tp + 4 * e;
    const double jv = 0.25 * (jn[nd[0]] + jn[nd[1]] + jn[nd[2]] + jn[nd[3]]);
    qv[e] = 0.25 * vv[2 * e + 1] * K * (jv - 1.0);
    if (want_e) ev[e] = 0.5 * vv[2 * e + 1] * K * (jv - 1.0) * (jv - 1.0);
  }
}

// Pass 4 (nodes): nodal pressure p_n = sum q_e / Vn0.
inline void nodal_pressures(const ForcePass& c) {
  const int *off = c.off, *sl = c.sl;
  const double *qv = c.q, *vn0 = c.vn0;
  double* pn = c.pn;
  const int nv = c.nv;
#pragma omp for schedule(static)
  for (int i = 0; i < nv; ++i) {
    double s = 0.0;
    for (int k = off[i]; k < off[i + 1]; ++k) s += qv[sl[k] >> 2];
    pn[i] = s / vn0[i];
  }
}

// Corner forces of block b (kBlock tets from e0 = b kBlock) by the regular
// closed form dE/dA = V0 P M^T + pbar cof(A) / 6, M = (G Ahat)^-1, into
// out[12 e ...]; wdev[l] = V0 W_dev. Returns the bit mask of the lanes
// that fail its cheap regularity bound (their results are to be redone by
// irregular_tet_forces).
inline unsigned block_forces(const ForcePass& c, int b, double* wdev) {
  const double* xp = c.x;
  const int* tp = c.nodes;
  const double *pn = c.pn, *gmv = c.gm, *vv = c.vv;
  double* out = c.out;
  const double amp = c.amp, mug = c.mug, muw = c.muw;
  const bool iso = c.iso;
  const int e0 = b * kBlock;
  const double* rb = c.refb + kRefRows * e0;
  unsigned irregular = 0;
#pragma omp simd reduction(| : irregular)
  for (int l = 0; l < kBlock; ++l) {
    const int e = e0 + l;
    const int* nd = tp + 4 * e;
    const double* p0 = xp + 3 * nd[0];
    const double* p1 = xp + 3 * nd[1];
    const double* p2 = xp + 3 * nd[2];
    const double* p3 = xp + 3 * nd[3];
    const double pbar = 0.25 * (pn[nd[0]] + pn[nd[1]] + pn[nd[2]] + pn[nd[3]]);
    // a_rc = A(r, c): row r = coordinate, column c = edge.
    const double a00 = p1[0] - p0[0];
    const double a10 = p1[1] - p0[1];
    const double a20 = p1[2] - p0[2];
    const double a01 = p2[0] - p0[0];
    const double a11 = p2[1] - p0[1];
    const double a21 = p2[2] - p0[2];
    const double a02 = p3[0] - p0[0];
    const double a12 = p3[1] - p0[1];
    const double a22 = p3[2] - p0[2];
    const double gm = gmv[e];
    const double g = tangential_growth(amp, gm), ig = 1.0 / g, ig2 = ig * ig;
    const double mu = muw * (1.0 - gm) + mug * gm;
    const double V0 = vv[2 * e + 1];
    // T = M M^T, M = (G Ahat)^-1 = Ahat^-1 (I/g + (1 - 1/g) n n^T), Ahat^-1 n = w.
    const double kw = iso ? 0.0 : 1.0 - ig2;
    const double w0 = rb[6 * kBlock + l];
    const double w1 = rb[7 * kBlock + l];
    const double w2 = rb[8 * kBlock + l];
    const double t00 = ig2 * rb[0 * kBlock + l] + kw * w0 * w0;
    const double t01 = ig2 * rb[1 * kBlock + l] + kw * w0 * w1;
    const double t02 = ig2 * rb[2 * kBlock + l] + kw * w0 * w2;
    const double t11 = ig2 * rb[3 * kBlock + l] + kw * w1 * w1;
    const double t12 = ig2 * rb[4 * kBlock + l] + kw * w1 * w2;
    const double t22 = ig2 * rb[5 * kBlock + l] + kw * w2 * w2;
    // B = A M M^T = F M^T.
    const double b00 = a00 * t00 + a01 * t01 + a02 * t02;
    const double b01 = a00 * t01 + a01 * t11 + a02 * t12;
    const double b02 = a00 * t02 + a01 * t12 + a02 * t22;
    const double b10 = a10 * t00 + a11 * t01 + a12 * t02;
    const double b11 = a10 * t01 + a11 * t11 + a12 * t12;
    const double b12 = a10 * t02 + a11 * t12 + a12 * t22;
    const double b20 = a20 * t00 + a21 * t01 + a22 * t02;
    const double b21 = a20 * t01 + a21 * t11 + a22 * t12;
    const double b22 = a20 * t02 + a21 * t12 + a22 * t22;
    // cof(A) = d det(A) / dA: columns a1 x a2, a2 x a0, a0 x a1.
    const double B00 = a11 * a22 - a21 * a12;
    const double B10 = a21 * a02 - a01 * a22;
    const double B20 = a01 * a12 - a11 * a02;
    const double B01 = a12 * a20 - a22 * a10;
    const double B11 = a22 * a00 - a02 * a20;
    const double B21 = a02 * a10 - a12 * a00;
    const double B02 = a10 * a21 - a20 * a11;
    const double B12 = a20 * a01 - a00 * a21;
    const double B22 = a00 * a11 - a10 * a01;
    // J = det A det M, I1 = tr(F F^T) = <A M M^T, A>.
    const double detM = (iso ? ig2 * ig : ig2) * rb[9 * kBlock + l];
    const double J = (a00 * B00 + a10 * B10 + a20 * B20) * detM;
    const double I1 = b00 * a00 + b01 * a01 + b02 * a02 + b10 * a10 + b11 * a11 + b12 * a12 +
                      b20 * a20 + b21 * a21 + b22 * a22;
    const bool regular = J > 0.0 && 400.0 * J * J >= I1 * I1;
    irregular |= regular ? 0u : (1u << l);
    const double Js = regular ? J : 1.0;
    const double jm13 = inverse_cbrt_v(Js);
    const double jm23 = jm13 * jm13;
    // P = s1 F - s2 cof(F), and cof(F) M^T = det(M) cof(A), so
    // V0 P M^T + pbar cof(A) / 6 = V0 s1 B + (pbar / 6 - V0 s2 det M) cof(A).
    const double s1 = mu * jm23, s2 = s1 * I1 / (3.0 * Js);
    const double cb = V0 * s1, cc = pbar * (1.0 / 6.0) - V0 * s2 * detM;
    const double D00 = cb * b00 + cc * B00;
    const double D01 = cb * b01 + cc * B01;
    const double D02 = cb * b02 + cc * B02;
    const double D10 = cb * b10 + cc * B10;
    const double D11 = cb * b11 + cc * B11;
    const double D12 = cb * b12 + cc * B12;
    const double D20 = cb * b20 + cc * B20;
    const double D21 = cb * b21 + cc * B21;
    const double D22 = cb * b22 + cc * B22;
    // Corner forces -dE/dx: node 0 gets the row sums, node c + 1 -D(:, c).
    double* o = out + 12 * e;
    o[0] = D00 + D01 + D02;
    o[3] = -D00;
    o[6] = -D01;
    o[9] = -D02;
    o[1] = D10 + D11 + D12;
    o[4] = -D10;
    o[7] = -D11;
    o[10] = -D12;
    o[2] = D20 + D21 + D22;
    o[5] = -D20;
    o[8] = -D21;
    o[11] = -D22;
    wdev[l] = V0 * (0.5 * mu * (I1 * jm23 - 3.0));
  }
  return irregular;
}

// Corner forces of tet e (lane l of its block) by the general, inversion-
// safe stress of tet_mechanics.hpp; wdev_l = V0 W_dev.
void irregular_tet_forces(const ForcePass& c, int e, int l, double& wdev_l) {
  const double* xp = c.x;
  const int* nd = c.nodes + 4 * e;
  const double* rb = c.refb + kRefRows * (e - l);
  const Eigen::Vector3d x0(xp[3 * nd[0]], xp[3 * nd[0] + 1], xp[3 * nd[0] + 2]);
  Eigen::Matrix3d A, M;
  for (int cc = 0; cc < 3; ++cc)
    for (int r = 0; r < 3; ++r) A(r, cc) = xp[3 * nd[cc + 1] + r] - x0[r];
  const double gm = c.gm[e];
  const double ig = 1.0 / tangential_growth(c.amp, gm);
  const double mu = c.muw * (1.0 - gm) + c.mug * gm;
  const double c1 = c.iso ? 0.0 : 1.0 - ig;
  const double* fb = &c.fallback[12 * e];
  for (int r = 0; r < 3; ++r)
    for (int cc = 0; cc < 3; ++cc)
      M(r, cc) = ig * fb[3 * r + cc] + c1 * rb[(6 + r) * kBlock + l] * fb[9 + cc];
  const Eigen::Matrix3d F = A * M;
  Eigen::Matrix3d P;
  const double W = deviatoric_energy_stress(F, mu, P);
  const double* pn = c.pn;
  const double pbar = 0.25 * (pn[nd[0]] + pn[nd[1]] + pn[nd[2]] + pn[nd[3]]);
  Eigen::Matrix3d cofA;
  cofA.col(0) = A.col(1).cross(A.col(2));
  cofA.col(1) = A.col(2).cross(A.col(0));
  cofA.col(2) = A.col(0).cross(A.col(1));
  const Eigen::Matrix3d D = c.vv[2 * e + 1] * (P * M.transpose()) + (pbar / 6.0) * cofA;
  double* o = c.out + 12 * e;
  for (int r = 0; r < 3; ++r) {
    o[r] = D(r, 0) + D(r, 1) + D(r, 2);
    o[3 + r] = -D(r, 0);
    o[6 + r] = -D(r, 1);
    o[9 + r] = -D(r, 2);
  }
  wdev_l = c.vv[2 * e + 1] * W;
}

// Pass 5 (tets): corner forces, kBlock tets at a time with the regular
// closed form; tets that fail its regularity bound are redone one by one.
// Adds V0 W_dev to the tets' energies when wanted.
inline void corner_forces(const ForcePass& c) {
  const int nt = c.nt, nb = c.nb;
  double* ev = c.energy;
  const bool want_e = c.want_e;
#pragma omp for schedule(static)
  for (int b = 0; b < nb; ++b) {
    const int e0 = b * kBlock;
    double wdev[kBlock];  // V0 W_dev
    const unsigned irregular = block_forces(c, b, wdev);
    if (irregular)
      for (int l = 0; l < kBlock; ++l)
        if ((irregular >> l & 1u) && e0 + l < nt) irregular_tet_forces(c, e0 + l, l, wdev[l]);
    if (want_e)
      for (int l = 0; l < kBlock && e0 + l < nt; ++l) ev[e0 + l] += wdev[l];
  }
}

// Pass 6 (nodes): each node gathers its corner forces in incidence order.
inline void gather_forces(const ForcePass& c) {
  const int *off = c.off, *sl = c.sl;
  const double* out = c.out;
  double* fp = c.f;
  const int nv = c.nv;
#pragma omp for schedule(static)
  for (int i = 0; i < nv; ++i) {
    double fx = 0.0, fy = 0.0, fz = 0.0;
    for (int k = off[i]; k < off[i + 1]; ++k) {
      const double* o = out + 3 * sl[k];
      fx += o[0];
      fy += o[1];
      fz += o[2];
    }
    fp[3 * i] = fx;
    fp[3 * i + 1] = fy;
    fp[3 * i + 2] = fz;
  }
}
}  // namespace

long ElasticBody::forces(const Points& x, double t, Points& f, double* energy) {
  static_assert(kBlock == kLanes);
  if (x.rows() != nv_) throw Error("ElasticBody::forces: position count mismatch");
  f.resize(nv_, 3);
  ForcePass c;
  c.x = x.data();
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
  long inverted = 0;
  // Threads only pay off on real meshes; tiny test meshes run serially.
  // One parallel region; the implicit barrier after each pass's loop orders
  // the passes.
#pragma omp parallel if (c.nt >= kParallelMinTets)
  {
    tet_volumes(c, inverted);
    nodal_volumes(c);
    volumetric_factors(c);
    nodal_pressures(c);
    corner_forces(c);
    gather_forces(c);
  }
  if (energy) {
    double s = 0.0;
    for (int e = 0; e < c.nt; ++e) s += energy_[e];
    *energy = s;
  }
  return inverted;
}

}  // namespace foldkit

#include "model/tet10_body.hpp"

#include <Eigen/Dense>
#include <map>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "model/growth_model.hpp"
#include "model/tet_mechanics.hpp"

namespace foldkit {

namespace {
constexpr int kQ = 4;                        // quadrature points
constexpr double kQa = 0.5854101966249685;   // (5 + 3 sqrt 5) / 20
constexpr double kQb = 0.13819660112501052;  // (5 - sqrt 5) / 20
constexpr double kCornerShare = 1.0 / 36.0;  // HRZ lumping of the 10-node tet
constexpr double kEdgeShare = 4.0 / 27.0;

// dN/dL (barycentric derivatives) of the 10 shape functions at L, then
// dN/dxi_k = dN/dL_k - dN/dL_0 (xi_k = L_k, k = 1..3). out: 10 x 3.
void shape_gradients_xi(const double L[4], double out[10][3]) {
  double dL[10][4] = {};
  for (int i = 0; i < 4; ++i) dL[i][i] = 4.0 * L[i] - 1.0;  // L_i (2 L_i - 1)
  for (int e = 0; e < 6; ++e) {                             // 4 L_i L_j
    const int i = kTet10Edge[e][0], j = kTet10Edge[e][1];
    dL[4 + e][i] = 4.0 * L[j];
    dL[4 + e][j] = 4.0 * L[i];
  }
  for (int a = 0; a < 10; ++a)
    for (int k = 0; k < 3; ++k) out[a][k] = dL[a][k + 1] - dL[a][0];
}

void quad_point(int q, double L[4]) {
  for (int i = 0; i < 4; ++i) L[i] = i == q ? kQa : kQb;
}
}  // namespace

Tet10Mesh tet10_mesh(const Points& X, const Tets& tets) {
  Tet10Mesh m;
  m.tets.resize(tets.rows(), 10);
  std::map<std::pair<int, int>, int> edge;
  std::vector<Eigen::Vector3d> extra;
  const int nv = static_cast<int>(X.rows());
  for (Eigen::Index e = 0; e < tets.rows(); ++e) {
    for (int k = 0; k < 4; ++k) m.tets(e, k) = tets(e, k);
    for (int k = 0; k < 6; ++k) {
      int a = tets(e, kTet10Edge[k][0]), b = tets(e, kTet10Edge[k][1]);
      if (a > b) std::swap(a, b);
      auto [it, fresh] = edge.emplace(std::make_pair(a, b), nv + static_cast<int>(extra.size()));
      if (fresh) extra.push_back(0.5 * (X.row(a) + X.row(b)).transpose());
      m.tets(e, 4 + k) = it->second;
    }
  }
  m.X.resize(nv + static_cast<Eigen::Index>(extra.size()), 3);
  m.X.topRows(nv) = X;
  for (std::size_t i = 0; i < extra.size(); ++i)
    m.X.row(nv + static_cast<Eigen::Index>(i)) = extra[i].transpose();
  return m;
}

Tet10Body::Tet10Body(const Points& X, const Tets10& tets, const Points& normal,
                     const Eigen::VectorXd& y, const Eigen::VectorXd& mask,
                     const ModelParams& params)
    : nv_(X.rows()), tets_(tets), p_(params) {
  const Eigen::Index nt = tets.rows();
  if (normal.rows() != nt || mask.size() != nt || y.size() != nv_)
    throw Error("Tet10Body: array sizes do not match the mesh");
  n_.resize(3 * nt);
  ybar_.resize(nt);
  mask_.resize(nt);
  dndx_.resize(static_cast<std::size_t>(nt) * kQ * 30);
  vq_.resize(static_cast<std::size_t>(nt) * kQ);
  for (Eigen::Index e = 0; e < nt; ++e) {
    for (int k = 0; k < 3; ++k) n_[3 * e + k] = normal(e, k);
    ybar_[e] = 0.25 * (y[tets(e, 0)] + y[tets(e, 1)] + y[tets(e, 2)] + y[tets(e, 3)]);
    mask_[e] = mask[e];
    for (int q = 0; q < kQ; ++q) {
      double L[4], g[10][3];
      quad_point(q, L);
      shape_gradients_xi(L, g);
      Eigen::Matrix3d J0 = Eigen::Matrix3d::Zero();  // dX/dxi
      for (int a = 0; a < 10; ++a)
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) J0(r, c) += X(tets(e, a), r) * g[a][c];
      const double det = J0.determinant();
      if (!(det > 0.0))
        throw Error("10-node tet " + std::to_string(e) + " has a non-positive Jacobian");
      const Eigen::Matrix3d JiT = J0.inverse().transpose();
      double* d = &dndx_[(static_cast<std::size_t>(e) * kQ + q) * 30];
      for (int a = 0; a < 10; ++a) {
        const Eigen::Vector3d gx = JiT * Eigen::Vector3d(g[a][0], g[a][1], g[a][2]);
        for (int k = 0; k < 3; ++k) d[3 * a + k] = gx[k];
      }
      vq_[static_cast<std::size_t>(e) * kQ + q] = det / 24.0;
    }
  }
}

double Tet10Body::forces(const Points& x, double t, Points& f, long* inverted) const {
  if (x.rows() != nv_) throw Error("Tet10Body::forces: position count mismatch");
  f.setZero(nv_, 3);
  const double H = cortical_thickness(p_, t), amp = growth_amplitude(p_, t);
  double energy = 0.0;
  long inv = 0;
  for (Eigen::Index e = 0; e < tets_.rows(); ++e) {
    const double gm = grey_matter_indicator(ybar_[e], H, mask_[e]);
    const double g = tangential_growth(amp, gm);
    const double mu = p_.mu_white * (1.0 - gm) + p_.mu_grey * gm;
    const Eigen::Vector3d n(n_[3 * e], n_[3 * e + 1], n_[3 * e + 2]);
    // G^-1 = I / g + (1 - 1/g) n n^T (symmetric), det G = g^2.
    const Eigen::Matrix3d Gi =
        Eigen::Matrix3d::Identity() / g + (1.0 - 1.0 / g) * (n * n.transpose());
    const double detG = g * g;
    Eigen::Matrix3d D[kQ], cofGi[kQ];  // per point: V0_q P G^-T, cof(F) G^-T
    double V0 = 0.0, JV = 0.0;
    for (int q = 0; q < kQ; ++q) {
      const double* d = &dndx_[(static_cast<std::size_t>(e) * kQ + q) * 30];
      Eigen::Matrix3d Fa = Eigen::Matrix3d::Zero();  // dx/dX
      for (int a = 0; a < 10; ++a) {
        const auto xa = x.row(tets_(e, a));
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Fa(r, c) += xa[r] * d[3 * a + c];
      }
      const Eigen::Matrix3d F = Fa * Gi;
      const double v0q = detG * vq_[static_cast<std::size_t>(e) * kQ + q];
      Eigen::Matrix3d P;
      energy += v0q * deviatoric_energy_stress(F, mu, P);
      Eigen::Matrix3d cof;
      cof.col(0) = F.col(1).cross(F.col(2));
      cof.col(1) = F.col(2).cross(F.col(0));
      cof.col(2) = F.col(0).cross(F.col(1));
      const double J = F.col(0).dot(cof.col(0));
      if (!(J > 0.0)) ++inv;
      D[q] = v0q * P * Gi;  // Gi symmetric: G^-T = G^-1
      cofGi[q] = v0q * cof * Gi;
      V0 += v0q;
      JV += v0q * J;
    }
    const double jbar = JV / V0;
    energy += 0.5 * V0 * p_.bulk * (jbar - 1.0) * (jbar - 1.0);
    // d/dx_a of V0 K/2 (Jbar - 1)^2 = K (Jbar - 1) sum_q V0_q cof(F_q) G^-T dN_a/dX.
    const double kp = p_.bulk * (jbar - 1.0);
    for (int q = 0; q < kQ; ++q) {
      const Eigen::Matrix3d S = D[q] + kp * cofGi[q];
      const double* d = &dndx_[(static_cast<std::size_t>(e) * kQ + q) * 30];
      for (int a = 0; a < 10; ++a) {
        const Eigen::Vector3d fa = S * Eigen::Vector3d(d[3 * a], d[3 * a + 1], d[3 * a + 2]);
        f.row(tets_(e, a)) -= fa.transpose();
      }
    }
  }
  if (inverted) *inverted = inv;
  return energy;
}

std::vector<double> Tet10Body::lumped_volume0(double t) const {
  std::vector<double> m(static_cast<std::size_t>(nv_), 0.0);
  const double H = cortical_thickness(p_, t), amp = growth_amplitude(p_, t);
  for (Eigen::Index e = 0; e < tets_.rows(); ++e) {
    const double g = tangential_growth(amp, grey_matter_indicator(ybar_[e], H, mask_[e]));
    double v = 0.0;
    for (int q = 0; q < kQ; ++q) v += vq_[static_cast<std::size_t>(e) * kQ + q];
    v *= g * g;
    for (int a = 0; a < 10; ++a)
      m[static_cast<std::size_t>(tets_(e, a))] += (a < 4 ? kCornerShare : kEdgeShare) * v;
  }
  return m;
}

}  // namespace foldkit

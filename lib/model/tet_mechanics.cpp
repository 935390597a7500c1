#include "model/tet_mechanics.hpp"

// Eigen 3.4 JacobiSVD trips a false -Wmaybe-uninitialized at -O3.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#include <string>

#include "core/error.hpp"

namespace foldkit {

TetReference tet_reference(const Points& X, const Tets& tets, const Points& normal,
                           const Eigen::VectorXd& y, const Eigen::VectorXd& mask) {
  const Eigen::Index nt = tets.rows();
  if (normal.rows() != nt || mask.size() != nt)
    throw Error("tet_reference: tet_normal/growth_mask do not match the tet count");
  if (y.size() != X.rows()) throw Error("tet_reference: distance_to_surface size mismatch");
  TetReference r;
  r.ahat_inv.resize(9 * nt);
  r.w.resize(3 * nt);
  r.n.resize(3 * nt);
  r.volume.resize(nt);
  r.ybar.resize(nt);
  r.mask.resize(nt);
  for (Eigen::Index e = 0; e < nt; ++e) {
    const Eigen::Vector3d x0 = X.row(tets(e, 0)).transpose();
    Eigen::Matrix3d A;
    for (int k = 0; k < 3; ++k) A.col(k) = X.row(tets(e, k + 1)).transpose() - x0;
    const double det = A.determinant();
    if (!(det > 0.0))
      throw Error("tet " + std::to_string(e) + " has non-positive reference volume " +
                  std::to_string(det / 6.0));
    const Eigen::Matrix3d Ai = A.inverse();
    const Eigen::Vector3d n = normal.row(e).transpose();
    if (!(std::fabs(n.norm() - 1.0) < 1e-6))
      throw Error("tet_normal of tet " + std::to_string(e) + " is not a unit vector");
    const Eigen::Vector3d w = Ai * n;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.ahat_inv[9 * e + 3 * i + j] = Ai(i, j);
    for (int i = 0; i < 3; ++i) {
      r.w[3 * e + i] = w[i];
      r.n[3 * e + i] = n[i];
    }
    r.volume[e] = det / 6.0;
    r.ybar[e] = 0.25 * (y[tets(e, 0)] + y[tets(e, 1)] + y[tets(e, 2)] + y[tets(e, 3)]);
    r.mask[e] = mask[e];
  }
  return r;
}

namespace {
// dW/ds_i of W = mu/2 (I1 J^-2/3 - 3) at singular values s.
inline double dW(const double s[3], int i, double mu) {
  const double I1 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  const double J = s[0] * s[1] * s[2];
  const double jm23 = 1.0 / std::cbrt(J * J);
  return mu * jm23 * (s[i] - I1 / (3.0 * s[i]));
}
// d2W/(ds_a ds_j), j != a.
inline double d2W(const double s[3], int a, int j, double mu) {
  const double I1 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  const double J = s[0] * s[1] * s[2];
  const double jm23 = 1.0 / std::cbrt(J * J);
  return mu * jm23 * (-2.0 / (3.0 * s[j]) * (s[a] - I1 / (3.0 * s[a])) - 2.0 * s[j] / (3.0 * s[a]));
}
}  // namespace

double deviatoric_energy_stress_svd(const Eigen::Matrix3d& F, double mu, Eigen::Matrix3d& P) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Vector3d sv = svd.singularValues();  // descending, >= 0
  // Signed SVD: make U and V rotations; the sign goes to the smallest value.
  if (U.determinant() < 0) {
    U.col(2) *= -1.0;
    sv[2] = -sv[2];
  }
  if (V.determinant() < 0) {
    V.col(2) *= -1.0;
    sv[2] = -sv[2];
  }
  // Index 0 = smallest (signed), 1, 2 the others.
  const double s1 = sv[2];
  double s[3] = {s1, sv[1], sv[0]};
  double pd[3], W;
  if (s1 >= kSvdEps) {
    const double J = s[0] * s[1] * s[2];
    W = 0.5 * mu * ((s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) / std::cbrt(J * J) - 3.0);
    for (int i = 0; i < 3; ++i) pd[i] = dW(s, i, mu);
  } else {
    double c[3] = {kSvdEps, s[1], s[2]};
    const double J = c[0] * c[1] * c[2];
    const double W0 =
        0.5 * mu * ((c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / std::cbrt(J * J) - 3.0);
    const double d1 = dW(c, 0, mu);
    const double ds = s1 - kSvdEps;
    W = W0 + ds * d1;
    pd[0] = d1;
    pd[1] = dW(c, 1, mu) + ds * d2W(c, 0, 1, mu);
    pd[2] = dW(c, 2, mu) + ds * d2W(c, 0, 2, mu);
  }
  const Eigen::Vector3d d(pd[2], pd[1], pd[0]);  // back to SVD order
  P = U * d.asDiagonal() * V.transpose();
  return W;
}

}  // namespace foldkit

#pragma GCC diagnostic pop

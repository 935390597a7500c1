// Per-tet mechanics of the growth model (docs/design.md section 4): the reference
// data precomputed once per tet, and the deviatoric neo-Hookean energy and
// stress of one deformation gradient.
//
// Energy density (per unit grown reference volume) of the deviatoric part:
//   W(F) = mu/2 (tr(F^T F) J^(-2/3) - 3),  J = det F.
// The volumetric part K/2 (J_vol - 1)^2 uses nodal volume ratios and lives in
// elastic_body.hpp.
//
// Inversion-safe branch (smallest singular value of F below kSvdEps = 0.1, or
// J <= 0), as in Tallinen's code: with the signed SVD F = U diag(s) V^T
// (U, V rotations, s1 the smallest, negative for an inverted tet), W is
// continued linearly in s1 below eps:
//   W_ext(s) = W(eps, s2, s3) + (s1 - eps) dW/ds1(eps, s2, s3),
// and P = U diag(dW_ext/ds) V^T. W_ext meets W with matching first
// derivatives at s1 = eps, so the forces are the exact gradient of this
// extended energy in both branches (not only of the regular one); the
// extension keeps a restoring force of bounded slope for inverted tets.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

constexpr double kSvdEps = 0.1;

// Reference data of every tet, one fixed-size block per tet (arrays by
// quantity, so each pass of the force loop streams only what it uses).
struct TetReference {
  // #T blocks of 9: Ahat^-1 row-major, Ahat = [X2-X1, X3-X1, X4-X1] (columns)
  std::vector<double> ahat_inv;
  // #T blocks of 3: w = Ahat^-1 n, and the unit tet normal n
  std::vector<double> w, n;
  // #T: reference volume det(Ahat)/6 (> 0), mean reference distance to
  // surface of the 4 nodes, growth mask gr
  std::vector<double> volume, ybar, mask;
};

// Precomputes TetReference. Throws Error naming the tet when a reference
// volume is not positive or a normal is not of unit length (within 1e-6).
//   X       #V x 3 reference positions
//   tets    #T x 4
//   normal  #T x 3 unit normals
//   y       #V distance to surface
//   mask    #T growth mask
TetReference tet_reference(const Points& X, const Tets& tets, const Points& normal,
                           const Eigen::VectorXd& y, const Eigen::VectorXd& mask);

// J^(-1/3) for J > 0 to full double precision: a bit-level first guess
// (within ~4%) and four Newton steps on y^-3 = J (error 2 e^2 per step).
// About three times faster than 1 / std::cbrt(J) in the force loop.
inline double inverse_cbrt(double J) {
  std::uint64_t i;
  std::memcpy(&i, &J, sizeof i);
  i = 0x553ef0ff289dd796ULL - i / 3;
  double y;
  std::memcpy(&y, &i, sizeof y);
  constexpr double third = 1.0 / 3.0;
  for (int k = 0; k < 4; ++k) y = y * (4.0 - J * y * y * y) * third;
  return y;
}

// Inversion-safe branch of deviatoric_energy_stress (rarely taken).
double deviatoric_energy_stress_svd(const Eigen::Matrix3d& F, double mu, Eigen::Matrix3d& P);

// Deviatoric energy density W(F) (returned) and its first Piola stress
// P = dW/dF. Chooses the regular closed form when J > 0 and the smallest
// singular value is >= kSvdEps, else the inversion-safe branch. *svd is set
// to whether that branch was taken.
inline double deviatoric_energy_stress(const Eigen::Matrix3d& F, double mu, Eigen::Matrix3d& P,
                                       bool* svd = nullptr) {
  // cof(F) = dJ/dF, columns f1 x f2, f2 x f0, f0 x f1.
  Eigen::Matrix3d cof;
  cof.col(0) = F.col(1).cross(F.col(2));
  cof.col(1) = F.col(2).cross(F.col(0));
  cof.col(2) = F.col(0).cross(F.col(1));
  const double J = F.col(0).dot(cof.col(0));
  const double I1 = F.squaredNorm();
  // lambda_min(F^T F) >= J^2 / (lambda_mid lambda_max) >= 4 J^2 / I1^2, so
  // 400 J^2 >= I1^2 proves s_min >= 0.1 without an eigen-solve.
  bool regular = J > 0.0 && 400.0 * J * J >= I1 * I1;
  if (!regular && J > 0.0) {
    // Exact smallest eigenvalue of C = F^T F (closed form for symmetric 3x3).
    const Eigen::Matrix3d C = F.transpose() * F;
    const double q = C.trace() / 3.0;
    const double p1 = C(0, 1) * C(0, 1) + C(0, 2) * C(0, 2) + C(1, 2) * C(1, 2);
    const double p2 = (C(0, 0) - q) * (C(0, 0) - q) + (C(1, 1) - q) * (C(1, 1) - q) +
                      (C(2, 2) - q) * (C(2, 2) - q) + 2.0 * p1;
    const double pp = std::sqrt(p2 / 6.0);
    double lmin = q;
    if (pp > 0) {
      const Eigen::Matrix3d B = (C - q * Eigen::Matrix3d::Identity()) / pp;
      const double r = std::fmax(-1.0, std::fmin(1.0, B.determinant() / 2.0));
      const double phi = std::acos(r) / 3.0;
      lmin = q + 2.0 * pp * std::cos(phi + 2.0943951023931954923);
    }
    regular = lmin >= kSvdEps * kSvdEps;
  }
  if (svd) *svd = !regular;
  if (!regular) return deviatoric_energy_stress_svd(F, mu, P);
  const double jm13 = inverse_cbrt(J);
  const double jm23 = jm13 * jm13;
  // P = mu J^-2/3 (F - I1/3 F^-T), F^-T = cof / J.
  P = (mu * jm23) * F - (mu * jm23 * I1 / (3.0 * J)) * cof;
  return 0.5 * mu * (I1 * jm23 - 3.0);
}

}  // namespace foldkit

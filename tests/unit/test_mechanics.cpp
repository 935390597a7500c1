// Mechanics of the growth model: the kernel's stress is the derivative of its
// energy, the assembled forces are minus the finite-difference gradient of
// the total energy (regular and inversion-safe branches), rigid motions give
// no force, isotropic growth is stress free.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <random>

#include "grow_test_mesh.hpp"
#include "model/elastic_body.hpp"
#include "model/growth_model.hpp"
#include "model/tet_mechanics.hpp"

using namespace foldkit;
using foldkit::testing::grid_state;

namespace {

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
  return q.normalized().toRotationMatrix();
}

// Central-difference check of P = dW/dF.
void check_kernel_gradient(const Eigen::Matrix3d& F, double mu, bool expect_svd) {
  Eigen::Matrix3d P, Pd;
  bool svd = false;
  deviatoric_energy_stress(F, mu, P, &svd);
  EXPECT_EQ(svd, expect_svd) << F;
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Eigen::Matrix3d Fp = F, Fm = F;
      Fp(i, j) += h;
      Fm(i, j) -= h;
      const double wp = deviatoric_energy_stress(Fp, mu, Pd);
      const double wm = deviatoric_energy_stress(Fm, mu, Pd);
      EXPECT_NEAR(P(i, j), (wp - wm) / (2 * h), 1e-6 * (1.0 + P.norm())) << "F=\n" << F;
    }
}

}  // namespace

TEST(TetMechanics, KernelStressIsEnergyDerivativeRegular) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  for (int r = 0; r < 20; ++r) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 9; ++i) F.data()[i] += U(rng);
    check_kernel_gradient(F, 1.1, false);
  }
}

TEST(TetMechanics, KernelStressIsEnergyDerivativeInversionSafe) {
  std::mt19937 rng(2);
  const double smallest[] = {0.07, 0.02, -0.05, -0.3, 0.095};
  for (double s1 : smallest) {
    for (int r = 0; r < 4; ++r) {
      const Eigen::Matrix3d F =
          random_rotation(rng) * Eigen::Vector3d(s1, 0.9, 1.3).asDiagonal() * random_rotation(rng);
      check_kernel_gradient(F, 1.0, true);
    }
  }
}

TEST(TetMechanics, KernelBranchesAgreeAtThreshold) {
  // Energy and stress are continuous across s_min = 0.1 (C1 extension).
  std::mt19937 rng(3);
  const Eigen::Matrix3d R1 = random_rotation(rng), R2 = random_rotation(rng);
  Eigen::Matrix3d Pa, Pb;
  bool sa, sb;
  const double wa = deviatoric_energy_stress(
      R1 * Eigen::Vector3d(kSvdEps + 1e-9, 1.0, 1.2).asDiagonal() * R2, 1.0, Pa, &sa);
  const double wb = deviatoric_energy_stress(
      R1 * Eigen::Vector3d(kSvdEps - 1e-9, 1.0, 1.2).asDiagonal() * R2, 1.0, Pb, &sb);
  EXPECT_FALSE(sa);
  EXPECT_TRUE(sb);
  EXPECT_NEAR(wa, wb, 1e-7);
  EXPECT_LT((Pa - Pb).norm(), 1e-6);
}

TEST(TetMechanics, KernelAtIdentityAndRotationIsStressFree) {
  std::mt19937 rng(4);
  Eigen::Matrix3d P;
  EXPECT_NEAR(deviatoric_energy_stress(Eigen::Matrix3d::Identity(), 1.0, P), 0.0, 1e-15);
  EXPECT_LT(P.norm(), 1e-14);
  const Eigen::Matrix3d R = random_rotation(rng);
  EXPECT_NEAR(deviatoric_energy_stress(R, 1.0, P), 0.0, 1e-14);
  EXPECT_LT(P.norm(), 1e-13);
}

TEST(TetMechanics, InvertedKernelPushesBack) {
  // A tet flattened through itself: stress along the inverted direction
  // drives the stretch back up (dW/ds1 < 0 for s1 < eps).
  Eigen::Matrix3d P;
  const Eigen::Matrix3d F = Eigen::Vector3d(-0.2, 1.0, 1.0).asDiagonal();
  deviatoric_energy_stress(F, 1.0, P);
  EXPECT_LT(P(0, 0), 0.0);
  EXPECT_TRUE(P.allFinite());
}

namespace {

struct Body {
  State s;
  ModelParams p;
};

Body small_body(int n, unsigned seed, double jitter) {
  Body b;
  b.s = grid_state(n, 0.1);
  b.p.thickness_initial = 0.08;
  b.p.thickening = 0.05;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-jitter, jitter);
  for (Eigen::Index i = 0; i < b.s.x.rows(); ++i)
    for (int c = 0; c < 3; ++c) b.s.x(i, c) = 1.1 * b.s.X(i, c) + U(rng);
  for (Eigen::Index e = 0; e < b.s.growth_mask.size(); ++e)
    b.s.growth_mask[e] = 0.5 + 0.5 * std::sin(double(e));
  return b;
}

// max |a_ij|, as a plain loop: Eigen's vectorised cwiseAbs().maxCoeff()
// trips a false GCC 12 -Wmaybe-uninitialized with AVX-512.
double max_abs(const Points& a) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a.data()[i]));
  return m;
}

double total_energy(ElasticBody& body, const Points& x, double t) {
  Points f;
  double E = 0;
  body.forces(x, t, f, &E);
  return E;
}

// Max over all coordinates of |f + dE/dx| relative to max |f|.
double gradient_error(ElasticBody& body, const Points& x0, double t) {
  Points f;
  body.forces(x0, t, f);
  const double h = 1e-7;
  double err = 0.0;
  Points x = x0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double v = x(i, c);
      x(i, c) = v + h;
      const double ep = total_energy(body, x, t);
      x(i, c) = v - h;
      const double em = total_energy(body, x, t);
      x(i, c) = v;
      err = std::max(err, std::fabs(f(i, c) + (ep - em) / (2 * h)));
    }
  return err / max_abs(f);
}

}  // namespace

TEST(ElasticBody, ForcesAreMinusEnergyGradientRegular) {
  for (unsigned seed : {11u, 12u}) {
    Body b = small_body(2, seed, 0.01);
    ElasticBody body(b.s.X, b.s.tets, b.s.tet_normal, b.s.y, b.s.growth_mask, b.p);
    Points f;
    EXPECT_EQ(body.forces(b.s.x, 0.4, f), 0);
    EXPECT_LT(gradient_error(body, b.s.x, 0.4), 1e-6);
  }
}

TEST(ElasticBody, ForcesAreMinusEnergyGradientWithInvertedTets) {
  Body b = small_body(2, 13, 0.01);
  // Push one interior node through the opposite faces of its tets.
  const int centre = 13;  // (1,1,1) of the 3x3x3 grid
  b.s.x.row(centre) += Eigen::RowVector3d(0.2, -0.15, 0.05);
  ElasticBody body(b.s.X, b.s.tets, b.s.tet_normal, b.s.y, b.s.growth_mask, b.p);
  Points f;
  EXPECT_GT(body.forces(b.s.x, 0.3, f), 0) << "expected inverted tets";
  EXPECT_LT(gradient_error(body, b.s.x, 0.3), 1e-6);
}

TEST(ElasticBody, RigidMotionGivesNoForceAndForcesRotateWithBody) {
  Body b = small_body(3, 21, 0.0);
  ElasticBody body(b.s.X, b.s.tets, b.s.tet_normal, b.s.y, b.s.growth_mask, b.p);
  std::mt19937 rng(5);
  const Eigen::Matrix3d R = random_rotation(rng);
  const Eigen::RowVector3d c(0.3, -0.2, 0.5);
  Points x = (b.s.X * R.transpose()).rowwise() + c;
  Points f;
  double E = 1;
  body.forces(x, 0.0, f, &E);  // t = 0: no growth
  EXPECT_LT(max_abs(f), 1e-13);
  EXPECT_NEAR(E, 0.0, 1e-14);

  // Grown and deformed: total force and torque vanish, forces co-rotate.
  Body d = small_body(3, 22, 0.01);
  ElasticBody bd(d.s.X, d.s.tets, d.s.tet_normal, d.s.y, d.s.growth_mask, d.p);
  Points f1, f2;
  bd.forces(d.s.x, 0.5, f1);
  Points xr = (d.s.x * R.transpose()).rowwise() + c;
  bd.forces(xr, 0.5, f2);
  const double scale = max_abs(f1);
  EXPECT_GT(scale, 1e-6);
  EXPECT_LT(max_abs(Points(f2 - f1 * R.transpose())), 1e-12 * scale * 100);
  Eigen::Vector3d total = f1.colwise().sum().transpose(), torque = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < f1.rows(); ++i)
    torque += d.s.x.row(i).transpose().cross(f1.row(i).transpose());
  EXPECT_LT(total.norm(), 1e-12 * scale * f1.rows());
  EXPECT_LT(torque.norm(), 1e-12 * scale * f1.rows());
}

TEST(ElasticBody, IsotropicGrowthScaledShapeIsStressFree) {
  Body b = small_body(3, 31, 0.0);
  b.p.thickness_initial = 1e13;  // gm = mask everywhere
  for (Eigen::Index e = 0; e < b.s.growth_mask.size(); ++e) b.s.growth_mask[e] = 1.0;
  ElasticBody body(b.s.X, b.s.tets, b.s.tet_normal, b.s.y, b.s.growth_mask, b.p, true);
  // With H huge, gm = 1 / (1 + e^-10) on every tet.
  const double t = 0.3, g = 1.0 + b.p.alpha * t / (1.0 + std::exp(-10.0));
  Points f;
  double E = 1;
  body.forces(g * b.s.X, t, f, &E);
  EXPECT_LT(max_abs(f), 1e-12);
  EXPECT_NEAR(E, 0.0, 1e-15);
  // Grown reference nodal volumes sum to g^3 times the box volume.
  double V = 0;
  for (double v : body.nodal_volume0()) V += v;
  EXPECT_NEAR(V, g * g * g * std::pow(0.3, 3), 1e-14);
}

TEST(ElasticBody, IsotropicGrowthRelaxesToScaledShape) {
  // Starting from the ungrown shape, damped dynamics reach g X up to a rigid
  // motion: every edge is g times its reference length.
  Body b = small_body(2, 41, 0.0);
  b.p.thickness_initial = 1e13;
  for (Eigen::Index e = 0; e < b.s.growth_mask.size(); ++e) b.s.growth_mask[e] = 1.0;
  ElasticBody body(b.s.X, b.s.tets, b.s.tet_normal, b.s.y, b.s.growth_mask, b.p, true);
  const double t = 0.2, g = 1.0 + b.p.alpha * t / (1.0 + std::exp(-10.0)), h = 0.1;
  const double rho = 0.01, dt = 0.05 * std::sqrt(rho * h * h / 5.0), gamma = 200.0;
  Points x = b.s.X, v = Points::Zero(x.rows(), 3), f;
  for (int it = 0; it < 3000; ++it) {
    body.forces(x, t, f);
    const auto& vn0 = body.nodal_volume0();
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double m = rho * vn0[i];
      v.row(i) += (f.row(i) - gamma * m * v.row(i)) / m * dt;
      x.row(i) += v.row(i) * dt;
    }
  }
  double worst = 0;
  for (Eigen::Index e = 0; e < b.s.tets.rows(); ++e)
    for (int a = 0; a < 4; ++a)
      for (int c = a + 1; c < 4; ++c) {
        const double L = (x.row(b.s.tets(e, a)) - x.row(b.s.tets(e, c))).norm();
        const double L0 = (b.s.X.row(b.s.tets(e, a)) - b.s.X.row(b.s.tets(e, c))).norm();
        worst = std::max(worst, std::fabs(L / (g * L0) - 1.0));
      }
  EXPECT_LT(worst, 1e-6);
}

TEST(GrowthModel, IndicatorThicknessAndTensor) {
  ModelParams p;
  EXPECT_NEAR(cortical_thickness(p, 0.5), 2.48 / 59 + 0.5 * 0.3 / 59, 1e-15);
  EXPECT_DOUBLE_EQ(grey_matter_indicator(0.0, 0.04, 1.0), 1.0 / (1.0 + std::exp(-10.0)));
  EXPECT_DOUBLE_EQ(grey_matter_indicator(0.04, 0.04, 0.5), 0.25);
  EXPECT_EQ(grey_matter_indicator(1.0, 0.04, 1.0), 0.0);
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Matrix3d G = growth_tensor(1.5, n);
  EXPECT_NEAR((G * n - n).norm(), 0.0, 1e-15);
  EXPECT_NEAR(G.determinant(), 2.25, 1e-14);
}

TEST(TetMechanics, InverseCubeRootIsExactToRounding) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-30.0, 30.0);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double J = std::exp(U(rng));
    worst = std::max(worst, std::fabs(inverse_cbrt(J) * std::cbrt(J) - 1.0));
  }
  EXPECT_LT(worst, 2e-15);
  EXPECT_DOUBLE_EQ(inverse_cbrt(8.0), 0.5);
  EXPECT_DOUBLE_EQ(inverse_cbrt(1.0), 1.0);
}

// GCC 12 false positive (-Wmaybe-uninitialized) inside Eigen's AVX-512 packet
// code on -march=native builds of an AVX-512 machine.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// Quadratic 10-node tets (lib/model/tet10_body): patch test (a homogeneous
// deformation gives the exact energy and stress), rigid rotation and
// stress-free growth give no force, forces are minus the energy gradient,
// HRZ masses are positive, and pure bending matches the beam energy of
// linear elasticity (which linear tets overestimate: shear locking).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <random>

#include "model/elastic_body.hpp"
#include "model/growth_model.hpp"
#include "model/slab_scene.hpp"
#include "model/tet10_body.hpp"
#include "model/tet_mechanics.hpp"
#include "support/slab_fixture.hpp"

using namespace foldkit;

namespace {

// A box of nx x ny x nz Kuhn cells of edge a (the slab scene's mesh), as
// 10-node tets; no growth (alpha 0), mu = 1 everywhere, K = 5.
struct Box {
  State s;
  Tet10Mesh m;
  ModelParams p;
};
Box box(int nx, int ny, int nz, double a, double alpha = 0.0) {
  Box b;
  b.s = slab_scene(test_slab_box(nx, ny, nz, a));
  b.m = tet10_mesh(b.s.X, b.s.tets);
  b.p.mu_grey = b.p.mu_white = 1.0;
  b.p.bulk = 5.0;
  b.p.alpha = alpha;
  b.p.thickening = 0;
  b.p.thickness_initial = 1.0;
  return b;
}
Tet10Body body(const Box& b, const Eigen::VectorXd& y) {
  return Tet10Body(b.m.X, b.m.tets, b.s.tet_normal, y, b.s.growth_mask, b.p);
}
Eigen::VectorXd zeros(const Box& b) {
  return Eigen::VectorXd::Zero(b.m.X.rows());
}
bool on_boundary(const Eigen::RowVector3d& X, const Eigen::Vector3d& L) {
  for (int k = 0; k < 3; ++k)
    if (X[k] < 1e-12 || X[k] > L[k] - 1e-12) return true;
  return false;
}

}  // namespace

TEST(Tet10Body, MeshHasOneNodePerEdgeAtItsMidpoint) {
  const Box b = box(2, 1, 1, 0.5);
  // 2 x 1 x 1 cells, counted by hand: 12 corners; edges: grid edges
  // 8 (x) + 6 (y) + 6 (z), one diagonal per square face (4 xy + 4 xz + 3
  // yz), one body diagonal per cell (2): 33 edge nodes.
  const Eigen::Index nv = b.s.X.rows(), nt = b.s.tets.rows();
  EXPECT_EQ(nv, 12);
  EXPECT_EQ(nt, 12);
  for (Eigen::Index e = 0; e < nt; ++e)
    for (int k = 0; k < 6; ++k) {
      const Eigen::RowVector3d mid = 0.5 * (b.m.X.row(b.m.tets(e, kTet10Edge[k][0])) +
                                            b.m.X.row(b.m.tets(e, kTet10Edge[k][1])));
      EXPECT_LT((b.m.X.row(b.m.tets(e, 4 + k)) - mid).norm(), 1e-15);
      EXPECT_GE(b.m.tets(e, 4 + k), nv);
    }
  EXPECT_EQ(b.m.X.rows(), nv + 33);
}

TEST(Tet10Body, PatchTestHomogeneousDeformationIsExact) {
  const Box b = box(2, 2, 2, 0.5);
  const Tet10Body tb = body(b, zeros(b));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity(), H;
  for (int i = 0; i < 9; ++i) {
    F.data()[i] += U(rng);
    H.data()[i] = U(rng);
  }
  Points x = b.m.X, f, hx = b.m.X;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    x.row(i) = (F * b.m.X.row(i).transpose()).transpose();
    hx.row(i) = (H * b.m.X.row(i).transpose()).transpose();
  }
  const double E = tb.forces(x, 0.0, f);
  const double V = 1.0, J = F.determinant();
  Eigen::Matrix3d P;
  const double W = deviatoric_energy_stress(F, 1.0, P);
  EXPECT_NEAR(E, V * (W + 0.5 * 5.0 * (J - 1) * (J - 1)), 1e-12);
  // Interior nodes carry no force; the boundary forces do the work of the
  // exact stress: sum f . (H X) = -V (P + K (J - 1) cof F) : H.
  const Eigen::Matrix3d cof = J * F.inverse().transpose();
  const Eigen::Matrix3d S = P + 5.0 * (J - 1) * cof;
  double work = 0;
  int interior = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    work += f.row(i).dot(hx.row(i));
    if (!on_boundary(b.m.X.row(i), Eigen::Vector3d(1, 1, 1))) {
      ++interior;
      EXPECT_LT(f.row(i).norm(), 1e-12) << "node " << i;
    }
  }
  EXPECT_GT(interior, 6);
  EXPECT_NEAR(work, -V * (S.array() * H.array()).sum(), 1e-12);
}

TEST(Tet10Body, RigidRotationAndStressFreeGrowthGiveNoForce) {
  std::mt19937 rng(4);
  std::normal_distribution<double> N(0.0, 1.0);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(N(rng), N(rng), N(rng), N(rng)).normalized().toRotationMatrix();
  {
    const Box b = box(2, 1, 2, 0.3);
    const Tet10Body tb = body(b, zeros(b));
    Points x = b.m.X, f;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      x.row(i) = (R * b.m.X.row(i).transpose()).transpose() + Eigen::RowVector3d(0.3, -1, 2);
    EXPECT_NEAR(tb.forces(x, 0.0, f), 0.0, 1e-13);
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
  }
  {
    // Uniform gm (all distances 0): x = G X with G = diag(g, g, 1) for the
    // scene's tet_normal +z is the grown, stress-free state.
    const Box b = box(2, 1, 2, 0.3, 0.4);
    const Tet10Body tb = body(b, zeros(b));
    const double g = tangential_growth(0.4 * 1.0, grey_matter_indicator(0.0, 1.0, 1.0));
    Points x = b.m.X, f;
    x.col(0) *= g;
    x.col(1) *= g;
    EXPECT_NEAR(tb.forces(x, 1.0, f), 0.0, 1e-13);
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
    // Lumped masses: positive, summing to the grown volume g^2 V.
    const std::vector<double> m = tb.lumped_volume0(1.0);
    double sum = 0;
    for (double v : m) {
      EXPECT_GT(v, 0);
      sum += v;
    }
    EXPECT_NEAR(sum, g * g * 0.6 * 0.3 * 0.6, 1e-12);
  }
}

TEST(Tet10Body, ForcesAreMinusEnergyGradient) {
  const Box b = box(2, 1, 1, 0.5, 0.3);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(b.m.X.rows());
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = 0.5 - b.m.X(i, 2);  // gm varies by tet
  ModelParams p = b.p;
  p.mu_white = 0.2;
  const Tet10Body tb(b.m.X, b.m.tets, b.s.tet_normal, y, b.s.growth_mask, p);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-0.05, 0.05);
  Points x = b.m.X, f, fd;
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += U(rng);
  tb.forces(x, 0.7, f);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < x.rows(); i += 3)
    for (int c = 0; c < 3; ++c) {
      Points xp = x, xm = x;
      xp(i, c) += h;
      xm(i, c) -= h;
      const double d = (tb.forces(xp, 0.7, fd) - tb.forces(xm, 0.7, fd)) / (2 * h);
      EXPECT_NEAR(f(i, c), -d, 1e-6) << "node " << i << " c " << c;
    }
}

// Pure bending of a beam L x W x T (x along, z through the thickness) by
// the linear-elastic field of curvature kappa (free sides):
//   u = k x z', v = -nu k y' z', w = -k/2 (x'^2 + nu (z'^2 - y'^2)),
// primes about the centre; energy E k^2 L W T^3 / 24. The field is
// quadratic, so 10-node tets represent it exactly and integrate the
// deviatoric energy exactly; the one volume ratio per element removes the
// within-element variance of tr(eps) = (1 - 2 nu) k z'. Volumetric share of
// the energy: K (1 - 2 nu)^2 / E; the variance of z over a Kuhn tet is
// a^2 / 24 (second moment about the centroid, sum (z_i - c)^2 / 20, averaged
// over the 6 tets) against T^2 / 12 over the beam, so with n = T / a layers
// the element removes the fraction K (1 - 2 nu)^2 / E / (2 n^2).
TEST(Tet10Body, PureBendingMatchesBeamTheory) {
  const int n = 2;
  const double a = 0.125, L = 8 * a, W = a, T = n * a, kappa = 1e-4;
  const Box b = box(8, 1, n, a);
  const double K = 5.0, mu = 1.0, Em = 9 * K * mu / (3 * K + mu),
               nu = (3 * K - 2 * mu) / (2 * (3 * K + mu));
  auto bent = [&](const Points& X) {
    Points x = X;
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const double xp = X(i, 0) - L / 2, yp = X(i, 1) - W / 2, zp = X(i, 2) - T / 2;
      x(i, 0) += kappa * xp * zp;
      x(i, 1) += -nu * kappa * yp * zp;
      x(i, 2) += -0.5 * kappa * (xp * xp + nu * (zp * zp - yp * yp));
    }
    return x;
  };
  const double exact = Em * kappa * kappa * L * W * T * T * T / 24.0;
  const double vol_fraction = K * (1 - 2 * nu) * (1 - 2 * nu) / Em;
  Points f;
  const double e2 = body(b, zeros(b)).forces(bent(b.m.X), 0.0, f);
  EXPECT_NEAR(e2 / (exact * (1 - vol_fraction / (2 * n * n))), 1.0, 1e-4);
  // The same field on grow's linear tets (nodal values): far too stiff.
  ModelParams p = b.p;
  ElasticBody lin(b.s.X, b.s.tets, b.s.tet_normal, Eigen::VectorXd::Zero(b.s.X.rows()),
                  b.s.growth_mask, p);
  double e1 = 0;
  Points f1;
  lin.forces(bent(b.s.X), 0.0, f1, &e1);
  EXPECT_GT(e1 / exact, 1.3);
}

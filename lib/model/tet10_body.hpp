// Quadratic 10-node tets for the growth model's energy: the element option
// that represents bending (a linear tet has constant strain, so a thin film
// of a few linear layers bends only by shearing its elements and is too
// stiff; results/validation/ELEMENTS.md). Slab-only path: used by the
// slab onset measurement (slab_onset.hpp), not by grow.
//
// Energy, the same material as elastic_body.hpp (docs/design.md section 4.6):
//   E = sum_e [ sum_q V0_q W_dev(F_q) + V0_e K/2 (Jbar_e - 1)^2 ]
//   F_q    = (dx/dX at quadrature point q) G_e^-1, G_e = g I + (1 - g) n n^T
//   V0_q   = det(G_e) Vref_q, Vref_q = det(dX/dxi) / 24 (4-point rule,
//            degree 2, points (a, b, b, b) a = 0.5854..., weights 1/4)
//   Jbar_e = sum_q V0_q J_q / V0_e: one volume ratio per element (a
//            quadratic-displacement / constant-pressure element, P2/P0), so
//            the nearly incompressible substrate does not lock.
//   gm_e, g_e and mu_e from growth_model.hpp with ybar_e = mean of the 4
//   corner distances to surface, as the linear tet.
// forces() returns f = -dE/dx exactly.
//
// Lumped mass (HRZ: the consistent mass diagonal, scaled to the element's
// mass): corners 1/36, edge nodes 4/27 of rho V0_e, all positive (the row
// sum of the consistent mass would give the corners -1/20).
//
// Node order of a 10-node tet: corners 0..3, then the edge nodes of edges
// 01, 02, 03, 12, 13, 23.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.hpp"
#include "model/model_params.hpp"

namespace foldkit {

using Tets10 = Eigen::Matrix<int, Eigen::Dynamic, 10, Eigen::RowMajor>;

// Corner pairs of the 6 edge nodes, in node order 4..9.
inline constexpr int kTet10Edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// A linear tet mesh with one node added at the midpoint of every edge.
//   X10   (#V + #edges) x 3: the corner nodes first (same indices), then the
//         edge nodes in order of first appearance
//   tets10 #T x 10
struct Tet10Mesh {
  Points X;
  Tets10 tets;
};
Tet10Mesh tet10_mesh(const Points& X, const Tets& tets);

class Tet10Body {
 public:
  // X #N x 3 reference positions, tets #T x 10 (positive corner volume),
  // normal #T x 3 unit growth normals, y #N distance to surface, mask #T.
  // Throws Error for a non-positive Jacobian at a quadrature point.
  Tet10Body(const Points& X, const Tets10& tets, const Points& normal, const Eigen::VectorXd& y,
            const Eigen::VectorXd& mask, const ModelParams& params);

  // f (#N x 3, resized) = -dE/dx at x and time t; returns E. Counts the
  // quadrature points with det F <= 0 into *inverted when not null.
  double forces(const Points& x, double t, Points& f, long* inverted = nullptr) const;

  // HRZ lumped V0 of every node at time t (#N): mass = density x this.
  std::vector<double> lumped_volume0(double t) const;

  Eigen::Index num_points() const { return nv_; }
  Eigen::Index num_tets() const { return tets_.rows(); }

 private:
  Eigen::Index nv_;
  Tets10 tets_;
  ModelParams p_;
  // per element: unit normal (3), ybar, mask; per (element, point): dN/dX
  // (10 x 3, row-major) and Vref_q
  std::vector<double> n_, ybar_, mask_, dndx_, vq_;
};

}  // namespace foldkit

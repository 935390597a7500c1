// Small in-memory tet meshes for the mechanics and simulation tests.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "mesh/mesh.hpp"
#include "model/state.hpp"

namespace foldkit::testing {

// A box [0, n]^3 * h of n^3 cubes, each split into 6 tets along its main
// diagonal (Kuhn), every tet positively oriented; centred at the origin.
struct GridMesh {
  Points X;
  Tets tets;
};

inline GridMesh grid_mesh(int n, double h = 1.0, int ny = -1, int nz = -1) {
  if (ny < 0) ny = n;
  if (nz < 0) nz = n;
  const int nx = n;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  GridMesh m;
  m.X.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.X.row(id(i, j, k)) << (i - 0.5 * nx) * h, (j - 0.5 * ny) * h, (k - 0.5 * nz) * h;
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  m.tets.resize(6 * nx * ny * nz, 4);
  int t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c = {i, j, k};
          std::array<int, 4> v;
          v[0] = id(c[0], c[1], c[2]);
          ++c[p[0]];
          v[1] = id(c[0], c[1], c[2]);
          ++c[p[1]];
          v[2] = id(c[0], c[1], c[2]);
          ++c[p[2]];
          v[3] = id(c[0], c[1], c[2]);
          Eigen::Vector3d a = m.X.row(v[0]), b = m.X.row(v[1]), cc = m.X.row(v[2]),
                          d = m.X.row(v[3]);
          if ((b - a).cross(cc - a).dot(d - a) < 0) std::swap(v[2], v[3]);
          for (int q = 0; q < 4; ++q) m.tets(t, q) = v[q];
          ++t;
        }
  return m;
}

// A State on a grid box: radial tet normals, y = distance to the box faces,
// mesh spacing h, params_set = 0.
inline State grid_state(int n, double h, int ny = -1, int nz = -1) {
  GridMesh g = grid_mesh(n, h, ny, nz);
  State s;
  s.X = g.X;
  s.x = g.X;
  s.v = Points::Zero(g.X.rows(), 3);
  s.tets = g.tets;
  const Eigen::Vector3d half =
      0.5 * (g.X.colwise().maxCoeff() - g.X.colwise().minCoeff()).transpose();
  s.y.resize(g.X.rows());
  for (Eigen::Index i = 0; i < g.X.rows(); ++i) {
    double d = 1e300;
    for (int c = 0; c < 3; ++c) d = std::min(d, half[c] - std::fabs(g.X(i, c)));
    s.y[i] = std::max(0.0, d);
  }
  s.tet_normal.resize(g.tets.rows(), 3);
  for (Eigen::Index e = 0; e < g.tets.rows(); ++e) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) c += g.X.row(g.tets(e, k)).transpose();
    c /= 4.0;
    c += Eigen::Vector3d(1e-3, 2e-3, 3e-3);  // never exactly zero
    s.tet_normal.row(e) = c.normalized().transpose();
  }
  s.growth_mask = Eigen::VectorXd::Ones(g.tets.rows());
  s.mesh_spacing = h;
  s.t = 0.0;
  s.ga = kGaMin;
  s.step = 0;
  return s;
}

}  // namespace foldkit::testing

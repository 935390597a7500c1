#include "support/test_shapes.hpp"
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"
#include "mesh/icosphere.hpp"

namespace foldkit {

namespace {
Mesh from_lists(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& f) {
  Mesh m;
  m.points.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) m.points.row(static_cast<Eigen::Index>(i)) = v[i];
  m.cells.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) m.cells(static_cast<Eigen::Index>(i), k) = f[i][k];
  return m;
}
}  // namespace

Mesh test_geodesic_sphere(int level) {
  if (level < 1) throw Error("test_geodesic_sphere: level must be >= 1");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::vector<Eigen::Vector3d> ico = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  // Shared points are keyed by their integer barycentric position on an
  // icosahedron edge/vertex so neighbouring faces reuse them exactly.
  std::map<std::array<int, 6>, int> index;
  auto vertex = [&](int fi, int i, int j) {
    const int k = level - i - j;
    std::array<std::pair<int, int>, 3> w = {
        {{faces[fi][0], i}, {faces[fi][1], j}, {faces[fi][2], k}}};
    std::array<std::pair<int, int>, 3> s = w;
    std::sort(s.begin(), s.end());
    std::array<int, 6> key{};
    int n = 0;
    for (auto& [id, wt] : s)
      if (wt > 0) {
        key[2 * n] = id;
        key[2 * n + 1] = wt;
        ++n;
      }
    for (int q = n; q < 3; ++q) key[2 * q] = key[2 * q + 1] = -1;
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    Eigen::Vector3d p = (i * ico[faces[fi][0]] + j * ico[faces[fi][1]] + k * ico[faces[fi][2]]) /
                        static_cast<double>(level);
    v.push_back(p.normalized());
    index[key] = static_cast<int>(v.size()) - 1;
    return static_cast<int>(v.size()) - 1;
  };
  for (int fi = 0; fi < 20; ++fi)
    for (int i = 0; i < level; ++i)
      for (int j = 0; j < level - i; ++j) {
        // weights (i, j, level-i-j) on corners (0, 1, 2); the ico faces are
        // counter-clockwise seen from outside, and so are these.
        const int a = vertex(fi, i + 1, j), b = vertex(fi, i, j + 1), c = vertex(fi, i, j);
        f.push_back({a, b, c});
        if (i + j + 2 <= level) f.push_back({vertex(fi, i + 1, j + 1), b, a});
      }
  Mesh m = from_lists(v, f);
  // Orientation check: the first face's normal must point away from the origin.
  const Eigen::Vector3d p0 = m.points.row(m.cells(0, 0)), p1 = m.points.row(m.cells(0, 1)),
                        p2 = m.points.row(m.cells(0, 2));
  if ((p1 - p0).cross(p2 - p0).dot(p0 + p1 + p2) < 0)
    for (Eigen::Index r = 0; r < m.cells.rows(); ++r) std::swap(m.cells(r, 1), m.cells(r, 2));
  return m;
}

Mesh test_uv_sphere(int rings, int segments) {
  if (rings < 2 || segments < 3) throw Error("test_uv_sphere: rings >= 2, segments >= 3");
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  const double pi = std::acos(-1.0);
  v.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    const double th = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double ph = 2 * pi * s / segments;
      v.push_back({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)});
    }
  }
  v.push_back({0, 0, -1});
  const int south = static_cast<int>(v.size()) - 1;
  auto id = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) f.push_back({0, id(1, s), id(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      f.push_back({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
      f.push_back({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
    }
  for (int s = 0; s < segments; ++s) f.push_back({south, id(rings - 1, s + 1), id(rings - 1, s)});
  return from_lists(v, f);
}

Mesh test_radial_surface(const Mesh& sphere, const std::function<double(double, double)>& radius) {
  Mesh m = sphere;
  for (Eigen::Index i = 0; i < m.points.rows(); ++i) {
    Eigen::Vector3d u = m.points.row(i).transpose().normalized();
    const double th = std::acos(std::clamp(u.z(), -1.0, 1.0)), ph = std::atan2(u.y(), u.x());
    m.points.row(i) = radius(th, ph) * u;
  }
  return m;
}

Mesh test_scaled(const Mesh& m, double a, double b, double c) {
  Mesh r = m;
  for (Eigen::Index i = 0; i < r.points.rows(); ++i) {
    r.points(i, 0) *= a;
    r.points(i, 1) *= b;
    r.points(i, 2) *= c;
  }
  return r;
}

Mesh test_tet_box(int nx, int ny, int nz, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  if (nx < 1 || ny < 1 || nz < 1) throw Error("test_tet_box: counts must be >= 1");
  Mesh m;
  m.points.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.points.row(id(i, j, k)) << lo.x() + (hi.x() - lo.x()) * i / nx,
            lo.y() + (hi.y() - lo.y()) * j / ny, lo.z() + (hi.z() - lo.z()) * k / nz;
  // Kuhn split: the 6 tets along the main diagonal 0 -> 7 of each cube.
  static constexpr int kPath[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4},
                                      {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& path : kPath) {
          int bits = 0;
          std::array<int, 4> t{};
          t[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            bits |= path[s];
            t[s + 1] = id(i + (bits & 1), j + ((bits >> 1) & 1), k + ((bits >> 2) & 1));
          }
          const Eigen::Vector3d a = m.points.row(t[0]), b = m.points.row(t[1]),
                                c = m.points.row(t[2]), d = m.points.row(t[3]);
          if (tet_volume(a, b, c, d) < 0) std::swap(t[2], t[3]);
          tets.push_back(t);
        }
  m.cells.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t r = 0; r < tets.size(); ++r)
    for (int q = 0; q < 4; ++q) m.cells(static_cast<Eigen::Index>(r), q) = tets[r][q];
  return m;
}

Mesh test_generic_surface(int subdivisions) {
  Mesh m = icosphere(subdivisions);
  for (Eigen::Index i = 0; i < m.points.rows(); ++i) {
    Eigen::Vector3d p = m.points.row(i);
    double r = 1 + 0.1 * std::sin(3 * p.x() + 1) * std::cos(2 * p.y()) + 0.05 * p.z();
    m.points(i, 0) = 1.3 * r * p.x();
    m.points(i, 1) = 0.9 * r * p.y();
    m.points(i, 2) = 0.8 * r * p.z();
  }
  return m;
}

}  // namespace foldkit

// Contact test scenes (lib/model/contact.hpp): triangulated grids and the
// two bumpy sheets facing each other that the contact tests press together,
// with the uneven node masses of the mass-scaled determinism tests.
// Model units throughout; Points #V x 3, Tris #F x 3.
#pragma once
#include <omp.h>

#include <Eigen/Dense>
#include <array>
#include <random>
#include <utility>
#include <vector>

#include "model/contact.hpp"

namespace foldkit {

// nx x ny vertex grid of spacing h at height z, origin (x0, y0); triangles
// face +z if up, else -z. Vertex ids start at first.
inline void add_grid(std::vector<Eigen::Vector3d>& pts, std::vector<std::array<int, 3>>& tris,
                     int nx, int ny, double h, double x0, double y0, double z, bool up) {
  const int first = static_cast<int>(pts.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) pts.emplace_back(x0 + i * h, y0 + j * h, z);
  auto id = [&](int i, int j) { return first + j * nx + i; };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      std::array<int, 3> t1 = {id(i, j), id(i + 1, j), id(i + 1, j + 1)};
      std::array<int, 3> t2 = {id(i, j), id(i + 1, j + 1), id(i, j + 1)};
      if (!up) {
        std::swap(t1[1], t1[2]);
        std::swap(t2[1], t2[2]);
      }
      tris.push_back(t1);
      tris.push_back(t2);
    }
}

inline Points to_points(const std::vector<Eigen::Vector3d>& p) {
  Points x(static_cast<Eigen::Index>(p.size()), 3);
  for (std::size_t i = 0; i < p.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = p[i].transpose();
  return x;
}

inline Tris to_tris(const std::vector<std::array<int, 3>>& t) {
  Tris f(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int k = 0; k < 3; ++k) f(static_cast<Eigen::Index>(i), k) = t[i][k];
  return f;
}

// Two bumpy grids facing each other, gap about 0.15 a: many active pairs.
struct TwoSheets {
  Points x;
  Tris faces;
  double a = 0.02;
};

// n x n nodes per sheet; the bumps (up to 0.05 a per coordinate) from seed.
inline TwoSheets two_sheets(int n, unsigned seed) {
  TwoSheets s;
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  add_grid(pts, tris, n, n, s.a, 0, 0, 0, true);
  add_grid(pts, tris, n, n, s.a, 0.37 * s.a, 0.21 * s.a, 0.15 * s.a, false);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (auto& p : pts) p += s.a * Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.x = to_points(pts);
  s.faces = to_tris(tris);
  return s;
}

// The sheets with node masses for the mass-scaled forces: rho a^3 times
// 0.002 up to 0.43 by node index (rho = 0.01), so that light nodes' pairs
// are scaled and heavy ones' are not, and the reference mass 0.5 rho a^3.
struct MassedSheets : TwoSheets {
  std::vector<double> mass;
  double m_ref = 0;
};

inline MassedSheets massed_sheets(int n, unsigned seed) {
  MassedSheets s;
  static_cast<TwoSheets&>(s) = two_sheets(n, seed);
  s.mass.resize(static_cast<std::size_t>(s.x.rows()));
  for (std::size_t i = 0; i < s.mass.size(); ++i)
    s.mass[i] = 0.01 * s.a * s.a * s.a * (0.002 + 0.5 * static_cast<double>(i % 7) / 7.0);
  s.m_ref = 0.5 * 0.01 * s.a * s.a * s.a;
  return s;
}

// The contact of the sheets as the determinism tests build it: K = 5, one
// hemisphere, rest gaps from the sheets' own positions.
inline Contact sheet_contact(const TwoSheets& s) {
  return Contact(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, s.x);
}

// On `threads` OpenMP threads (left set): the sheets' contact rebuilt at
// anchor adds its mass-scaled forces at positions y to F = 0.125 everywhere;
// returns probe(contact, F).
template <class Probe>
auto massed_sheet_forces(const MassedSheets& s, const Points& y, int threads, const Points& anchor,
                         Probe probe) {
  omp_set_num_threads(threads);
  Contact c = sheet_contact(s);
  c.rebuild(anchor);
  Points F = Points::Constant(s.x.rows(), 3, 0.125);
  c.add_forces(y, F, s.mass, s.m_ref);
  return probe(c, F);
}

}  // namespace foldkit

// Contact list rebuild and force evaluation on sphere-like surfaces of about
// 10k and 40k triangles. "Sphere": one geodesic sphere (no contact pairs, the cost
// of the search alone). "Shells": two concentric geodesic spheres 0.15 a apart, the
// inner one facing inward like the far wall of a sulcus, so every node has
// active pairs (a worst case: a folded brain has far fewer).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>

#include "model/contact.hpp"

using namespace foldkit;

namespace {

struct Surface {
  Points x;
  Tris faces;
  double a = 0.0;
};

// Geodesic sphere of radius r: each icosahedron face split into n^2
// triangles, projected; 20 n^2 nearly uniform triangles. Outward faces unless
// inward. Shared vertices are merged by their rounded coordinates.
void add_geodesic_sphere(std::vector<Eigen::RowVector3d>& pts,
                         std::vector<Eigen::RowVector3i>& tris, int n, double r, bool inward) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  const double v[12][3] = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                           {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                           {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::map<std::array<long long, 3>, int> index;
  auto vertex = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector3d u = q.normalized();
    const std::array<long long, 3> key = {std::llround(u.x() * 1e9), std::llround(u.y() * 1e9),
                                          std::llround(u.z() * 1e9)};
    auto [it, fresh] = index.emplace(key, static_cast<int>(pts.size()));
    if (fresh) pts.emplace_back(r * u.transpose());
    return it->second;
  };
  for (const auto& face : f) {
    const Eigen::Vector3d A(v[face[0]]), B(v[face[1]]), C(v[face[2]]);
    auto at = [&](int i, int j) {  // i steps toward B, j toward C
      return vertex(A + (B - A) * (double(i) / n) + (C - A) * (double(j) / n));
    };
    auto tri = [&](int a, int b, int c) {
      if (inward) std::swap(b, c);
      tris.emplace_back(a, b, c);
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        tri(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) tri(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
}

Surface make_surface(int faces, bool shells) {
  const int per = shells ? faces / 2 : faces;
  const int n = std::max(1, static_cast<int>(std::round(std::sqrt(per / 20.0))));
  std::vector<Eigen::RowVector3d> pts;
  std::vector<Eigen::RowVector3i> tris;
  add_geodesic_sphere(pts, tris, n, 1.0, false);
  Surface s;
  // Mean edge length of the outer sphere: sqrt(4 area / (sqrt 3 #F)).
  s.a = std::sqrt(4 * 4 * M_PI / (std::sqrt(3.0) * static_cast<double>(tris.size())));
  if (shells) add_geodesic_sphere(pts, tris, n, 1.0 - 0.15 * s.a, true);
  s.x.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) s.x.row(static_cast<Eigen::Index>(i)) = pts[i];
  s.faces.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) s.faces.row(static_cast<Eigen::Index>(i)) = tris[i];
  return s;
}

void BM_Rebuild(benchmark::State& state, bool shells) {
  const Surface s = make_surface(static_cast<int>(state.range(0)), shells);
  Contact c(s.faces, s.x.rows(), s.a, 5.0, 2, 0, 0.0, s.x);
  for (auto _ : state) {
    c.rebuild(s.x);
    benchmark::DoNotOptimize(c.pairs());
  }
  state.counters["faces"] = static_cast<double>(s.faces.rows());
  state.counters["pairs"] = static_cast<double>(c.pairs());
}

void BM_AddForces(benchmark::State& state) {
  const Surface s = make_surface(static_cast<int>(state.range(0)), true);
  Contact c(s.faces, s.x.rows(), s.a, 5.0, 2, 0, 0.0, s.x);
  c.rebuild(s.x);
  Points f = Points::Zero(s.x.rows(), 3);
  for (auto _ : state) {
    c.add_forces(s.x, f);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["faces"] = static_cast<double>(s.faces.rows());
  state.counters["pairs"] = static_cast<double>(c.pairs());
  state.counters["active"] = static_cast<double>(c.active_pairs(s.x));
}

void BM_NeedsRebuild(benchmark::State& state) {
  const Surface s = make_surface(static_cast<int>(state.range(0)), false);
  Contact c(s.faces, s.x.rows(), s.a, 5.0, 2, 0, 0.0, s.x);
  c.rebuild(s.x);
  for (auto _ : state) benchmark::DoNotOptimize(c.needs_rebuild(s.x));
}

}  // namespace

BENCHMARK_CAPTURE(BM_Rebuild, sphere, false)->Arg(10000)->Arg(40000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Rebuild, shells, true)->Arg(10000)->Arg(40000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AddForces)->Arg(10000)->Arg(40000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeedsRebuild)->Arg(10000)->Arg(40000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();

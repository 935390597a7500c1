// Rasteriser throughput: an 800 x 600 render (3 x 3 supersampling, crease
// darkening on) of a bumpy sphere with 80k triangles, and the PNG encoder.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>

#include "png_write.hpp"
#include "rasterise.hpp"

using namespace foldkit;

namespace {
void bumpy_sphere(Points& V, Tris& F, int levels) {
  std::vector<Eigen::Vector3d> P = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  std::vector<std::array<int, 3>> T = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto k = std::minmax(a, b);
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      P.push_back((P[a] + P[b]).normalized());
      return mid[k] = static_cast<int>(P.size()) - 1;
    };
    std::vector<std::array<int, 3>> N;
    for (auto [a, b, c] : T) {
      int ab = m(a, b), bc = m(b, c), ca = m(c, a);
      N.push_back({a, ab, ca}), N.push_back({b, bc, ab}), N.push_back({c, ca, bc});
      N.push_back({ab, bc, ca});
    }
    T = N;
  }
  V.resize(P.size(), 3);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Eigen::Vector3d& p = P[i];
    double r = 40 * (1 + 0.04 * std::sin(9 * p.x() + 3 * p.y()) * std::cos(8 * p.z()));
    V.row(i) << 1.3 * r * p.x(), r * p.y(), 0.9 * r * p.z();
  }
  F.resize(T.size(), 3);
  for (std::size_t i = 0; i < T.size(); ++i) F.row(i) << T[i][0], T[i][1], T[i][2];
}
}  // namespace

static void BM_Rasterise800x600(benchmark::State& state) {
  Points V;
  Tris F;
  bumpy_sphere(V, F, 7);  // 131072 triangles
  Camera c = view_camera(View::Lateral);
  RenderOptions o;
  fit_camera(c, V, o.width, o.height);
  for (auto _ : state) benchmark::DoNotOptimize(rasterise(V, F, c, o));
  state.counters["triangles"] = static_cast<double>(F.rows());
}
BENCHMARK(BM_Rasterise800x600)->Unit(benchmark::kMillisecond);

static void BM_PngEncode800x600(benchmark::State& state) {
  Points V;
  Tris F;
  bumpy_sphere(V, F, 5);
  Camera c = view_camera(View::Lateral);
  RenderOptions o;
  fit_camera(c, V, o.width, o.height);
  Image im = rasterise(V, F, c, o);
  for (auto _ : state) benchmark::DoNotOptimize(png_encode(im));
}
BENCHMARK(BM_PngEncode800x600)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

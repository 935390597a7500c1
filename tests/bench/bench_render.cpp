// Rasteriser throughput: an 800 x 600 render (3 x 3 supersampling, crease
// darkening on) of a bumpy sphere with 131k triangles, and the PNG encoder.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>

#include "render/png_write.hpp"
#include "render/rasterise.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {
// A brain-sized bumpy ellipsoid (mm): lib/test_shapes' geodesic sphere with
// a smooth radial bump, 20 level^2 triangles.
void bumpy_sphere(Points& V, Tris& F, int level) {
  const Mesh m = test_geodesic_sphere(level);
  V.resize(m.points.rows(), 3);
  for (Eigen::Index i = 0; i < m.points.rows(); ++i) {
    const Eigen::Vector3d p = m.points.row(i).transpose();
    const double r = 40 * (1 + 0.04 * std::sin(9 * p.x() + 3 * p.y()) * std::cos(8 * p.z()));
    V.row(i) << 1.3 * r * p.x(), r * p.y(), 0.9 * r * p.z();
  }
  F = m.cells;
}
}  // namespace

static void BM_Rasterise800x600(benchmark::State& state) {
  Points V;
  Tris F;
  bumpy_sphere(V, F, 81);  // 131220 triangles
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
  bumpy_sphere(V, F, 20);  // 8000 triangles
  Camera c = view_camera(View::Lateral);
  RenderOptions o;
  fit_camera(c, V, o.width, o.height);
  Image im = rasterise(V, F, c, o);
  for (auto _ : state) benchmark::DoNotOptimize(png_encode(im));
}
BENCHMARK(BM_PngEncode800x600)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

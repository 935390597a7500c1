// grow benchmarks: ns per tet-step of the elastic force evaluation alone and
// of a whole step (forces + contact + midplane + integration), on the default
// brain at two resolutions and on the public meshes sphere5.mesh and
// brain_simp_red.mesh ($FOLDKIT_SHARED/data, skipped when absent), with 1 and 2
// threads. The counter ns_per_tet_step is wall time per (step x tet); every
// label names the SIMD path of the force passes (FOLDKIT_SIMD) and the CPU.
//
// Mesh ids: 0 default brain (mesh-prep defaults: surface 0.05, interior
// 0.15), 1 default brain fine (0.03 / 0.1), 2 sphere5.mesh, 3 brain_simp_red.mesh.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <sys/stat.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "core/simd_path.hpp"
#include "io/mesh_io.hpp"
#include "mesh/node_order.hpp"
#include "meshing/default_brain.hpp"
#include "meshing/prepare_state.hpp"
#include "meshing/tetrahedralise.hpp"
#include "model/elastic_body.hpp"
#include "model/simulation.hpp"

using namespace foldkit;

namespace {

std::string shared_data(const std::string& name) {
  const char* env = std::getenv("FOLDKIT_SHARED");
  const std::string root = env ? env : "../shared";
  return root + "/data/" + name;
}

// nullptr when the mesh is not available.
const State* bench_state(int id) {
  static std::map<int, std::unique_ptr<State>> cache;
  auto it = cache.find(id);
  if (it != cache.end()) return it->second.get();
  std::unique_ptr<State> s;
  Points V;
  Tets T;
  PrepareOptions popt;
  if (id <= 1) {
    DefaultBrainShape shape;
    Eigen::Vector3d c;
    double r;
    default_brain_bounding_ball(shape, c, r);
    TetrahedraliseOptions topt;
    topt.surface_spacing = id == 0 ? 0.05 : 0.03;
    topt.interior_spacing = id == 0 ? 0.15 : 0.1;
    tetrahedralise_implicit(
        [&](const Eigen::Vector3d& p) { return default_brain_implicit(p, shape); }, c, r, topt, V,
        T);
    popt.hemispheres = 2;
    popt.midplane_axis = 1;
    popt.midplane_in_input_units = true;
  } else {
    const std::string path = shared_data(id == 2 ? "sphere5.mesh" : "brain_simp_red.mesh");
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) {
      cache[id] = nullptr;
      return nullptr;
    }
    Mesh m = read_mesh(path);
    V = m.points;
    T = m.cells;
  }
  s = std::make_unique<State>(prepare_state(V, T, popt));
  s->params_set = true;
  // Advance a little so the body is grown and stressed, as in a real run.
  // brain_simp_red has hundreds of node-triangle pairs closer than hc in its
  // reference surface, so contact launches nodes at the first step (grow
  // stops with the blow-up error): it is timed without contact.
  const State s0 = *s;
  try {
    Simulation sim(*s, 0);
    for (int i = 0; i < 200; ++i) sim.advance();
    sim.store(*s);
  } catch (const Error&) {
    *s = s0;
    s->params.contact = false;
    Simulation sim(*s, 0);
    for (int i = 0; i < 200; ++i) sim.advance();
    sim.store(*s);
  }
  cache[id] = std::move(s);
  return cache[id].get();
}

const char* kNames[] = {"default_brain", "default_brain_fine", "sphere5", "brain_simp_red"};

double ns_per_tet_step(std::chrono::steady_clock::time_point t0, const benchmark::State& st,
                       Eigen::Index tets) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e9 * secs / (static_cast<double>(st.iterations()) * static_cast<double>(tets));
}

// The CPU model and its vector extensions, printed with every figure.
std::string cpu_text() {
  static const std::string text = [] {
    std::string model = "unknown CPU";
    if (FILE* f = std::fopen("/proc/cpuinfo", "r")) {
      char line[512];
      while (std::fgets(line, sizeof line, f))
        if (std::strncmp(line, "model name", 10) == 0) {
          const char* c = std::strchr(line, ':');
          model = c ? std::string(c + 2) : std::string(line);
          if (!model.empty() && model.back() == '\n') model.pop_back();
          break;
        }
      std::fclose(f);
    }
    std::string v;
    for (SimdPath p : {SimdPath::avx2, SimdPath::avx512})
      if (simd_path_supported(p)) v += std::string(" ") + simd_path_name(p);
    return model + " (" + (v.empty() ? std::string(" no avx2") : v).substr(1) + ")";
  }();
  return text;
}

void label(benchmark::State& st, const State& s, int id, int threads) {
  st.SetLabel(std::string(kNames[id]) + " " + std::to_string(s.tets.rows()) + " tets, " +
              std::to_string(threads) + " thread(s)" + (s.params.contact ? "" : ", no contact") +
              ", simd " + simd_path_name(simd_path()) + ", " + cpu_text());
}

void BM_ForceKernel(benchmark::State& st) {
  const int id = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  const State* s = bench_state(id);
  if (!s) {
    st.SkipWithError("shared mesh absent");
    return;
  }
  omp_set_num_threads(threads);
  // Same internal node and tet order as Simulation uses.
  const NodeOrder o = node_order(s->X, s->tets);
  const Eigen::Index nv = s->X.rows(), nt = s->tets.rows();
  Points X(nv, 3), x(nv, 3), normal(nt, 3);
  Eigen::VectorXd y(nv), mask(nt);
  Tets tets(nt, 4);
  for (Eigen::Index i = 0; i < nv; ++i) {
    X.row(i) = s->X.row(o.old_of_new[i]);
    x.row(i) = s->x.row(o.old_of_new[i]);
    y[i] = s->y[o.old_of_new[i]];
  }
  for (Eigen::Index e = 0; e < nt; ++e) {
    const int old = o.tet_old_of_new[e];
    for (int k = 0; k < 4; ++k) tets(e, k) = o.new_of_old[s->tets(old, k)];
    normal.row(e) = s->tet_normal.row(old);
    mask[e] = s->growth_mask[old];
  }
  ElasticBody body(X, tets, normal, y, mask, s->params);
  Points f;
  const double t = static_cast<double>(s->step) * time_step(s->params, s->mesh_spacing);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    body.forces(x, t, f);
    benchmark::DoNotOptimize(f.data());
  }
  st.counters["ns_per_tet_step"] = ns_per_tet_step(t0, st, s->tets.rows());
  label(st, *s, id, threads);
}

void BM_WholeStep(benchmark::State& st) {
  const int id = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  const State* s = bench_state(id);
  if (!s) {
    st.SkipWithError("shared mesh absent");
    return;
  }
  omp_set_num_threads(threads);
  Simulation sim(*s, s->step);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) sim.advance();
  st.counters["ns_per_tet_step"] = ns_per_tet_step(t0, st, s->tets.rows());
  st.counters["steps_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  label(st, *s, id, threads);
}

void args(benchmark::internal::Benchmark* b) {
  for (int id = 0; id < 4; ++id)
    for (int th : {1, 2}) b->Args({id, th});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_ForceKernel)->Apply(args);
BENCHMARK(BM_WholeStep)->Apply(args);

BENCHMARK_MAIN();

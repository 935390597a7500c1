// grow benchmarks: ns per tet-step of the elastic force evaluation alone and
// of a whole step (forces + contact + midplane + integration), on the default
// brain at two resolutions and on the public meshes sphere5.mesh and
// brain_simp_red.mesh ($FOLDKIT_SHARED/data, skipped when absent), with 1 and 2
// threads. The counter ns_per_tet_step is wall time per (step x tet); every
// label names the SIMD path of the force passes (FOLDKIT_SIMD) and the CPU.
//
// BM_PlainKernel times a plain scalar implementation of the same forces (the
// yardstick of issue 14's "at most 0.6x a plain scalar kernel"): one loop per
// quantity over the tets with scatter-adds into the nodes, Eigen 3 x 3
// matrices, no blocking, no SIMD, one thread, as a straightforward port of
// Tallinen's loop would be written. Before timing it checks that its forces
// are ElasticBody's (largest difference below 1e-9 of the largest force).
//
// Mesh ids: 0 default brain (mesh-prep defaults: surface 0.05, interior
// 0.15), 1 default brain fine (0.03 / 0.1), 2 sphere5.mesh, 3 brain_simp_red.mesh.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <sys/stat.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "core/simd_path.hpp"
#include "cpu_label.hpp"
#include "io/mesh_io.hpp"
#include "mesh/node_order.hpp"
#include "meshing/default_brain.hpp"
#include "meshing/prepare_state.hpp"
#include "meshing/tetrahedralise.hpp"
#include "model/elastic_body.hpp"
#include "model/growth_model.hpp"
#include "model/simulation.hpp"
#include "model/tet_mechanics.hpp"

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
    const std::string model = cpu_model_name();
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

// The same forces as ElasticBody::forces (docs/design.md section 4), plainly.
class PlainKernel {
 public:
  PlainKernel(const Points& X, const Tets& tets, const Points& normal, const Eigen::VectorXd& y,
              const Eigen::VectorXd& mask, const ModelParams& p)
      : ref_(tet_reference(X, tets, normal, y, mask)), tets_(tets), p_(p) {}

  void forces(const Points& x, double t, Points& f) {
    const Eigen::Index nv = x.rows(), nt = tets_.rows();
    const double H = cortical_thickness(p_, t), amp = growth_amplitude(p_, t);
    vol_.assign(nv, 0.0);
    vol0_.assign(nv, 0.0);
    pres_.assign(nv, 0.0);
    tv_.resize(nt);
    tv0_.resize(nt);
    tgm_.resize(nt);
    f.setZero(nv, 3);
    auto edges = [&](Eigen::Index e) {
      Eigen::Matrix3d A;
      for (int c = 0; c < 3; ++c)
        A.col(c) = (x.row(tets_(e, c + 1)) - x.row(tets_(e, 0))).transpose();
      return A;
    };
    for (Eigen::Index e = 0; e < nt; ++e) {  // volumes, scattered to the nodes
      tv_[e] = edges(e).determinant() / 6.0;
      tgm_[e] = grey_matter_indicator(ref_.ybar[e], H, ref_.mask[e]);
      const double g = tangential_growth(amp, tgm_[e]);
      tv0_[e] = g * g * ref_.volume[e];
      for (int k = 0; k < 4; ++k) {
        vol_[tets_(e, k)] += tv_[e];
        vol0_[tets_(e, k)] += tv0_[e];
      }
    }
    for (Eigen::Index e = 0; e < nt; ++e) {  // pressures, scattered to the nodes
      double jv = 0.0;
      for (int k = 0; k < 4; ++k) jv += 0.25 * vol_[tets_(e, k)] / vol0_[tets_(e, k)];
      for (int k = 0; k < 4; ++k) pres_[tets_(e, k)] += 0.25 * tv0_[e] * p_.bulk * (jv - 1.0);
    }
    for (Eigen::Index i = 0; i < nv; ++i) pres_[i] /= 0.25 * vol0_[i];
    for (Eigen::Index e = 0; e < nt; ++e) {  // stresses, corner forces scattered
      const Eigen::Matrix3d A = edges(e);
      const double gm = tgm_[e], ig = 1.0 / tangential_growth(amp, gm);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> ai(
          &ref_.ahat_inv[9 * e]);
      const Eigen::Map<const Eigen::Vector3d> w(&ref_.w[3 * e]), n(&ref_.n[3 * e]);
      const Eigen::Matrix3d M = ig * ai + (1.0 - ig) * w * n.transpose();
      Eigen::Matrix3d P;
      deviatoric_energy_stress(A * M, p_.mu_white * (1.0 - gm) + p_.mu_grey * gm, P);
      double pbar = 0.0;
      for (int k = 0; k < 4; ++k) pbar += 0.25 * pres_[tets_(e, k)];
      Eigen::Matrix3d cof;
      cof.col(0) = A.col(1).cross(A.col(2));
      cof.col(1) = A.col(2).cross(A.col(0));
      cof.col(2) = A.col(0).cross(A.col(1));
      const Eigen::Matrix3d D = tv0_[e] * (P * M.transpose()) + (pbar / 6.0) * cof;
      f.row(tets_(e, 0)) += D.rowwise().sum().transpose();
      for (int c = 0; c < 3; ++c) f.row(tets_(e, c + 1)) -= D.col(c).transpose();
    }
  }

 private:
  TetReference ref_;
  Tets tets_;
  ModelParams p_;
  std::vector<double> vol_, vol0_, pres_, tv_, tv0_, tgm_;
};

// The bench state in Simulation's internal node and tet order.
struct OrderedBody {
  Points X, x, normal;
  Eigen::VectorXd y, mask;
  Tets tets;
  double t = 0.0;
};

OrderedBody ordered_body(const State& s) {
  const NodeOrder o = node_order(s.X, s.tets);
  const Eigen::Index nv = s.X.rows(), nt = s.tets.rows();
  OrderedBody b{Points(nv, 3),       Points(nv, 3),       Points(nt, 3),
                Eigen::VectorXd(nv), Eigen::VectorXd(nt), Tets(nt, 4)};
  for (Eigen::Index i = 0; i < nv; ++i) {
    b.X.row(i) = s.X.row(o.old_of_new[i]);
    b.x.row(i) = s.x.row(o.old_of_new[i]);
    b.y[i] = s.y[o.old_of_new[i]];
  }
  for (Eigen::Index e = 0; e < nt; ++e) {
    const int old = o.tet_old_of_new[e];
    for (int k = 0; k < 4; ++k) b.tets(e, k) = o.new_of_old[s.tets(old, k)];
    b.normal.row(e) = s.tet_normal.row(old);
    b.mask[e] = s.growth_mask[old];
  }
  b.t = static_cast<double>(s.step) * time_step(s.params, s.mesh_spacing);
  return b;
}

void BM_ForceKernel(benchmark::State& st) {
  const int id = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  const State* s = bench_state(id);
  if (!s) {
    st.SkipWithError("shared mesh absent");
    return;
  }
  omp_set_num_threads(threads);
  const OrderedBody b = ordered_body(*s);
  ElasticBody body(b.X, b.tets, b.normal, b.y, b.mask, s->params);
  Points f;
  const Points& x = b.x;
  const double t = b.t;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    body.forces(x, t, f);
    benchmark::DoNotOptimize(f.data());
  }
  st.counters["ns_per_tet_step"] = ns_per_tet_step(t0, st, s->tets.rows());
  label(st, *s, id, threads);
}

void BM_PlainKernel(benchmark::State& st) {
  const int id = static_cast<int>(st.range(0));
  const State* s = bench_state(id);
  if (!s) {
    st.SkipWithError("shared mesh absent");
    return;
  }
  const OrderedBody b = ordered_body(*s);
  PlainKernel plain(b.X, b.tets, b.normal, b.y, b.mask, s->params);
  ElasticBody body(b.X, b.tets, b.normal, b.y, b.mask, s->params);
  Points f, fp;
  body.forces(b.x, b.t, f);
  plain.forces(b.x, b.t, fp);
  double err = 0.0, scale = 0.0;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    err = std::max(err, std::abs(f.data()[i] - fp.data()[i]));
    scale = std::max(scale, std::abs(f.data()[i]));
  }
  if (!(err <= 1e-9 * scale)) {
    st.SkipWithError(("plain kernel differs from ElasticBody: " + std::to_string(err) + " of " +
                      std::to_string(scale))
                         .c_str());
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    plain.forces(b.x, b.t, fp);
    benchmark::DoNotOptimize(fp.data());
  }
  st.counters["ns_per_tet_step"] = ns_per_tet_step(t0, st, s->tets.rows());
  st.counters["max_force_difference"] = err / scale;
  label(st, *s, id, 1);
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
BENCHMARK(BM_PlainKernel)->DenseRange(0, 3)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

// spangy: spectral analysis of gyrification (Germanaud et al. 2012) of a
// closed surface, as slam does it (docs/design.md section 5, issue 5). Thin adapter:
// lib/surface_check, mean_curvature, zscore_clip, laplace_beltrami,
// eigen_solve, spectrum_bands, eigenpairs_file, spangy_memory.
// GCC 12 false positive inside Eigen AVX-512 GEMM kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/eigenpairs_file.hpp"
#include "io/mesh_io.hpp"
#include "measure/zscore_clip.hpp"
#include "mesh/surface_check.hpp"
#include "mesh/surface_measures.hpp"
#include "spectral/eigen_solve.hpp"
#include "spectral/laplace_beltrami.hpp"
#include "spectral/mean_curvature.hpp"
#include "spectral/spangy_memory.hpp"
#include "spectral/spectrum_bands.hpp"

namespace foldkit::cli {

namespace {

struct Options {
  std::string input, output = "-", vertex_out, eigen_out, eigen_in, curvature,
                     curvature_array = "mean_curvature";
  int eigenpairs = 1500;
  bool no_clip = false;
  int max_iterations = 3000;
  int slice = 0;
  double max_memory_gib = 0;
  bool allow_pinched = false;
} opt;

// Default --max-memory-gib: this fraction of the physical memory, leaving
// room for the system and other jobs.
constexpr double kMemoryFraction = 0.8;

// Pinched surfaces (issue 7). lambda_1 A / (8 pi) is at most 1 on every
// closed genus-0 surface, with equality for the round sphere only (Hersch
// 1970); measured on brain surfaces: 0.56-0.58 for the adult cortices lh.gii
// and slam_example_mesh, 0.65-0.89 for fetal brains and hemispheres (22 GW
// default brain, BrainGrowth meshes). A thin neck between two lobes gives a
// first eigenfunction that is +-1 on the lobes and changes sign in the neck:
// lambda_1 falls with the neck's conductance (0.17 for a neck of 0.2 lobe
// radii, 0.07 for 0.05) while lambda_2 stays a lobe mode, so lambda_2 /
// lambda_1 is large (11 and 28; at most 2.2 on the brains, 1 on a sphere).
// An elongated convex shape also has a small ratio (0.34 for a spheroid of
// aspect 4, 0.17 for 8) but its low modes are string modes with
// lambda_2 / lambda_1 < 4, and its bands are what the shape has. Pinched:
// the ratio below kPinchRatio with the first mode isolated (lambda_2 >
// kPinchGap lambda_1: band B1 = [l1, 4 l1] then holds the neck mode alone),
// or the ratio below kPinchRatioAlone whatever the gap (a chain of lobes has
// several neck modes; such a needle-thin shape is no cortex either).
constexpr double kPinchRatio = 0.25, kPinchGap = 5.0, kPinchRatioAlone = 0.05;

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

using json = nlohmann::ordered_json;

}  // namespace

ToolSpec spec() {
  return {"spangy",
          "spectral analysis of gyrification: band powers of mean curvature",
          "Decomposes the mean curvature H of a closed, connected triangle surface (.vtu .vtk "
          ".gii .stl .off) on the eigenfunctions of its Laplace-Beltrami operator (P1 FEM "
          "cotangent stiffness and consistent mass matrix, N smallest eigenpairs by ARPACK "
          "shift-invert Lanczos with spectrum slicing) and reports the power of the bands "
          "B0..Bk: B0 = {0}, band k >= 1 = eigenvalues in [l1 4^(k-1), l1 4^k]. Curvature: "
          "Rusinkiewicz tensor with Meyer areas and Max normals, outliers beyond z-score 3 "
          "clipped (as slam). Powers are sums of squared coefficients C_i = H^T B phi_i "
          "(dimensionless, scale invariant); folding power = B4 + B5 + B6.\n\n"
          "JSON (stdout or -o): vertices, area_mm2, eigenpairs, lambda_1 and lambda_max "
          "(1/mm^2), band_ranges (inclusive eigenpair indices), band_wavelength_mm "
          "([longest, shortest] = 2 pi / sqrt(lambda) per band, null for B0), band_power (B0 "
          "first), relative_power (band / sum of bands 1..), folding_power, parcels "
          "(connected regions per dominant band label), sum_c2 and integral_h2 (their "
          "agreement shows how much of H the N eigenpairs hold), timings_s, memory_estimate_gib "
          "(estimated peak memory of the run for this --threads).\n\n"
          "Refused (exit 1) before the eigen-solve: runs whose estimated memory exceeds "
          "--max-memory-gib, and pinched surfaces (nearly disconnected lobes, whose lambda_1 is a "
          "neck mode: lambda_1 A / (8 pi) below 0.25 with lambda_2 / lambda_1 above 5, or below "
          "0.05) unless --allow-pinched.\n\n"
          "--vertex-out writes the surface with point data mean_curvature, dominant_band "
          "(Int32, +k on H > 0, -k on H <= 0) and band_0, band_1, ... (band syntheses of H).",
          {kGermanaud2012, kStudy}};
}

void usage(CLI::App& app) {
  app.add_option("SURFACE", opt.input, "closed triangle surface (mm); - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "JSON result; - = stdout")->capture_default_str();
  app.add_option("--eigenpairs", opt.eigenpairs,
                 "number N of Laplace-Beltrami eigenpairs (below the vertex count)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_output(app, "--vertex-out", opt.vertex_out,
             "surface .vtu with mean_curvature, dominant_band, band_k point data");
  add_output(app, "--eigen-out", opt.eigen_out, "save the eigenpairs (binary) to this file");
  app.add_option("--eigen-in", opt.eigen_in,
                 "reuse eigenpairs saved by --eigen-out for this same mesh (skips the solve)");
  app.add_option("--curvature", opt.curvature,
                 "mesh file whose per-vertex scalar point array replaces the computed H (1/mm)");
  app.add_option("--curvature-array", opt.curvature_array, "point array name for --curvature")
      ->capture_default_str();
  app.add_flag("--no-clip", opt.no_clip, "keep curvature outliers (no z-score 3 clipping)");
  app.add_option("--max-iterations", opt.max_iterations, "ARPACK restarts allowed per Lanczos run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--slice-eigenpairs", opt.slice,
                 "eigenpairs per spectrum slice (Lanczos run); 0 = automatic")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  const double phys = physical_memory_bytes();
  opt.max_memory_gib =
      phys > 0 ? kMemoryFraction * phys / kGiB : std::numeric_limits<double>::infinity();
  app.add_option("--max-memory-gib", opt.max_memory_gib,
                 "refuse runs whose estimated peak memory (eigenvectors, LDL^T factors, Lanczos "
                 "work of the --threads workers, matrices) exceeds this, GiB; default 80% of the "
                 "physical memory")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--allow-pinched", opt.allow_pinched,
               "analyse a pinched surface (nearly disconnected lobes: lambda_1 is a neck mode) "
               "with a warning instead of refusing it");
}

void run() {
  // Dense products single-threaded: the same bytes for any --threads.
  Eigen::setNbThreads(1);
  if (!opt.eigen_in.empty() && !opt.eigen_out.empty())
    throw UsageError("--eigen-in and --eigen-out together: nothing new to save");
  const auto t_all = Clock::now();
  const std::string src = opt.input == "-" ? "stdin" : opt.input;
  Mesh m = read_mesh(opt.input);
  if (!m.is_surface()) throw Error(src + ": is not a triangle surface (run surface-extract)");
  const Tris F = m.cells;
  with_context(src, [&] { surface_check(m.points, F); });
  const int n = static_cast<int>(m.num_points());
  const int N = opt.eigenpairs;
  if (N >= n && opt.eigen_in.empty())
    throw Error(src + ": --eigenpairs " + std::to_string(N) + " must be below the vertex count " +
                std::to_string(n));

  // Curvature.
  auto t = Clock::now();
  Eigen::VectorXd H;
  std::string source = "computed";
  if (opt.curvature.empty()) {
    H = mean_curvature(m.points, F);
  } else {
    const Mesh c = read_mesh(opt.curvature);
    with_context("reading " + opt.curvature, [&] {
      const DataArray& a = c.point_array(opt.curvature_array, 1);
      if (static_cast<int>(a.tuples()) != n)
        throw Error("array '" + opt.curvature_array + "' has " + std::to_string(a.tuples()) +
                    " values, the surface " + std::to_string(n) + " vertices");
      H = Eigen::Map<const Eigen::VectorXd>(a.values.data(), n);
    });
    source = opt.curvature + ":" + opt.curvature_array;
  }
  if (!H.allFinite()) throw Error(src + ": mean curvature is not finite at some vertex");
  const int clipped = opt.no_clip ? 0 : zscore_clip(H, 3.0);
  const double t_curv = since(t);

  // Assembly.
  t = Clock::now();
  SparseMatrixd L, B;
  laplace_beltrami(m.points, F, L, B);
  const double area = total_area(m.points, F);
  const double t_asm = since(t);

  // Memory: refuse before the eigen-solve what cannot fit.
  SpangyMemoryInput mi;
  mi.vertices = n;
  mi.matrix_nonzeros = L.nonZeros();
  mi.eigenpairs = N;
  mi.slice_eigenpairs = opt.slice;
  mi.workers = threads();
  if (opt.eigen_in.empty()) {
    mi.factor_nonzeros = with_context(src, [&] { return ldlt_factor_nonzeros(L); });
  } else {
    // The file's own eigenpair count (header 32 bytes, N values, #V N
    // vectors, 8-byte checksum); read_eigenpairs checks the file itself.
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(opt.eigen_in, ec);
    if (!ec && bytes > 40)
      mi.eigenpairs = static_cast<int>((bytes - 40) / (8 * (static_cast<std::uintmax_t>(n) + 1)));
    mi.solve = false;
  }
  const SpangyMemory mem = spangy_memory(mi);
  info("memory estimate: about " + g3(mem.total / kGiB) + " GiB (eigenvectors " +
       g3(mem.eigenvectors / kGiB) + ", LDL^T factors " + g3(mem.factors / kGiB) + " for " +
       std::to_string(mem.slices) + " slices, Lanczos work " + g3(mem.lanczos / kGiB) +
       "), limit " + g3(opt.max_memory_gib) + " GiB");
  if (mem.total > opt.max_memory_gib * kGiB)
    throw Error(src + ": N = " + std::to_string(mi.eigenpairs) + " eigenpairs on " +
                std::to_string(n) + " vertices need about " + g3(mem.total / kGiB) +
                " GiB (estimate), above the limit " + g3(opt.max_memory_gib) +
                " GiB (--max-memory-gib); lower --eigenpairs" +
                (mi.workers > 1 && mi.solve ? " or --threads" : "") + ", or coarsen the mesh");

  // Eigenpairs.
  t = Clock::now();
  EigenPairs e;
  const std::uint64_t sum = mesh_checksum(m.points, F);
  // Pinched surfaces (see kPinchRatio): refused, not just warned about, since
  // their band powers look like any others (finite, plausible) and would
  // sit in a study's table next to surfaces whose bands mean other
  // wavelengths, with the warning lost in a pipeline log. Checked before the
  // expensive solve, so the refusal is cheap; --allow-pinched analyses such a
  // surface on purpose.
  auto check_pinch = [&](double l1, double l2, const std::string& from) {
    const double ratio = l1 * area / (8 * M_PI), gap = l2 / l1;
    info("lambda_1 area / (8 pi) = " + g3(ratio) + ", lambda_2 / lambda_1 = " + g3(gap) + from);
    if (!(ratio < kPinchRatioAlone || (ratio < kPinchRatio && gap > kPinchGap))) return;
    const std::string what =
        src + ": the surface is pinched (nearly disconnected, e.g. lobes joined by a thin neck): " +
        "lambda_1 area / (8 pi) = " + g3(ratio) + " (1 for a sphere, at most 1 for any closed " +
        "surface of genus 0, 0.56-0.89 on brain surfaces) and lambda_2 / lambda_1 = " + g3(gap) +
        " (at most 2.2 on brain surfaces): lambda_1 is the neck mode, and the bands, which " +
        "start at lambda_1 (B1 = [l1, 4 l1], ...), hold other wavelengths than on an unpinched " +
        "surface of this size";
    if (!opt.allow_pinched)
      throw Error(what + "; check the mesh (a thin bridge or two lobes touching), or pass " +
                  "--allow-pinched to analyse it as it is");
    warn(what + " (--allow-pinched)");
  };
  if (!opt.eigen_in.empty()) {
    read_eigenpairs(opt.eigen_in, n, sum, e.values, e.vectors);
    if (e.values.size() != N)
      warn(opt.eigen_in + " holds " + std::to_string(e.values.size()) +
           " eigenpairs; using them (not --eigenpairs " + std::to_string(N) + ")");
    if (e.values.size() >= 3) check_pinch(e.values[1], e.values[2], " (" + opt.eigen_in + ")");
  } else {
    // Three eigenpairs first (one factorisation, a short Lanczos run).
    const EigenPairs low =
        with_context(src + ": pinch check", [&] { return eigen_solve(L, B, std::min(3, n - 1)); });
    if (low.values.size() >= 3) check_pinch(low.values[1], low.values[2], "");
    EigenSolveOptions o;
    o.max_iterations = opt.max_iterations;
    o.slice_eigenpairs = opt.slice;
    o.workers = threads();
    Progress bar("spangy eigen-solve", 1.0, quiet());
    o.progress = [&](double done, double total, const std::string& status) {
      bar.update(done / total, status);
    };
    e = with_context(src, [&] { return eigen_solve(L, B, N, o); });
    bar.finish(std::to_string(e.stats.slices) + " slices");
  }
  const double t_eig = since(t);
  const int Nused = static_cast<int>(e.values.size());

  // Spectrum.
  t = Clock::now();
  const Eigen::VectorXd C = spectral_coefficients(H, B, e.vectors);
  const std::vector<BandRange> bands = spectral_bands(e.values);
  const std::vector<double> power = band_powers(C, bands);
  const Eigen::MatrixXd synth = band_synthesis(e.vectors, C, bands);
  const Eigen::VectorXi label = dominant_band(H, synth);
  const int nb = static_cast<int>(bands.size());
  const auto parcels = band_parcels(F, label, nb - 1);
  const double sum_c2 = C.squaredNorm();
  const double int_h2 = H.dot(B * H);
  const double t_spec = since(t);

  double rest = 0;
  for (int k = 1; k < nb; ++k) rest += power[k];
  json j;
  j["surface"] = src;
  j["vertices"] = n;
  j["area_mm2"] = area;
  j["GA"] = m.field_data.count("GA") ? json(m.field("GA")) : json(nullptr);
  j["eigenpairs"] = Nused;
  j["lambda_1"] = e.values[1];
  j["lambda_max"] = e.values[Nused - 1];
  j["curvature"] = source;
  j["clipped_vertices"] = clipped;
  json ranges = json::array(), wl = json::array(), bp = json::array(), rp = json::array();
  for (int k = 0; k < nb; ++k) {
    ranges.push_back({bands[k][0], bands[k][1]});
    if (k == 0 || bands[k][1] < bands[k][0])
      wl.push_back({nullptr, nullptr});
    else
      wl.push_back({2 * M_PI / std::sqrt(e.values[bands[k][0]]),
                    2 * M_PI / std::sqrt(e.values[bands[k][1]])});
    bp.push_back(power[k]);
    rp.push_back(k == 0 || !(rest > 0) ? json(nullptr) : json(power[k] / rest));
  }
  j["band_ranges"] = ranges;
  j["band_wavelength_mm"] = wl;
  j["band_power"] = bp;
  j["relative_power"] = rp;
  if (nb >= 7) {
    j["folding_power"] = power[4] + power[5] + power[6];
  } else {
    j["folding_power"] = nullptr;
    warn(src + ": only " + std::to_string(nb) + " bands (B0..B" + std::to_string(nb - 1) +
         ") with " + std::to_string(Nused) +
         " eigenpairs; folding_power (B4+B5+B6) needs 7: raise --eigenpairs");
  }
  json pj = json::array();
  for (int k = 1; k < nb; ++k)
    pj.push_back({{"band", k}, {"positive", parcels[k - 1][0]}, {"negative", parcels[k - 1][1]}});
  j["parcels"] = pj;
  j["sum_c2"] = sum_c2;
  j["integral_h2"] = int_h2;
  j["timings_s"] = {{"curvature", t_curv},
                    {"assembly", t_asm},
                    {"factorisation", e.stats.factorisation_s},
                    {"eigen_solve", opt.eigen_in.empty() ? e.stats.lanczos_s : t_eig},
                    {"spectrum", t_spec},
                    {"total", since(t_all)}};
  if (opt.eigen_in.empty())
    j["eigen_solver"] = {{"slices", e.stats.slices},
                         {"operator_applies", e.stats.operator_applies},
                         {"restarts", e.stats.restarts}};
  // Depends on --threads (workers): like timings_s, not part of the result.
  j["memory_estimate_gib"] = mem.total / kGiB;
  for (double v : power)
    if (!std::isfinite(v)) throw Error(src + ": a band power is not finite");
  if (!std::isfinite(sum_c2) || !std::isfinite(int_h2))
    throw Error(src + ": spectrum is not finite");

  if (!opt.eigen_out.empty()) write_eigenpairs(opt.eigen_out, e.values, e.vectors, sum);
  if (!opt.vertex_out.empty()) {
    Mesh out;
    out.points = m.points;
    out.cells = m.cells;
    out.field_data = m.field_data;
    DataArray h{1, std::vector<double>(H.data(), H.data() + n), ScalarType::Float64};
    out.point_data["mean_curvature"] = h;
    DataArray lab{1, std::vector<double>(static_cast<std::size_t>(n)), ScalarType::Int32};
    for (int i = 0; i < n; ++i) lab.values[i] = label[i];
    out.point_data["dominant_band"] = lab;
    for (int k = 0; k < nb; ++k) {
      DataArray s{1, std::vector<double>(synth.col(k).data(), synth.col(k).data() + n),
                  ScalarType::Float64};
      out.point_data["band_" + std::to_string(k)] = s;
    }
    write_mesh(out, opt.vertex_out);
  }
  const std::string text = j.dump(2) + "\n";
  if (opt.output == "-")
    std::cout << text << std::flush;
  else
    write_file_atomic(opt.output, text);
}

}  // namespace foldkit::cli

// spangy: spectral analysis of gyrification (Germanaud et al. 2012) of a
// closed surface, as slam does it (docs/design.md section 5, issue 5). Thin adapter:
// lib/surface_check, mean_curvature, zscore_clip, laplace_beltrami,
// eigen_solve, pinch_check, spectrum_bands, spangy_report, eigenpairs_file,
// spangy_memory, choose_eigenpairs.
// GCC 12 false positive inside Eigen AVX-512 GEMM kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/format_number.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "io/eigenpairs_file.hpp"
#include "io/mesh_io.hpp"
#include "measure/zscore_clip.hpp"
#include "mesh/surface_check.hpp"
#include "mesh/surface_measures.hpp"
#include "spectral/choose_eigenpairs.hpp"
#include "spectral/eigen_solve.hpp"
#include "spectral/laplace_beltrami.hpp"
#include "spectral/mean_curvature.hpp"
#include "spectral/pinch_check.hpp"
#include "spectral/spangy_memory.hpp"
#include "spectral/spangy_report.hpp"
#include "spectral/spectrum_bands.hpp"

namespace foldkit::cli {

namespace {

struct Options {
  std::string input, output = "-", vertex_out, eigen_out, eigen_in, curvature,
                     curvature_array = "mean_curvature";
  int eigenpairs = kStudyEigenpairs;
  // --eigenpairs as given: a count, or "band6" (N chosen from the surface,
  // spectral/choose_eigenpairs.hpp); band6 then holds the choice made.
  std::string eigenpairs_arg = std::to_string(kStudyEigenpairs);
  std::optional<EigenpairChoice> band6;
  bool no_clip = false;
  int max_iterations = 3000;
  int max_steps = 0;
  std::string lanczos = "unrestarted";
  int slice = 0;
  double max_memory_gib = 0;
  bool allow_pinched = false;
  bool coefficients = false;
  std::string format = "json";
} opt;

// Default --max-memory-gib: this fraction of the physical memory, leaving
// room for the system and other jobs.
constexpr double kMemoryFraction = 0.8;

std::string g3(double v) {
  return format_number(v, "%.3g");
}
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The mean curvature H (#V, 1/mm): computed, or read from --curvature;
// outliers clipped unless --no-clip. Sets `source` and `clipped`.
Eigen::VectorXd curvature(const Mesh& m, const Tris& F, const std::string& src, std::string& source,
                          int& clipped) {
  const int n = static_cast<int>(m.num_points());
  Eigen::VectorXd H;
  source = "computed";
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
  clipped = opt.no_clip ? 0 : zscore_clip(H, 3.0);
  return H;
}

// The run's memory estimate; refuses before the eigen-solve what cannot fit.
SpangyMemory check_memory(const SparseMatrixd& L, int n, const std::string& src) {
  SpangyMemoryInput mi;
  mi.vertices = n;
  mi.matrix_nonzeros = L.nonZeros();
  mi.eigenpairs = opt.eigenpairs;
  mi.slice_eigenpairs = opt.slice;
  mi.workers = threads();
  mi.arpack = opt.lanczos == "arpack";
  if (opt.eigen_in.empty()) {
    mi.factor_nonzeros = with_context(src, [&] { return ldlt_factor_nonzeros(L); });
  } else {
    // The file's own eigenpair count; read_eigenpairs checks the file itself.
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(opt.eigen_in, ec);
    const Eigen::Index in_file = ec ? -1 : eigenpairs_in_file(bytes, n);
    if (in_file >= 0) mi.eigenpairs = static_cast<int>(in_file);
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
  return mem;
}

// Pinched surfaces (spectral/pinch_check.hpp): refused, not just warned
// about, since their band powers look like any others (finite, plausible)
// and would sit in a study's table next to surfaces whose bands mean other
// wavelengths, with the warning lost in a pipeline log. Checked before the
// expensive solve, so the refusal is cheap; --allow-pinched analyses such a
// surface on purpose.
void check_pinch(double l1, double l2, double area, const std::string& src,
                 const std::string& from) {
  const PinchVerdict v = pinch_check(l1, l2, area);
  info(v.measures + from);
  if (!v.pinched) return;
  const std::string what = src + ": " + v.message;
  if (!opt.allow_pinched)
    throw Error(what + "; check the mesh (a thin bridge or two lobes touching), or pass " +
                "--allow-pinched to analyse it as it is");
  warn(what + " (--allow-pinched)");
}

// --eigenpairs band6: N from the surface, once lambda_1 is known (the pinch
// check's solve), counted by inertia; then the memory check for that N.
void choose_band6(const SparseMatrixd& L, const SparseMatrixd& B, const EigenPairs& low, int n,
                  double area, const std::string& src, SpangyMemory& mem) {
  if (low.values.size() < 2)
    throw Error(src + ": too few vertices to choose N (--eigenpairs band6)");
  const double scale = 4 * M_PI / area;
  *opt.band6 = with_context(src + ": choosing N", [&] {
    return choose_eigenpairs([&](double s) { return eigenvalues_below(L, B, s, scale); },
                             low.values[1], area);
  });
  const EigenpairChoice& c = *opt.band6;
  info("--eigenpairs band6: N = " + std::to_string(c.eigenpairs) + " (eigenvalues below " +
       format_number(c.end_ratio, "%g") + " lambda_1: " + std::to_string(c.below_end) +
       "; Weyl's estimate " + format_number(c.weyl_estimate, "%.0f") + ")");
  if (c.eigenpairs >= n)
    throw Error(src + ": --eigenpairs band6 needs N = " + std::to_string(c.eigenpairs) +
                " eigenpairs (band 6 up to " + format_number(c.end_ratio, "%g") +
                " lambda_1), which must be below the vertex count " + std::to_string(n) +
                "; give N or refine the mesh");
  opt.eigenpairs = c.eigenpairs;
  mem = check_memory(L, n, src);
}

// The eigenpairs: read from --eigen-in, or solved for (after the pinch
// check on the three lowest).
EigenPairs eigenpairs(const SparseMatrixd& L, const SparseMatrixd& B, int n, std::uint64_t sum,
                      double area, const std::string& src, SpangyMemory& mem) {
  EigenPairs e;
  if (!opt.eigen_in.empty()) {
    read_eigenpairs(opt.eigen_in, n, sum, e.values, e.vectors);
    if (e.values.size() != opt.eigenpairs)
      warn(opt.eigen_in + " holds " + std::to_string(e.values.size()) +
           " eigenpairs; using them (not --eigenpairs " + std::to_string(opt.eigenpairs) + ")");
    if (e.values.size() >= 3)
      check_pinch(e.values[1], e.values[2], area, src, " (" + opt.eigen_in + ")");
    return e;
  }
  // Three eigenpairs first (one factorisation, a short Lanczos run).
  EigenSolveOptions pinch;  // the user's method and limits, one run
  pinch.method = opt.lanczos == "arpack" ? LanczosMethod::arpack : LanczosMethod::unrestarted;
  pinch.max_iterations = opt.max_iterations;
  pinch.max_steps = opt.max_steps;
  const EigenPairs low = with_context(src + ": pinch check",
                                      [&] { return eigen_solve(L, B, std::min(3, n - 1), pinch); });
  if (low.values.size() >= 3) check_pinch(low.values[1], low.values[2], area, src, "");
  if (opt.band6) choose_band6(L, B, low, n, area, src, mem);
  const int N = opt.eigenpairs;
  EigenSolveOptions o;
  o.method = pinch.method;
  o.max_iterations = opt.max_iterations;
  o.max_steps = opt.max_steps;
  o.slice_eigenpairs = opt.slice;
  o.workers = threads();
  Progress bar("spangy eigen-solve", 1.0, quiet());
  o.progress = [&](double done, double total, const std::string& status) {
    bar.update(done / total, status);
  };
  e = with_context(src, [&] { return eigen_solve(L, B, N, o); });
  bar.finish(std::to_string(e.stats.slices) + " slices");
  return e;
}

// --vertex-out: the surface with mean_curvature, dominant_band and band_k.
void write_vertex_out(const Mesh& m, const Eigen::VectorXd& H, const Eigen::VectorXi& label,
                      const Eigen::MatrixXd& synth) {
  const Eigen::Index n = m.num_points();
  Mesh out;
  out.points = m.points;
  out.cells = m.cells;
  out.field_data = m.field_data;
  DataArray h{1, std::vector<double>(H.data(), H.data() + n), ScalarType::Float64};
  out.point_data["mean_curvature"] = h;
  DataArray lab{1, std::vector<double>(static_cast<std::size_t>(n)), ScalarType::Int32};
  for (Eigen::Index i = 0; i < n; ++i) lab.values[i] = label[i];
  out.point_data["dominant_band"] = lab;
  for (Eigen::Index k = 0; k < synth.cols(); ++k) {
    DataArray s{1, std::vector<double>(synth.col(k).data(), synth.col(k).data() + n),
                ScalarType::Float64};
    out.point_data["band_" + std::to_string(k)] = s;
  }
  write_mesh(out, opt.vertex_out);
}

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
          "(estimated peak memory of the run for this --threads); with --eigenpairs band6 "
          "eigenpairs_rule (the N chosen, how); bands (the same per band: name "
          "B0..Bk, lambda_range [l1 4^(k-1), l1 4^k] in 1/mm^2, eigenpairs, wavelength_mm, power, "
          "relative_power), foldkit (version and command line); with --coefficients, "
          "coefficients {lambda, c} per eigenpair. --format csv writes the bands as CSV "
          "instead: band,name,lambda_min,lambda_max,first,last,wavelength_max_mm,"
          "wavelength_min_mm,power,relative_power.\n\n"
          "Refused (exit 1) before the eigen-solve: runs whose estimated memory exceeds "
          "--max-memory-gib, and pinched surfaces (nearly disconnected lobes, whose lambda_1 is a "
          "neck mode: lambda_1 A / (8 pi) below 0.25 with lambda_2 / lambda_1 above 5, or below "
          "0.05) unless --allow-pinched.\n\n"
          "--vertex-out writes the surface with point data mean_curvature, dominant_band "
          "(Int32, +k on H > 0, -k on H <= 0) and band_0, band_1, ... (band syntheses of H).",
          {kGermanaud2012, kStudy}};
}

void usage(App& app) {
  app.add_option("SURFACE", opt.input, "closed triangle surface (mm); - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "result (--format); - = stdout")
      ->capture_default_str();
  app.add_option("--format", opt.format, "json (everything) | csv (the bands, one row each)")
      ->check(IsMember({"json", "csv"}))
      ->capture_default_str();
  app.add_flag("--coefficients", opt.coefficients,
               "JSON: add every eigenpair's lambda and coefficient C_i (coefficients.lambda, .c)");
  app.add_option("--eigenpairs", opt.eigenpairs_arg,
                 "number N of Laplace-Beltrami eigenpairs (below the vertex count), or band6: N "
                 "chosen so that band 6 reaches 2048 lambda_1")
      ->check(Custom(
          [](std::string& v) {
            return parse_eigenpairs(v) ? std::string()
                                       : "must be a positive count or band6, not '" + v + "'";
          },
          ""))
      ->type_name("N|band6")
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
  app.add_option("--lanczos", opt.lanczos,
                 "Lanczos method: unrestarted (own, one Gram-Schmidt pass per step) or "
                 "arpack (ARPACK's dsaupd with implicit restarts; the reference)")
      ->check(IsMember({"unrestarted", "arpack"}))
      ->capture_default_str();
  app.add_option("--max-iterations", opt.max_iterations,
                 "--lanczos arpack: ARPACK restarts allowed per Lanczos run")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-steps", opt.max_steps,
                 "--lanczos unrestarted: Lanczos vectors allowed per run; 0 = 6 nev + 100")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--slice-eigenpairs", opt.slice,
                 "eigenpairs per spectrum slice (Lanczos run); 0 = automatic")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  const double phys = physical_memory_bytes();
  opt.max_memory_gib =
      phys > 0 ? kMemoryFraction * phys / kGiB : std::numeric_limits<double>::infinity();
  app.add_option("--max-memory-gib", opt.max_memory_gib,
                 "refuse runs whose estimated peak memory (eigenvectors, LDL^T factors, Lanczos "
                 "work of the --threads workers, matrices) exceeds this, GiB; default 80% of the "
                 "physical memory")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_flag("--allow-pinched", opt.allow_pinched,
               "analyse a pinched surface (nearly disconnected lobes: lambda_1 is a neck mode) "
               "with a warning instead of refusing it");
}

void run() {
  // Dense products single-threaded: the same bytes for any --threads.
  Eigen::setNbThreads(1);
  if (opt.coefficients && opt.format != "json")
    throw UsageError("--coefficients needs --format json (the CSV holds one row per band)");
  if (!opt.eigen_in.empty() && !opt.eigen_out.empty())
    throw UsageError("--eigen-in and --eigen-out together: nothing new to save");
  // --eigenpairs band6 (a count otherwise; CLI11 checked it is one or the other).
  opt.eigenpairs = parse_eigenpairs(opt.eigenpairs_arg).value_or(kStudyEigenpairs);
  if (opt.eigenpairs == 0) {
    if (!opt.eigen_in.empty())
      throw UsageError(
          "--eigenpairs band6 chooses N for a solve; with --eigen-in the file's N is used");
    opt.band6 = EigenpairChoice{};
  }
  const auto t_all = Clock::now();
  const std::string src = opt.input == "-" ? "stdin" : opt.input;
  Mesh m = read_mesh(opt.input);
  if (!m.is_surface()) throw Error(src + ": is not a triangle surface (run surface-extract)");
  const Tris F = m.cells;
  with_context(src, [&] { surface_check(m.points, F); });
  const int n = static_cast<int>(m.num_points());
  if (!opt.band6 && opt.eigenpairs >= n && opt.eigen_in.empty())
    throw Error(src + ": --eigenpairs " + std::to_string(opt.eigenpairs) +
                " must be below the vertex count " + std::to_string(n));

  SpangyReportInput r;
  r.surface = src;
  r.vertices = n;
  auto t = Clock::now();
  const Eigen::VectorXd H = curvature(m, F, src, r.curvature, r.clipped_vertices);
  r.timings.curvature = since(t);

  t = Clock::now();
  SparseMatrixd L, B;
  laplace_beltrami(m.points, F, L, B);
  r.area_mm2 = total_area(m.points, F);
  r.timings.assembly = since(t);
  // A fixed N is checked now; band6 once N is chosen (in eigenpairs()).
  SpangyMemory mem;
  if (!opt.band6) mem = check_memory(L, n, src);

  t = Clock::now();
  const std::uint64_t sum = mesh_checksum(m.points, F);
  const EigenPairs e = eigenpairs(L, B, n, sum, r.area_mm2, src, mem);
  const double t_eig = since(t);

  t = Clock::now();
  const Eigen::VectorXd C = spectral_coefficients(H, B, e.vectors);
  r.bands = spectral_bands(e.values);
  r.power = band_powers(C, r.bands);
  const Eigen::MatrixXd synth = band_synthesis(e.vectors, C, r.bands);
  const Eigen::VectorXi label = dominant_band(H, synth);
  const int nb = static_cast<int>(r.bands.size());
  r.parcels = band_parcels(F, label, nb - 1);
  r.sum_c2 = C.squaredNorm();
  r.integral_h2 = H.dot(B * H);
  r.timings.spectrum = since(t);

  if (m.field_data.count("GA")) r.ga = m.field("GA");
  r.eigenvalues = e.values;
  r.timings.factorisation = e.stats.factorisation_s;
  r.timings.eigen_solve = opt.eigen_in.empty() ? e.stats.lanczos_s : t_eig;
  r.timings.total = since(t_all);
  if (opt.eigen_in.empty()) r.solver = e.stats;
  r.memory_estimate_gib = mem.total / kGiB;
  if (opt.coefficients) r.coefficients = C;
  if (opt.band6) r.eigenpairs_rule = eigenpair_choice_json(*opt.band6);
  const nlohmann::ordered_json j = spangy_report(r);
  if (nb < 7)
    warn(src + ": only " + std::to_string(nb) + " bands (B0..B" + std::to_string(nb - 1) +
         ") with " + std::to_string(e.values.size()) +
         " eigenpairs; folding_power (B4+B5+B6) needs 7: raise --eigenpairs");
  for (double v : r.power)
    if (!std::isfinite(v)) throw Error(src + ": a band power is not finite");
  if (!std::isfinite(r.sum_c2) || !std::isfinite(r.integral_h2))
    throw Error(src + ": spectrum is not finite");

  if (!opt.eigen_out.empty()) write_eigenpairs(opt.eigen_out, e.values, e.vectors, sum);
  if (!opt.vertex_out.empty()) write_vertex_out(m, H, label, synth);
  const std::string text = opt.format == "csv" ? csv_provenance_comment() + spangy_bands_csv(r)
                                               : json_with_provenance(j.dump(2) + "\n");
  if (opt.output == "-")
    std::cout << text << std::flush;
  else
    write_file_atomic(opt.output, text);
}

}  // namespace foldkit::cli

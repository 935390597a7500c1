// slab-onset: the wrinkling onset strain of a stiff film on a soft substrate
// as a bifurcation point, per wavelength (lib/model/slab_onset.hpp), for the
// element comparison of results/validation/ELEMENTS.md.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/csv_columns.hpp"
#include "model/onset_curve.hpp"
#include "model/slab_onset.hpp"
#include "model/slab_scene.hpp"
#include "model/thin_film.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string output, summary, scan_csv;
  double ratio = 10, h = 0.04, depth = 1.0, bulk = 5.0, dt_scale = 2.0, duration = 3, ramp = 0.02,
         tol = 2e-3;
  int film_layers = 4, cells = 8, max_evals = 10;
  std::string element = "linear";
  bool smooth = false, kuhn = false;
  std::vector<double> lambda_over_h;
  std::vector<double> bracket, rates_at;
} opt;

// The summary JSON of a scan: the lowest point and a parabola through it and
// its neighbours, the theory-shaped fit, the predictions and the errors.
void write_summary(const std::vector<double>& lam, const std::vector<double>& eps,
                   const ThinFilmPrediction& th, long total_steps, double total_cpu) {
  const double eps_ps = th.onset_plane_strain, lam_ps = th.wavelength_plane_strain;
  const ScanMinimum mn = scan_minimum(lam, eps);
  const double lmin = mn.wavelength, emin = mn.onset;
  const bool interior = mn.interior;
  nlohmann::ordered_json j;
  j["element"] = opt.element;
  j["ratio"] = opt.ratio;
  j["film_layers"] = opt.film_layers;
  j["cells_x"] = opt.cells;
  j["depth"] = opt.depth;
  j["sharp_film"] = !opt.smooth;
  j["onset_strain"] = emin;
  j["wavelength"] = lmin;
  j["minimum_interior"] = interior;
  j["predicted_onset_plane_strain"] = eps_ps;
  j["predicted_wavelength_plane_strain"] = lam_ps;
  j["predicted_onset_incompressible"] = th.onset_incompressible;
  j["predicted_wavelength_incompressible"] = th.wavelength_incompressible;
  j["onset_error"] = emin / eps_ps - 1;
  j["wavelength_error"] = lmin / lam_ps - 1;
  // The theory's curve shape fitted to every scanned wavelength
  // (model/onset_curve.hpp), and the wavelength predicted for the grown
  // film's natural thickness h / (1 - eps): growth is not strain, so the
  // stress-free film that wrinkles is that thick (docs/design.md section 6.4).
  j["fit"] = nullptr;
  if (eps.size() >= 2) {
    try {
      const OnsetCurveFit f = fit_onset_curve(lam, eps);
      const double lam_grown = lam_ps / (1 - f.onset);
      j["fit"] = {{"onset_strain", f.onset},
                  {"wavelength", f.wavelength},
                  {"rms_residual", f.rms_residual},
                  {"minimum_inside", f.minimum_inside},
                  {"onset_error", f.onset / eps_ps - 1},
                  {"wavelength_error", f.wavelength / lam_ps - 1},
                  {"predicted_wavelength_grown_film", lam_grown},
                  {"wavelength_error_grown_film", f.wavelength / lam_grown - 1}};
    } catch (const Error& e) {
      warn(std::string(e.what()));
    }
  }
  j["steps"] = total_steps;
  j["cpu_s"] = total_cpu;
  write_file_atomic(opt.summary, j.dump(2) + "\n");
}

// The lambda and onset_strain columns of a scan CSV ('#' lines skipped).
void read_scan_csv(const std::string& path, std::vector<double>* lam, std::vector<double>* eps) {
  CsvColumns t = read_csv_columns(read_file(path), path, {"lambda", "onset_strain"});
  *lam = std::move(t.values[0]);
  *eps = std::move(t.values[1]);
}
}  // namespace

ToolSpec spec() {
  return {"slab-onset",
          "wrinkling onset strain of a film on a substrate, per wavelength",
          "For each wavelength lambda (--lambda-over-h, in film thicknesses h) builds a "
          "mirror cell of the slab scene, Lx = lambda / 2, with --cells-x cells along x, a "
          "substrate --depth lambda deep (cells of the x spacing) and --film-layers layers "
          "through the film (a sharp film unless --smooth-film: then grow's logistic gm with "
          "H = h). The film (mu = 1) grows in x and z (growth normal y); at a held strain the "
          "surface mode cos(pi x / Lx) is seeded and grow's damped dynamics run for "
          "--duration lambda^2 model time with --element linear (grow's tet) or quadratic "
          "(10-node tets, P2/P0); the onset strain is the root of the mode's growth rate "
          "(regula falsi to --tol relative). Writes CSV (lambda, onset strain, cost) and an "
          "optional JSON summary: the smallest onset, its wavelength from a parabola through "
          "the three lowest points, and the thin-film predictions.",
          {kAllen1969}};
}

void usage(App& app) {
  add_output(app, "-o,--output", opt.output,
             "CSV: one row per wavelength (required unless --scan-csv)");
  add_output(app, "--summary", opt.summary, "JSON summary");
  app.add_option("--ratio", opt.ratio, "film / substrate shear modulus mu_f / mu_s")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--film-thickness", opt.h, "film thickness h, model units")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--film-layers", opt.film_layers, "element layers through the film")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--cells-x", opt.cells, "cells along the half wavelength")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--depth", opt.depth, "substrate depth, in wavelengths")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--lambda-over-h", opt.lambda_over_h, "wavelengths, in film thicknesses")
      ->required();
  app.add_option("--element", opt.element, "linear or quadratic")
      ->check(IsMember({"linear", "quadratic"}))
      ->capture_default_str();
  app.add_flag("--smooth-film", opt.smooth,
               "grow's smooth gm step (H = h) instead of a sharp film");
  app.add_flag("--kuhn-cells", opt.kuhn,
               "plain Kuhn cells (default: mirror cells, so the flat state is uniform in x)");
  app.add_option("--bulk", opt.bulk, "bulk modulus K")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--dt-scale", opt.dt_scale, "time step scale")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--duration", opt.duration, "run length per lambda^2, model time")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--ramp", opt.ramp, "growth ramp, model time")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--rtol", opt.tol, "relative width of the final strain bracket")
      ->check(PositiveNumber)
      ->capture_default_str();
  deprecate(app.add_option("--tol", opt.tol)->check(PositiveNumber), "--rtol");
  app.add_option("--max-evals", opt.max_evals, "runs per wavelength at most")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--strain-bracket", opt.bracket,
                 "first two strains (default 0.9 and 1.3 times the plane-strain prediction)")
      ->expected(2);
  app.add_option("--scan-csv", opt.scan_csv,
                 "no runs: write --summary for the wavelengths and onsets of this CSV, written "
                 "by an earlier slab-onset with the same --ratio --film-thickness --bulk");
  app.add_option("--rates-at", opt.rates_at,
                 "no root search: one row per wavelength and strain with the mode's growth rate "
                 "(CSV lambda, strain, rate, c1, steps)");
}

void run() {
  const double mus = 1.0 / opt.ratio;
  const ThinFilmPrediction th = thin_film_prediction(opt.ratio, opt.bulk, opt.h);
  const double eps_ps = th.onset_plane_strain;
  const double b0 = opt.bracket.size() == 2 ? opt.bracket[0] : 0.9 * eps_ps;
  const double b1 = opt.bracket.size() == 2 ? opt.bracket[1] : 1.3 * eps_ps;
  if (!(b0 < b1 && b0 > 0 && b1 < 1)) throw Error("strain bracket must satisfy 0 < lo < hi < 1");
  if (!opt.scan_csv.empty()) {
    if (opt.summary.empty()) throw UsageError("--scan-csv needs --summary");
    std::vector<double> lam, eps;
    read_scan_csv(opt.scan_csv, &lam, &eps);
    write_summary(lam, eps, th, 0, 0);
    return;
  }
  if (opt.output.empty()) throw UsageError("--output is required");
  ModelParams p;
  p.mu_grey = 1.0;
  p.mu_white = mus;
  p.bulk = opt.bulk;
  p.dt_scale = opt.dt_scale;
  p.thickening = 0;
  p.contact = false;
  p.thickness_initial = opt.smooth ? opt.h : 1e6 * opt.h;
  ModeGrowthParams m;
  m.element = opt.element == "quadratic" ? SlabElement::Quadratic : SlabElement::Linear;
  m.ramp = opt.ramp;
  std::string csv =
      "lambda,lambda_over_h,onset_strain,runs,steps,tets,nodes_linear,cpu_s,thickening\n";
  std::vector<double> lam, eps;
  long total_steps = 0;
  double total_cpu = 0;
  for (double loh : opt.lambda_over_h) {
    const double lambda = loh * opt.h, Lx = 0.5 * lambda;
    SlabSceneParams sp;
    sp.nx = opt.cells;
    sp.ny = 1;
    sp.spacing = Lx / opt.cells;
    sp.nz = static_cast<int>(std::ceil((opt.h + opt.depth * lambda) / sp.spacing));
    sp.amplitude = 0;
    sp.growth_normal_axis = 1;
    sp.film_layers = opt.film_layers;
    sp.film_thickness = opt.h;
    sp.sharp_film = !opt.smooth;
    sp.mirror_cells = !opt.kuhn;
    m.subtract_base = opt.kuhn;  // mirror cells: the flat state is uniform, c1 = 0 exactly
    const State s = slab_scene(sp);
    m.duration = opt.duration * lambda * lambda;
    m.seed = 1e-4 * opt.h;
    long steps = 0;
    double thick = 0;
    const std::clock_t c0 = std::clock();
    auto rate = [&](double strain) {
      m.strain = strain;
      const ModeGrowth g = mode_growth(s, p, m);
      steps += g.steps;
      thick = g.thickening;
      return g.rate;
    };
    if (!opt.rates_at.empty()) {
      if (lam.empty()) csv = "lambda,strain,rate,c1,thickening,steps,inverted\n";
      for (double st : opt.rates_at) {
        m.strain = st;
        const ModeGrowth g = mode_growth(s, p, m);
        char b[256];
        std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%.6g,%.6g,%ld,%ld\n", lambda, st, g.rate, g.c1,
                      g.thickening, g.steps, g.inverted);
        csv += b;
      }
      lam.push_back(lambda);
      continue;
    }
    int evals = 0;
    const double e = increasing_root(rate, b0, b1, opt.tol * eps_ps, opt.max_evals, &evals);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    total_steps += steps;
    total_cpu += cpu;
    lam.push_back(lambda);
    eps.push_back(e);
    char b[256];
    std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%d,%ld,%ld,%ld,%.3f,%.6g\n", lambda, loh, e, evals,
                  steps, static_cast<long>(s.tets.rows()), static_cast<long>(s.X.rows()), cpu,
                  thick);
    csv += b;
    info("lambda/h " + std::to_string(loh) + ": onset strain " + std::to_string(e) + " (" +
         std::to_string(evals) + " runs)");
  }
  write_file_atomic(opt.output, csv);
  if (opt.summary.empty() || !opt.rates_at.empty()) return;
  write_summary(lam, eps, th, total_steps, total_cpu);
}

}  // namespace foldkit::cli

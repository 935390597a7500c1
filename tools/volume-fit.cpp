// volume-fit: brain volume and BLL over GA, quadratic fits, deviation from
// the study's curves (docs/design.md sections 4 and 5). Thin adapter over
// lib/measure/volume_fit.hpp and lib/render/gnuplot_chart.hpp.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "measure/volume_fit.hpp"
#include "render/gnuplot_chart.hpp"

namespace foldkit::cli {

namespace {
using json = nlohmann::ordered_json;

struct Options {
  std::vector<std::string> surfaces, csv;
  std::vector<std::vector<std::string>> sets;
  std::string output = "-", csv_out, chart, bll_model;
  double check = -1, check_bll = -1;
} opt;

std::string pct(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g%%", 100 * v);
  return b;
}
std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
// "0.59 GA^2 - 12.77 GA + 53.46" from {0.59, -12.77, 53.46}.
std::string poly_text(const std::vector<double>& c) {
  std::string s = num(c[0]) + " GA^2";
  s += (c[1] < 0 ? " - " : " + ") + num(std::fabs(c[1])) + " GA";
  s += (c[2] < 0 ? " - " : " + ") + num(std::fabs(c[2]));
  return s;
}
json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::optional<BllModel> model_of_label(const std::string& label) {
  if (label == "wang") return BllModel::Wang;
  if (label == "tallinen") return BllModel::Tallinen;
  return std::nullopt;
}

json curve_json(const CurveFit& c, const char* unit) {
  json j;
  j["unit"] = unit;
  j["coefficients"] = c.fit.coefficients;
  j["stderr"] = c.fit.stderr_.empty() ? json(nullptr) : json(c.fit.stderr_);
  j["r2"] = number_or_null(c.fit.r2);
  j["n"] = c.fit.n;
  j["dof"] = c.fit.dof;
  json d = json::object();
  for (const CurveDeviation& v : c.deviation) {
    json e;
    e["formula"] = v.formula;
    e["max_rel"] = v.max_rel;
    e["rms_rel"] = v.rms_rel;
    e["ga_at_max"] = v.ga_at_max;
    e["data_max_rel"] = v.data_max_rel;
    d[v.reference] = e;
  }
  j["deviation"] = d;
  return j;
}

json set_json(const VolumeFitResult& r) {
  json j;
  j["label"] = r.label;
  j["bll_model"] = r.bll_model ? json(to_string(*r.bll_model)) : json(nullptr);
  j["ga_range"] = {r.ga_min, r.ga_max};
  json s = json::array();
  for (const VolumeSample& v : r.samples) {
    json e;
    e["source"] = v.source;
    e["GA"] = v.ga;
    e["volume_ml"] = v.volume_ml;
    e["bll_mm"] = v.bll_mm;
    e["bll_claimed_mm"] = number_or_null(v.bll_claimed_mm);
    s.push_back(e);
  }
  j["samples"] = s;
  j["volume_fit"] = curve_json(r.volume, "ml");
  j["bll_fit"] = curve_json(r.bll, "mm");
  j["bll_claim_max_rel"] = number_or_null(r.bll_claim_max_rel);
  return j;
}
}  // namespace

ToolSpec spec() {
  return {"volume-fit",
          "volume and BLL over GA: quadratic fits and deviation from the study",
          "Inputs: surfaces written by surface-extract (GA, BLL model and long axis from their "
          "field data; volume by the divergence theorem, ml; BLL = extent along the long axis, "
          "mm), or CSV tables with the columns GA,volume_ml,bll_mm. Positional SURFACEs form one "
          "set; --set LABEL FILE... adds a labelled set (repeatable, e.g. --set wang a.vtu b.vtu "
          "--set tallinen c.vtu d.vtu); --csv [LABEL=]TABLE adds a table as a set. A set named "
          "wang or tallinen claims that BLL model.\n\n"
          "Per set: least-squares quadratics (GSL) of volume(GA) and BLL(GA), coefficients "
          "highest power first, standard errors (null when 3 samples leave no degree of "
          "freedom), R^2, and for each reference curve (the study's volume fit 0.59 GA^2 - "
          "12.77 GA + 53.46 ml; the Wang and Tallinen BLL models) the largest (max_rel) and RMS "
          "(rms_rel) relative deviation of the fit from the reference over the set's GA range, "
          "and the largest relative deviation of the samples themselves (data_max_rel).\n\n"
          "JSON: one set gives {label, bll_model, ga_range, samples, volume_fit, bll_fit, "
          "bll_claim_max_rel}; several sets give {sets: [...]} of those objects.\n\n"
          "--check TOL: exit 1 when any set's volume fit deviates from the study's by more than "
          "TOL (max_rel; 0.1 = 10%). --check-bll TOL: exit 1 when a surface's measured BLL "
          "differs from the BLL it claims (its BLL model at its GA) by more than TOL relative: "
          "this checks the zoom. Outputs are written before a check fails.",
          {kStudy}};
}

void usage(CLI::App& app) {
  app.add_option("SURFACE", opt.surfaces, "surfaces of one set (label from their BLL model)");
  app.add_option("--set", opt.sets, "LABEL FILE...: a labelled set of surfaces (repeatable)")
      ->expected(2, -1)
      ->allow_extra_args(false);
  app.add_option("--csv", opt.csv,
                 "[LABEL=]TABLE.csv with columns GA,volume_ml,bll_mm (repeatable)")
      ->allow_extra_args(false);
  add_output(app, "-o,--output", opt.output, "JSON result; - = stdout")->capture_default_str();
  add_output(app, "--csv-out", opt.csv_out,
             "CSV of the samples with fitted and reference values ('-' = stdout)");
  add_output(app, "--chart", opt.chart, "PNG chart of volume against GA (needs gnuplot)");
  app.add_option("--bll-model", opt.bll_model,
                 "BLL model claimed by sets whose label and surfaces do not say: wang | tallinen")
      ->check(CLI::IsMember({"wang", "tallinen"}));
  app.add_option("--check", opt.check,
                 "fail (exit 1) when the volume fit deviates from the study's fit by more than TOL "
                 "(relative)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--check-bll", opt.check_bll,
                 "fail (exit 1) when a measured BLL differs from its claimed BLL by more than TOL "
                 "(relative)")
      ->check(CLI::NonNegativeNumber);
}

void run() {
  if (opt.surfaces.empty() && opt.sets.empty() && opt.csv.empty())
    throw UsageError("no input: give SURFACE..., --set LABEL FILE... or --csv TABLE");
  if (opt.output == "-" && opt.csv_out == "-")
    throw UsageError("the JSON and the CSV cannot both go to stdout (use -o or --csv-out FILE)");
  if (!opt.chart.empty()) {
    if (opt.chart == "-") throw UsageError("--chart needs a file name");
    if (!gnuplot_available())
      throw Error("--chart needs gnuplot, which is not on PATH (install gnuplot-nox)");
  }
  std::optional<BllModel> fallback;
  if (!opt.bll_model.empty()) fallback = parse_bll_model(opt.bll_model);

  struct Input {
    std::string label;
    std::vector<VolumeSample> samples;
  };
  std::vector<Input> inputs;
  auto read_surfaces = [](const std::vector<std::string>& files) {
    std::vector<VolumeSample> v;
    for (const std::string& f : files)
      v.push_back(volume_sample_from_surface(read_mesh(f), f == "-" ? "stdin" : f));
    return v;
  };
  if (!opt.surfaces.empty()) {
    Input in;
    in.samples = read_surfaces(opt.surfaces);
    const int m = in.samples.front().bll_model;
    in.label = m == 0 ? "wang" : m == 1 ? "tallinen" : "surfaces";
    inputs.push_back(std::move(in));
  }
  for (const auto& s : opt.sets) {
    if (s.size() < 2) throw UsageError("--set needs a label and at least one file");
    inputs.push_back({s[0], read_surfaces({s.begin() + 1, s.end()})});
  }
  for (const std::string& c : opt.csv) {
    const auto eq = c.find('=');
    std::string label, path = c;
    if (eq != std::string::npos) label = c.substr(0, eq), path = c.substr(eq + 1);
    if (label.empty()) label = std::filesystem::path(path).stem().string();
    inputs.push_back({label, volume_samples_from_csv(read_file(path), path)});
  }
  for (std::size_t i = 0; i < inputs.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (inputs[i].label == inputs[k].label)
        throw UsageError("two input sets are labelled '" + inputs[i].label + "'");

  std::vector<VolumeFitResult> results;
  for (Input& in : inputs) {
    std::optional<BllModel> m = model_of_label(in.label);
    if (!m) m = fallback;
    results.push_back(volume_fit(in.label, std::move(in.samples), m));
    for (const std::string& n : results.back().notes) warn(n);
  }

  json out;
  if (results.size() == 1) {
    out = set_json(results[0]);
  } else {
    out["sets"] = json::array();
    for (const auto& r : results) out["sets"].push_back(set_json(r));
  }
  const std::string text = out.dump(2) + "\n";

  std::string csv;
  if (!opt.csv_out.empty()) {
    std::ostringstream c;
    c.precision(17);
    c << "set,source,GA,volume_ml,bll_mm,volume_fit_ml,volume_study_ml,bll_fit_mm,bll_wang_mm,"
         "bll_tallinen_mm\n";
    for (const auto& r : results)
      for (const VolumeSample& s : r.samples)
        c << r.label << "," << s.source << "," << s.ga << "," << s.volume_ml << "," << s.bll_mm
          << "," << r.volume.fit(s.ga) << "," << volume_reference_ml(s.ga) << "," << r.bll.fit(s.ga)
          << "," << bll_wang_mm(s.ga) << "," << bll_tallinen_mm(s.ga) << "\n";
    csv = c.str();
  }

  if (!opt.chart.empty()) {
    Chart ch;
    ch.title = "Brain volume over gestational age";
    ch.xlabel = "GA (weeks)";
    ch.ylabel = "volume (ml)";
    double lo = results[0].ga_min, hi = results[0].ga_max;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      lo = std::min(lo, r.ga_min), hi = std::max(hi, r.ga_max);
      ChartSeries pts, fit;
      pts.title = r.label + " (simulated)";
      pts.colour = fit.colour = static_cast<int>(i);
      for (const VolumeSample& s : r.samples) pts.x.push_back(s.ga), pts.y.push_back(s.volume_ml);
      const auto& c = r.volume.fit.coefficients;
      fit.title = r.label + " fit: " + poly_text(c);
      fit.style = ChartSeries::Style::Lines;
      for (int k = 0; k <= 100; ++k) {
        const double ga = r.ga_min + (r.ga_max - r.ga_min) * k / 100.0;
        fit.x.push_back(ga), fit.y.push_back(r.volume.fit(ga));
      }
      ch.series.push_back(pts);
      ch.series.push_back(fit);
    }
    ChartSeries study;
    study.title = "study: 0.59 GA^2 - 12.77 GA + 53.46";
    study.style = ChartSeries::Style::Lines;
    study.colour = 7;
    for (int k = 0; k <= 100; ++k) {
      const double ga = lo + (hi - lo) * k / 100.0;
      study.x.push_back(ga), study.y.push_back(volume_reference_ml(ga));
    }
    ch.series.push_back(study);
    gnuplot_chart(ch, opt.chart);
  }
  if (!csv.empty()) {
    if (opt.csv_out == "-")
      std::cout << csv << std::flush;
    else
      write_file_atomic(opt.csv_out, csv);
  }
  if (opt.output == "-")
    std::cout << text << std::flush;
  else
    write_file_atomic(opt.output, text);

  for (const auto& r : results)
    info("set '" + r.label + "': volume = " + poly_text(r.volume.fit.coefficients) + " ml (R^2 " +
         num(r.volume.fit.r2) + "), largest deviation from the study " +
         pct(r.volume.deviation[0].max_rel) + " at GA " + num(r.volume.deviation[0].ga_at_max));

  std::vector<std::string> failures;
  for (const auto& r : results) {
    if (opt.check >= 0 && r.volume.deviation[0].max_rel > opt.check)
      failures.push_back("set '" + r.label + "': volume fit deviates from the study's fit by " +
                         pct(r.volume.deviation[0].max_rel) + " (at GA " +
                         num(r.volume.deviation[0].ga_at_max) + "), tolerance " + pct(opt.check));
    if (opt.check_bll >= 0) {
      if (std::isnan(r.bll_claim_max_rel))
        failures.push_back("set '" + r.label +
                           "': --check-bll: the set's BLL model is unknown (name the set wang "
                           "or tallinen, or pass --bll-model)");
      else if (r.bll_claim_max_rel > opt.check_bll)
        failures.push_back("set '" + r.label + "': measured BLL differs from the claimed BLL by " +
                           pct(r.bll_claim_max_rel) + ", tolerance " + pct(opt.check_bll));
    }
  }
  if (!failures.empty()) {
    std::string msg = "check failed: " + failures[0];
    for (std::size_t i = 1; i < failures.size(); ++i) msg += "; " + failures[i];
    throw Error(msg);
  }
}

}  // namespace foldkit::cli

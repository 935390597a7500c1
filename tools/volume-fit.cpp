// volume-fit: brain volume and BLL over GA, quadratic fits, deviation from
// the study's curves (docs/design.md sections 4 and 5). Thin adapter over
// lib/measure/volume_fit.hpp and lib/render/gnuplot_chart.hpp.
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "measure/volume_fit.hpp"
#include "measure/volume_fit_report.hpp"
#include "render/gnuplot_chart.hpp"
#include "render/volume_chart.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::vector<std::string> surfaces, csv;
  std::vector<std::vector<std::string>> sets;
  std::string output = "-", csv_out, chart, bll_model;
  double check = -1, check_bll = -1;
} opt;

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

void usage(App& app) {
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
      ->check(IsMember({"wang", "tallinen"}));
  app.add_option("--check", opt.check,
                 "fail (exit 1) when the volume fit deviates from the study's fit by more than TOL "
                 "(relative)")
      ->check(NonNegativeNumber);
  app.add_option("--check-bll", opt.check_bll,
                 "fail (exit 1) when a measured BLL differs from its claimed BLL by more than TOL "
                 "(relative)")
      ->check(NonNegativeNumber);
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

  const std::vector<VolumeFitResult> results =
      fit_volume_sets(gather_volume_sets(opt.surfaces, opt.sets, opt.csv), fallback, warn);
  const std::string text = json_with_provenance(volume_fit_json(results));
  const std::string csv =
      opt.csv_out.empty() ? std::string() : csv_provenance_comment() + volume_fit_csv(results);
  if (!opt.chart.empty()) gnuplot_chart(volume_chart(results), opt.chart);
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
  for (const std::string& line : volume_fit_summary(results)) info(line);

  const std::vector<std::string> failures = volume_fit_failures(results, opt.check, opt.check_bll);
  if (!failures.empty()) {
    std::string msg = "check failed: " + failures[0];
    for (std::size_t i = 1; i < failures.size(); ++i) msg += "; " + failures[i];
    throw Error(msg);
  }
}

}  // namespace foldkit::cli

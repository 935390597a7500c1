// richardson: observed order of convergence, Richardson extrapolation and
// grid convergence index of a measure over a ladder of mesh refinements
// (docs/design.md section 5.11). Thin adapter over lib/measure/richardson.
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/provenance.hpp"
#include "measure/richardson.hpp"
#include "measure/richardson_report.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output = "-", format = "json", size = "spacing";
  double safety = 1.25;
} opt;
}  // namespace

ToolSpec spec() {
  return {"richardson",
          "order of convergence, Richardson extrapolation and GCI of a mesh ladder",
          "Reads lines 'SIZE VALUE' (blank-, tab- or comma-separated; '#' comments), one mesh "
          "each, at least three, and treats VALUE as phi(h) = phi_0 + C h^p near h = 0. For "
          "every three consecutive meshes (sorted coarse to fine) prints the observed order p "
          "(Celik's fixed point for unequal refinement ratios), the extrapolated phi_0, the "
          "relative change e_a between the finer two, and the grid convergence index GCI = "
          "safety e_a / (r21^p - 1), the relative error band of the finest value. A triple "
          "whose change grows under refinement is 'diverging' (no order, no extrapolation: the "
          "meshes are not in the asymptotic range); alternating changes are 'oscillating'. "
          "--size count reads SIZE as the cell count N of a 3D mesh of one volume, h = "
          "N^(-1/3). JSON (default) holds the points, every triple, the finest triple and "
          "change_finest; --format tsv prints one line per triple.",
          {"Roache PJ. Perspective: a method for uniform reporting of grid refinement studies. "
           "J. Fluids Eng. 116, 405-413 (1994)",
           "Celik IB, Ghia U, Roache PJ, Freitas CJ, Coleman H, Raad PE. Procedure for estimation "
           "and reporting of uncertainty due to discretization in CFD applications. J. Fluids "
           "Eng. 130, 078001 (2008)"}};
}

void usage(App& app) {
  app.add_option("LADDER", opt.input, "text file of 'SIZE VALUE' lines; - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "result file; - = stdout")->capture_default_str();
  app.add_option("--format", opt.format, "json | tsv")
      ->check(IsMember({"json", "tsv"}))
      ->capture_default_str();
  app.add_option("--size", opt.size, "spacing (SIZE is h) | count (SIZE is a 3D cell count)")
      ->check(IsMember({"spacing", "count"}))
      ->capture_default_str();
  app.add_option("--safety", opt.safety, "GCI safety factor (1.25 for three or more meshes)")
      ->check(PositiveNumber)
      ->capture_default_str();
}

void run() {
  const std::string src = opt.input == "-" ? "stdin" : opt.input;
  const std::vector<LadderPoint> points = ladder_from_text(
      read_file(opt.input), src, opt.size == "count" ? LadderSize::Count3d : LadderSize::Spacing);
  const std::vector<RichardsonTriple> triples = richardson_ladder(points, opt.safety);
  std::string out = opt.format == "json"
                        ? json_with_provenance(richardson_json(points, triples).dump(2) + "\n")
                        : csv_provenance_comment() + richardson_tsv(triples);
  if (opt.output == "-")
    std::cout << out << std::flush;
  else
    write_file_atomic(opt.output, out);
}

}  // namespace foldkit::cli

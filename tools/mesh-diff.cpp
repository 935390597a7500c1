// mesh-diff: compares two meshes within a tolerance (for golden tests).
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string_view>

#include "compare/mesh_compare.hpp"
#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace foldkit::cli {

namespace {
std::string path_a, path_b;
double rel = 1e-9, abs_tol = 1e-12;
int max_reports = 20;
std::vector<std::string> ignore;

}  // namespace

ToolSpec spec() {
  return {"mesh-diff", "compare two meshes within a tolerance",
          "Compares points, cells (exactly) and every point, cell and field array of B against A, "
          "in any formats read_mesh reads (as stored: orientation is not repaired). Values agree "
          "when |a - b| <= ATOL + RTOL * max(|a|, |b|). Prints the differences (array, index, both "
          "values) on stdout. Exit status: 0 same, 1 different (or unreadable input), 2 usage."};
}

void usage(App& app) {
  app.add_option("A", path_a, "first mesh (reference)")->required();
  app.add_option("B", path_b, "second mesh")->required();
  app.add_option("--rtol", rel, "relative tolerance")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--atol", abs_tol, "absolute tolerance (in the data's units)")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  // The spellings before the --rtol/--atol convention (docs/design.md section 2.1).
  deprecate(app.add_option("--tol", rel)->check(NonNegativeNumber), "--rtol");
  deprecate(app.add_option("--abs", abs_tol)->check(NonNegativeNumber), "--atol");
  app.add_option("--ignore", ignore, "array name to skip (repeatable)")->take_all();
  app.add_option("--max-reports", max_reports, "lines of differences shown at most")
      ->check(Range(1, 100000))
      ->capture_default_str();
}

void run() {
  if (path_a == "-" && path_b == "-") throw UsageError("only one of A and B can be stdin");
  Mesh a = read_mesh_as_stored(path_a), b = read_mesh_as_stored(path_b);
  MeshComparison r = mesh_compare(a, b, Tolerance{rel, abs_tol}, max_reports, ignore);
  if (r.same()) {
    std::ostringstream msg;
    msg << path_a << " and " << path_b << " agree (rtol " << rel << ", atol " << abs_tol << ")";
    info(msg.str());
    return;
  }
  std::cout << path_a << " vs " << path_b << ": " << r.differences << " difference"
            << (r.differences == 1 ? "" : "s") << "\n";
  for (const auto& s : r.reports) std::cout << s << "\n";
  std::cout.flush();
  std::exit(1);
}

}  // namespace foldkit::cli

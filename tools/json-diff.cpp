// json-diff: compares two JSON files structurally, numbers within tolerance.
#include <cstdlib>
#include <iostream>

#include "compare/json_compare.hpp"
#include "compare/json_document.hpp"
#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"

namespace foldkit::cli {

namespace {
std::string path_a, path_b;
double rtol = 1e-9, atol = 1e-12;
int max_reports = 20;
std::vector<std::string> ignore;
bool provenance = false;
}  // namespace

ToolSpec spec() {
  return {"json-diff", "compare two JSON files, numbers within a tolerance",
          "Objects must have the same members (order ignored), arrays the same length, strings, "
          "booleans and nulls must be equal, numbers agree when |a - b| <= ATOL + RTOL * "
          "max(|a|, |b|). The provenance member .foldkit (version and command line, docs/design.md "
          "section 3.1) is skipped unless --provenance. Prints the path of every difference (jq "
          "syntax, '.bands[3].power') on "
          "stdout. Exit status: 0 same, 1 different (or unreadable input), 2 usage."};
}

void usage(App& app) {
  app.add_option("A", path_a, "first JSON file (reference)")->required();
  app.add_option("B", path_b, "second JSON file")->required();
  app.add_option("--rtol", rtol, "relative tolerance")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--atol", atol, "absolute tolerance")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--ignore", ignore,
                 "member name ('runtime_s') or path ('.timing') to skip (repeatable)")
      ->take_all();
  app.add_flag("--provenance", provenance,
               "also compare .foldkit (the version and command line that wrote each file)");
  app.add_option("--max-reports", max_reports, "lines of differences shown at most")
      ->check(Range(1, 100000))
      ->capture_default_str();
}

void run() {
  if (path_a == "-" && path_b == "-") throw UsageError("only one of A and B can be stdin");
  if (!provenance) ignore.push_back(".foldkit");
  auto a = read_json(path_a), b = read_json(path_b);
  JsonComparison r = json_compare(a, b, Tolerance{rtol, atol}, max_reports, ignore);
  if (r.same()) {
    info(path_a + " and " + path_b + " agree");
    return;
  }
  std::cout << path_a << " vs " << path_b << ": " << r.differences << " difference"
            << (r.differences == 1 ? "" : "s") << "\n";
  for (const auto& s : r.reports) std::cout << s << "\n";
  std::cout.flush();
  std::exit(1);
}

}  // namespace foldkit::cli

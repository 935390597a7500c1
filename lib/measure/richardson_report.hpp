// The richardson tool's input and output (docs/design.md section 5.11):
// a ladder as text, one mesh per line, and the JSON / TSV summary.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "measure/richardson.hpp"

namespace foldkit {

enum class LadderSize {
  Spacing,  // first column: the representative mesh size h itself
  Count3d,  // first column: the cell count N of a 3D mesh of fixed volume, h = N^(-1/3)
};

// Lines "SIZE VALUE" (separated by blanks, tabs or one comma; '#' lines and
// blank lines skipped). Throws Error naming source:line for a line without
// exactly two numbers, a size that is not positive (a count below 1), or a
// value that is not finite.
std::vector<LadderPoint> ladder_from_text(const std::string& text, const std::string& source,
                                          LadderSize size);

// {"points": [{h, value}], "triples": [...], "finest": the last triple,
//  "change_finest": |phi1 - phi2| / |phi1| of the two finest meshes}.
// A triple: h_fine, h_mid, h_coarse, values, r21, r32, status, order,
// extrapolated, rel_change, rel_error_extrapolated, gci_fine, iterations;
// NaN is written as null.
nlohmann::ordered_json richardson_json(const std::vector<LadderPoint>& points,
                                       const std::vector<RichardsonTriple>& triples);

// One line per triple, tab-separated, with a header line: h_fine h_mid
// h_coarse value_fine value_mid value_coarse status order extrapolated
// rel_change gci_fine ("nan" where not defined).
std::string richardson_tsv(const std::vector<RichardsonTriple>& triples);

}  // namespace foldkit

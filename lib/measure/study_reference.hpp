// The study's published numbers (Wang et al., docs/design.md section 4), for
// comparison tables. Independent of our code: copied from the paper's table.
#pragma once
#include <array>

namespace foldkit {

// Total folding power B4 + B5 + B6 by initial thickness Hi (mm) and GA.
struct StudyFoldingRow {
  double hi_mm;
  std::array<double, 4> power;  // at GA 22, 29, 32, 34
};
inline constexpr std::array<double, 4> kStudyFoldingGa = {22, 29, 32, 34};
inline constexpr std::array<StudyFoldingRow, 6> kStudyFolding = {{
    {0.74, {3.76, 73.11, 325.59, 854.95}},
    {1.48, {3.76, 59.26, 177.48, 366.06}},
    {1.98, {3.76, 50.89, 125.71, 272.16}},
    {2.48, {3.76, 39.06, 94.39, 194.27}},
    {2.98, {3.76, 33.39, 73.80, 152.26}},
    {5.96, {3.76, 15.48, 19.49, 29.01}},
}};

}  // namespace foldkit

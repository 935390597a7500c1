// volume-fit's chart: volume against GA per set (points and fitted
// quadratic) with the study's volume curve, for gnuplot_chart.
#pragma once
#include <vector>

#include "measure/volume_fit.hpp"
#include "render/gnuplot_chart.hpp"

namespace foldkit {

// Per result i: a Points series "<label> (simulated)" of its samples and a
// Lines series "<label> fit: <quadratic>" at 101 GAs over its range, both of
// colour i; then "study: 0.59 GA^2 - 12.77 GA + 53.46" (colour 7) at 101 GAs
// over the union of the ranges. results must not be empty.
Chart volume_chart(const std::vector<VolumeFitResult>& results);

}  // namespace foldkit

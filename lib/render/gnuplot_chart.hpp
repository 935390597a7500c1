// A PNG chart drawn by gnuplot (an external program: Debian gnuplot-nox).
//
// The data and a script go to a private temporary folder, gnuplot renders
// there (terminal pngcairo, or png when cairo is absent), and the PNG is
// moved to its destination atomically. Nothing is left behind on failure.
#pragma once
#include <string>
#include <vector>

namespace foldkit {

struct ChartSeries {
  std::string title;         // legend entry
  std::vector<double> x, y;  // same length, finite
  enum class Style { Points, Lines } style = Style::Points;
  int colour = 0;  // index into a fixed palette; series sharing it share the colour
};

struct Chart {
  std::string title, xlabel, ylabel;
  std::vector<ChartSeries> series;
  int width = 900, height = 600;  // pixels
};

// Throws Error when gnuplot is not on PATH ("install gnuplot-nox"), when it
// fails (its stderr is quoted), or when a series is empty, has x and y of
// different lengths or a non-finite value.
void gnuplot_chart(const Chart& chart, const std::string& png_path);

// True when a gnuplot executable is on PATH.
bool gnuplot_available();

}  // namespace foldkit

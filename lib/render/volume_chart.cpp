#include "render/volume_chart.hpp"

#include <algorithm>

#include "measure/volume_fit_report.hpp"

namespace foldkit {

Chart volume_chart(const std::vector<VolumeFitResult>& results) {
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
    fit.title = r.label + " fit: " + quadratic_text(r.volume.fit.coefficients);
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
  return ch;
}

}  // namespace foldkit

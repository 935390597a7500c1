#include "spectral/spangy_report.hpp"

#include <cmath>

namespace foldkit {

nlohmann::ordered_json spangy_report(const SpangyReportInput& in) {
  using json = nlohmann::ordered_json;
  const Eigen::VectorXd& lambda = in.eigenvalues;
  const int N = static_cast<int>(lambda.size());
  const int nb = static_cast<int>(in.bands.size());
  double rest = 0;
  for (int k = 1; k < nb; ++k) rest += in.power[k];
  json j;
  j["surface"] = in.surface;
  j["vertices"] = in.vertices;
  j["area_mm2"] = in.area_mm2;
  j["GA"] = in.ga ? json(*in.ga) : json(nullptr);
  j["eigenpairs"] = N;
  if (!in.eigenpairs_rule.is_null()) j["eigenpairs_rule"] = in.eigenpairs_rule;
  j["lambda_1"] = lambda[1];
  j["lambda_max"] = lambda[N - 1];
  j["curvature"] = in.curvature;
  j["clipped_vertices"] = in.clipped_vertices;
  json ranges = json::array(), wl = json::array(), bp = json::array(), rp = json::array();
  for (int k = 0; k < nb; ++k) {
    const BandRange& b = in.bands[k];
    ranges.push_back({b[0], b[1]});
    if (k == 0 || b[1] < b[0])
      wl.push_back({nullptr, nullptr});
    else
      wl.push_back({2 * M_PI / std::sqrt(lambda[b[0]]), 2 * M_PI / std::sqrt(lambda[b[1]])});
    bp.push_back(in.power[k]);
    rp.push_back(k == 0 || !(rest > 0) ? json(nullptr) : json(in.power[k] / rest));
  }
  j["band_ranges"] = ranges;
  j["band_wavelength_mm"] = wl;
  j["band_power"] = bp;
  j["relative_power"] = rp;
  j["folding_power"] = nb >= 7 ? json(in.power[4] + in.power[5] + in.power[6]) : json(nullptr);
  json pj = json::array();
  for (int k = 1; k < nb; ++k)
    pj.push_back(
        {{"band", k}, {"positive", in.parcels[k - 1][0]}, {"negative", in.parcels[k - 1][1]}});
  j["parcels"] = pj;
  j["sum_c2"] = in.sum_c2;
  j["integral_h2"] = in.integral_h2;
  const SpangyTimings& t = in.timings;
  j["timings_s"] = {{"curvature", t.curvature},         {"assembly", t.assembly},
                    {"factorisation", t.factorisation}, {"eigen_solve", t.eigen_solve},
                    {"spectrum", t.spectrum},           {"total", t.total}};
  if (in.solver)
    j["eigen_solver"] = {{"slices", in.solver->slices},
                         {"operator_applies", in.solver->operator_applies},
                         {"restarts", in.solver->restarts}};
  // Depends on --threads (workers): like timings_s, not part of the result.
  j["memory_estimate_gib"] = in.memory_estimate_gib;
  return j;
}

}  // namespace foldkit

#include "spectral/spangy_report.hpp"

#include <cmath>
#include <cstdio>

namespace foldkit {

namespace {
// Band k's wavelength bounds [longest, shortest] (mm), empty for B0 and
// empty bands.
std::optional<std::array<double, 2>> wavelengths(const SpangyReportInput& in, int k) {
  const BandRange& b = in.bands[k];
  if (k == 0 || b[1] < b[0]) return std::nullopt;
  return std::array<double, 2>{2 * M_PI / std::sqrt(in.eigenvalues[b[0]]),
                               2 * M_PI / std::sqrt(in.eigenvalues[b[1]])};
}

// Band k's share of the power of bands 1.., empty for B0 or a zero sum.
std::optional<double> relative_power(const SpangyReportInput& in, int k) {
  double rest = 0;
  for (std::size_t i = 1; i < in.bands.size(); ++i) rest += in.power[i];
  if (k == 0 || !(rest > 0)) return std::nullopt;
  return in.power[k] / rest;
}

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

std::string band_name(int k) {
  std::string name = "B";  // not "B" + to_string: GCC 12's -Wrestrict false positive (bug 105329)
  name += std::to_string(k);
  return name;
}

std::array<double, 2> band_lambda_range(int k, double lambda_1) {
  if (k == 0) return {0.0, 0.0};
  return {lambda_1 * std::pow(4.0, k - 1), lambda_1 * std::pow(4.0, k)};
}

std::string spangy_bands_csv(const SpangyReportInput& in) {
  std::string out =
      "band,name,lambda_min,lambda_max,first,last,wavelength_max_mm,wavelength_min_mm,power,"
      "relative_power\n";
  for (int k = 0; k < static_cast<int>(in.bands.size()); ++k) {
    const auto lr = band_lambda_range(k, in.eigenvalues[1]);
    const auto wl = wavelengths(in, k);
    const auto rp = relative_power(in, k);
    out += std::to_string(k) + "," + band_name(k) + "," + g17(lr[0]) + "," + g17(lr[1]) + "," +
           std::to_string(in.bands[k][0]) + "," + std::to_string(in.bands[k][1]) + "," +
           (wl ? g17((*wl)[0]) : "") + "," + (wl ? g17((*wl)[1]) : "") + "," + g17(in.power[k]) +
           "," + (rp ? g17(*rp) : "") + "\n";
  }
  return out;
}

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
                         {"restarts", in.solver->restarts},
                         {"second_passes", in.solver->second_passes}};
  // Depends on --threads (workers): like timings_s, not part of the result.
  j["memory_estimate_gib"] = in.memory_estimate_gib;
  json bands = json::array();
  for (int k = 0; k < nb; ++k) {
    const auto lr = band_lambda_range(k, lambda[1]);
    const auto w = wavelengths(in, k);
    const auto r = relative_power(in, k);
    bands.push_back({{"name", band_name(k)},
                     {"lambda_range", {lr[0], lr[1]}},
                     {"eigenpairs", {in.bands[k][0], in.bands[k][1]}},
                     {"wavelength_mm", w ? json({(*w)[0], (*w)[1]}) : json({nullptr, nullptr})},
                     {"power", in.power[k]},
                     {"relative_power", r ? json(*r) : json(nullptr)}});
  }
  j["bands"] = bands;
  if (in.coefficients) {
    const Eigen::VectorXd& c = *in.coefficients;
    j["coefficients"] = {{"lambda", std::vector<double>(lambda.data(), lambda.data() + N)},
                         {"c", std::vector<double>(c.data(), c.data() + c.size())}};
  }
  return j;
}

}  // namespace foldkit

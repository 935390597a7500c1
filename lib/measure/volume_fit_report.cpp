#include "measure/volume_fit_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace foldkit {

namespace {
using json = nlohmann::ordered_json;

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json curve_json(const CurveFit& c, const char* unit) {
  json j;
  j["unit"] = unit;
  j["coefficients"] = c.fit.coefficients;
  j["stderr"] = c.fit.stderr_.empty() ? json(nullptr) : json(c.fit.stderr_);
  j["r2"] = number_or_null(c.fit.r2);
  j["n"] = c.fit.n;
  j["dof"] = c.fit.dof;
  json d = json::object();
  for (const CurveDeviation& v : c.deviation) {
    json e;
    e["formula"] = v.formula;
    e["max_rel"] = v.max_rel;
    e["rms_rel"] = v.rms_rel;
    e["ga_at_max"] = v.ga_at_max;
    e["data_max_rel"] = v.data_max_rel;
    d[v.reference] = e;
  }
  j["deviation"] = d;
  return j;
}

json set_json(const VolumeFitResult& r) {
  json j;
  j["label"] = r.label;
  j["bll_model"] = r.bll_model ? json(to_string(*r.bll_model)) : json(nullptr);
  j["ga_range"] = {r.ga_min, r.ga_max};
  json s = json::array();
  for (const VolumeSample& v : r.samples) {
    json e;
    e["source"] = v.source;
    e["GA"] = v.ga;
    e["volume_ml"] = v.volume_ml;
    e["bll_mm"] = v.bll_mm;
    e["bll_claimed_mm"] = number_or_null(v.bll_claimed_mm);
    s.push_back(e);
  }
  j["samples"] = s;
  j["volume_fit"] = curve_json(r.volume, "ml");
  j["bll_fit"] = curve_json(r.bll, "mm");
  j["bll_claim_max_rel"] = number_or_null(r.bll_claim_max_rel);
  return j;
}

std::vector<VolumeSample> read_surfaces(const std::vector<std::string>& files) {
  std::vector<VolumeSample> v;
  for (const std::string& f : files)
    v.push_back(volume_sample_from_surface(read_mesh(f), f == "-" ? "stdin" : f));
  return v;
}
}  // namespace

std::pair<std::string, std::string> split_csv_argument(const std::string& c) {
  const auto eq = c.find('=');
  std::string label, path = c;
  if (eq != std::string::npos) label = c.substr(0, eq), path = c.substr(eq + 1);
  if (label.empty()) label = std::filesystem::path(path).stem().string();
  return {label, path};
}

std::vector<VolumeSet> gather_volume_sets(const std::vector<std::string>& surfaces,
                                          const std::vector<std::vector<std::string>>& sets,
                                          const std::vector<std::string>& csv) {
  std::vector<VolumeSet> inputs;
  if (!surfaces.empty()) {
    VolumeSet in;
    in.samples = read_surfaces(surfaces);
    const int m = in.samples.front().bll_model;
    in.label = m == 0 ? "wang" : m == 1 ? "tallinen" : "surfaces";
    inputs.push_back(std::move(in));
  }
  for (const auto& s : sets) {
    if (s.size() < 2) throw UsageError("--set needs a label and at least one file");
    inputs.push_back({s[0], read_surfaces({s.begin() + 1, s.end()})});
  }
  for (const std::string& c : csv) {
    auto [label, path] = split_csv_argument(c);
    inputs.push_back({label, volume_samples_from_csv(read_file(path), path)});
  }
  for (std::size_t i = 0; i < inputs.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (inputs[i].label == inputs[k].label)
        throw UsageError("two input sets are labelled '" + inputs[i].label + "'");
  return inputs;
}

std::optional<BllModel> model_of_label(const std::string& label) {
  if (label == "wang") return BllModel::Wang;
  if (label == "tallinen") return BllModel::Tallinen;
  return std::nullopt;
}

std::vector<VolumeFitResult> fit_volume_sets(std::vector<VolumeSet> sets,
                                             std::optional<BllModel> fallback,
                                             const std::function<void(const std::string&)>& note) {
  std::vector<VolumeFitResult> results;
  for (VolumeSet& in : sets) {
    std::optional<BllModel> m = model_of_label(in.label);
    if (!m) m = fallback;
    results.push_back(volume_fit(in.label, std::move(in.samples), m));
    for (const std::string& n : results.back().notes) note(n);
  }
  return results;
}

std::string volume_number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string volume_percent(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g%%", 100 * v);
  return b;
}

std::string quadratic_text(const std::vector<double>& c) {
  std::string s = volume_number(c[0]) + " GA^2";
  s += (c[1] < 0 ? " - " : " + ") + volume_number(std::fabs(c[1])) + " GA";
  s += (c[2] < 0 ? " - " : " + ") + volume_number(std::fabs(c[2]));
  return s;
}

std::string volume_fit_json(const std::vector<VolumeFitResult>& results) {
  json out;
  if (results.size() == 1) {
    out = set_json(results[0]);
  } else {
    out["sets"] = json::array();
    for (const auto& r : results) out["sets"].push_back(set_json(r));
  }
  return out.dump(2) + "\n";
}

std::string volume_fit_csv(const std::vector<VolumeFitResult>& results) {
  std::ostringstream c;
  c.precision(17);
  c << "set,source,GA,volume_ml,bll_mm,volume_fit_ml,volume_study_ml,bll_fit_mm,bll_wang_mm,"
       "bll_tallinen_mm\n";
  for (const auto& r : results)
    for (const VolumeSample& s : r.samples)
      c << r.label << "," << s.source << "," << s.ga << "," << s.volume_ml << "," << s.bll_mm << ","
        << r.volume.fit(s.ga) << "," << volume_reference_ml(s.ga) << "," << r.bll.fit(s.ga) << ","
        << bll_wang_mm(s.ga) << "," << bll_tallinen_mm(s.ga) << "\n";
  return c.str();
}

std::vector<std::string> volume_fit_summary(const std::vector<VolumeFitResult>& results) {
  std::vector<std::string> lines;
  for (const auto& r : results)
    lines.push_back("set '" + r.label + "': volume = " + quadratic_text(r.volume.fit.coefficients) +
                    " ml (R^2 " + volume_number(r.volume.fit.r2) +
                    "), largest deviation from the study " +
                    volume_percent(r.volume.deviation[0].max_rel) + " at GA " +
                    volume_number(r.volume.deviation[0].ga_at_max));
  return lines;
}

std::vector<std::string> volume_fit_failures(const std::vector<VolumeFitResult>& results,
                                             double check, double check_bll) {
  std::vector<std::string> failures;
  for (const auto& r : results) {
    const CurveDeviation& d = r.volume.deviation[0];
    if (check >= 0 && d.max_rel > check)
      failures.push_back("set '" + r.label + "': volume fit deviates from the study's fit by " +
                         volume_percent(d.max_rel) + " (at GA " + volume_number(d.ga_at_max) +
                         "), tolerance " + volume_percent(check));
    if (check_bll >= 0) {
      if (std::isnan(r.bll_claim_max_rel))
        failures.push_back("set '" + r.label +
                           "': --check-bll: the set's BLL model is unknown (name the set wang "
                           "or tallinen, or pass --bll-model)");
      else if (r.bll_claim_max_rel > check_bll)
        failures.push_back("set '" + r.label + "': measured BLL differs from the claimed BLL by " +
                           volume_percent(r.bll_claim_max_rel) + ", tolerance " +
                           volume_percent(check_bll));
    }
  }
  return failures;
}

}  // namespace foldkit

#include "measure/study_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "measure/study_reference.hpp"

namespace foldkit {

namespace {
nlohmann::json read_json(const std::string& path) {
  return with_context("reading " + path, [&] {
    try {
      return nlohmann::json::parse(read_file(path));
    } catch (const nlohmann::json::exception& e) {
      throw Error(std::string("not valid JSON: ") + e.what());
    }
  });
}
double number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_number())
    throw Error(path + ": key '" + key + "' is missing or not a number");
  double v = j[key].get<double>();
  if (!std::isfinite(v)) throw Error(path + ": key '" + key + "' is not finite");
  return v;
}
void sort_rows(std::vector<StudyRow>& rows) {
  std::sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) {
    return a.hi_mm != b.hi_mm ? a.hi_mm < b.hi_mm : a.ga < b.ga;
  });
}
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
double band(const StudyRow& r, std::size_t k) {
  return k < r.band_power.size() ? r.band_power[k] : NAN;
}
}  // namespace

StudyRow read_study_row(double hi_mm, const std::string& surface, const std::string& gi_json,
                        const std::string& spangy_json) {
  StudyRow r;
  r.hi_mm = hi_mm;
  Mesh s = read_mesh(surface);
  with_context("reading " + surface, [&] {
    r.ga = s.field("GA");
    r.volume_ml = s.field("volume_ml");
    r.bll_mm = s.field("bll_mm");
  });
  nlohmann::json g = read_json(gi_json);
  r.gi = number(g, "gi", gi_json);
  r.area_mm2 = number(g, "area_mm2", gi_json);
  nlohmann::json p = read_json(spangy_json);
  if (!p.contains("band_power") || !p["band_power"].is_array())
    throw Error(spangy_json + ": key 'band_power' is missing or not a list");
  for (const auto& v : p["band_power"]) {
    if (!v.is_number()) throw Error(spangy_json + ": 'band_power' holds a non-number");
    r.band_power.push_back(v.get<double>());
  }
  if (p.contains("folding_power") && p["folding_power"].is_number())
    r.folding_power = p["folding_power"].get<double>();
  return r;
}

std::string study_csv(std::vector<StudyRow> rows) {
  sort_rows(rows);
  std::string out = "Hi_mm,GA,volume_ml,bll_mm,area_mm2,gi,B0,B1,B2,B3,B4,B5,B6,folding_power\n";
  for (const auto& r : rows) {
    // Appending piece by piece: GCC 12 warns falsely (-Wrestrict) on long
    // chains of std::string operator+ at -O3.
    out.append(fmt("%.2f", r.hi_mm));
    for (double v : {r.ga, r.volume_ml, r.bll_mm, r.area_mm2, r.gi}) {
      out.push_back(',');
      out.append(fmt("%.6g", v));
    }
    for (std::size_t k = 0; k < 7; ++k) {
      out.push_back(',');
      if (k < r.band_power.size()) out.append(fmt("%.6g", r.band_power[k]));
    }
    out.push_back(',');
    if (r.folding_power) out.append(fmt("%.6g", *r.folding_power));
    out.push_back('\n');
  }
  return out;
}

std::string study_text(std::vector<StudyRow> rows, bool markdown) {
  sort_rows(rows);
  const char* head[] = {"Hi mm", "GA", "volume ml", "BLL mm", "GI", "B4", "B5", "B6", "B4+B5+B6"};
  std::string out;
  auto cell = [&](const std::string& s, bool first) {
    if (markdown) {
      out.append(first ? "| " : " | ");
    } else {
      if (!first) out.append("  ");
      out.append(s.size() < 9 ? 9 - s.size() : 0, ' ');
    }
    out.append(s);
  };
  for (int i = 0; i < 9; ++i) cell(head[i], i == 0);
  out.append(markdown ? " |\n|" : "\n");
  if (markdown) {
    for (int i = 0; i < 9; ++i) out += "---:|";
    out += "\n";
  }
  for (const auto& r : rows) {
    cell(fmt("%.2f", r.hi_mm), true);
    cell(fmt("%.4g", r.ga), false);
    cell(fmt("%.1f", r.volume_ml), false);
    cell(fmt("%.1f", r.bll_mm), false);
    cell(fmt("%.4f", r.gi), false);
    for (std::size_t k = 4; k <= 6; ++k)
      cell(std::isnan(band(r, k)) ? "-" : fmt("%.2f", band(r, k)), false);
    cell(r.folding_power ? fmt("%.2f", *r.folding_power) : "-", false);
    out += markdown ? " |\n" : "\n";
  }
  return out;
}

std::string study_folding_markdown(const std::vector<StudyRow>& rows) {
  std::string out = "| Hi (mm) |";
  for (double ga : kStudyFoldingGa)
    out += " GW " + fmt("%.0f", ga) + " ours | GW " + fmt("%.0f", ga) + " study |";
  out += "\n|---:|";
  for (std::size_t i = 0; i < kStudyFoldingGa.size(); ++i) out += "---:|---:|";
  out += "\n";
  for (const auto& ref : kStudyFolding) {
    out += "| " + fmt("%.2f", ref.hi_mm) + " |";
    for (std::size_t i = 0; i < kStudyFoldingGa.size(); ++i) {
      std::string ours = "-";
      for (const auto& r : rows)
        if (std::fabs(r.hi_mm - ref.hi_mm) < 1e-6 && std::fabs(r.ga - kStudyFoldingGa[i]) < 1e-6 &&
            r.folding_power)
          ours = fmt("%.2f", *r.folding_power);
      out += " " + ours + " | " + fmt("%.2f", ref.power[i]) + " |";
    }
    out += "\n";
  }
  return out;
}

}  // namespace foldkit

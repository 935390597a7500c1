// volume-fit's inputs and outputs (lib/measure/volume_fit_report and
// lib/render/volume_chart): set gathering from tables, labels, text forms,
// JSON, CSV, summary and check failures, chart series. Expected values by
// hand.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "measure/volume_fit_report.hpp"
#include "render/volume_chart.hpp"

using namespace foldkit;

namespace {
struct TempDir {
  std::string path = std::filesystem::temp_directory_path() /
                     ("foldkit_volume_fit_report_" + std::to_string(getpid()));
  TempDir() { std::filesystem::create_directories(path); }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
};

// A hand-made result: volume fit v(GA) = GA (coefficients {0, 1, 0}), BLL
// fit 2 GA, one sample at GA 30.
VolumeFitResult result(const std::string& label, double max_rel, double claim) {
  VolumeFitResult r;
  r.label = label;
  r.ga_min = 24, r.ga_max = 30;
  VolumeSample s;
  s.ga = 30, s.volume_ml = 31, s.bll_mm = 59.5, s.bll_claimed_mm = NAN, s.source = "t.csv:2";
  r.samples = {s};
  r.volume.fit.coefficients = {0, 1, 0};
  r.volume.fit.degree = 2;
  r.volume.fit.r2 = 0.5;
  r.volume.fit.n = 3;
  r.bll.fit.coefficients = {0, 2, 0};
  r.bll.fit.degree = 2;
  r.volume.deviation = {{"study", "0.59 GA^2 - 12.77 GA + 53.46", max_rel, 0.01, 25.5, 0.02}};
  r.bll_claim_max_rel = claim;
  return r;
}
}  // namespace

TEST(VolumeFitReport, CsvArgumentsAndLabels) {
  EXPECT_EQ(split_csv_argument("wang=dir/a.csv"),
            std::make_pair(std::string("wang"), std::string("dir/a.csv")));
  EXPECT_EQ(split_csv_argument("dir/table.csv"),
            std::make_pair(std::string("table"), std::string("dir/table.csv")));
  // An empty label falls back to the stem; only the first '=' splits.
  EXPECT_EQ(split_csv_argument("=x/b.csv").first, "b");
  EXPECT_EQ(split_csv_argument("a=b=c.csv").second, "b=c.csv");
  EXPECT_EQ(model_of_label("wang"), BllModel::Wang);
  EXPECT_EQ(model_of_label("tallinen"), BllModel::Tallinen);
  EXPECT_FALSE(model_of_label("Wang").has_value());
}

TEST(VolumeFitReport, GatherTablesAndRefuseRepeatedLabels) {
  TempDir d;
  const std::string a = d.write("a.csv", "GA,volume_ml,bll_mm\n22,60,59\n26,90,70\n30,130,80\n");
  const std::string b = d.write("b.csv", "bll_mm,GA,volume_ml\n1,2,3\n");
  const auto sets = gather_volume_sets({}, {}, {a, "second=" + b});
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].label, "a");
  ASSERT_EQ(sets[0].samples.size(), 3u);
  EXPECT_EQ(sets[0].samples[1].volume_ml, 90);
  EXPECT_EQ(sets[1].label, "second");
  EXPECT_EQ(sets[1].samples[0].ga, 2);  // columns by name, any order
  try {
    gather_volume_sets({}, {}, {a, "a=" + b});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "two input sets are labelled 'a'");
  }
  EXPECT_THROW(gather_volume_sets({}, {{"only-a-label"}}, {}), UsageError);
}

TEST(VolumeFitReport, FitsTakeTheModelOfTheLabelOrTheFallback) {
  // Samples on v = GA^2 - 40 GA + 500 (positive at 22..30: 104, 76, 100).
  auto samples = [] {
    std::vector<VolumeSample> v;
    for (double g : {22.0, 26.0, 30.0}) {
      VolumeSample s;
      s.ga = g, s.volume_ml = g * g - 40 * g + 500, s.bll_mm = 2 * g, s.bll_claimed_mm = NAN;
      s.source = "s";
      v.push_back(s);
    }
    return v;
  };
  std::vector<std::string> notes;
  const auto r = fit_volume_sets({{"wang", samples()}, {"other", samples()}}, BllModel::Tallinen,
                                 [&](const std::string& n) { notes.push_back(n); });
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].bll_model, BllModel::Wang);
  EXPECT_EQ(r[1].bll_model, BllModel::Tallinen);
  EXPECT_NEAR(r[0].volume.fit.coefficients[0], 1, 1e-9);
  EXPECT_NEAR(r[0].volume.fit.coefficients[1], -40, 1e-7);
  EXPECT_TRUE(notes.empty());
}

TEST(VolumeFitReport, TextForms) {
  EXPECT_EQ(volume_number(0.1), "0.1");
  EXPECT_EQ(volume_number(1.0 / 3), "0.3333333333");
  EXPECT_EQ(volume_percent(0.123456), "12.35%");
  EXPECT_EQ(quadratic_text({0.59, -12.77, 53.46}), "0.59 GA^2 - 12.77 GA + 53.46");
  EXPECT_EQ(quadratic_text({-1, 2, -3}), "-1 GA^2 + 2 GA - 3");
}

TEST(VolumeFitReport, JsonOfOneAndOfSeveralSets) {
  const auto one = nlohmann::ordered_json::parse(volume_fit_json({result("a", 0.2, NAN)}));
  EXPECT_EQ(one["label"], "a");
  EXPECT_TRUE(one["bll_model"].is_null());
  EXPECT_EQ(one["ga_range"], nlohmann::ordered_json({24.0, 30.0}));
  EXPECT_TRUE(one["samples"][0]["bll_claimed_mm"].is_null());  // NaN -> null
  EXPECT_TRUE(one["bll_claim_max_rel"].is_null());
  EXPECT_TRUE(one["volume_fit"]["stderr"].is_null());  // no degrees of freedom
  EXPECT_EQ(one["volume_fit"]["unit"], "ml");
  EXPECT_EQ(one["volume_fit"]["deviation"]["study"]["max_rel"], 0.2);
  EXPECT_EQ(one["bll_fit"]["unit"], "mm");
  const auto two =
      nlohmann::ordered_json::parse(volume_fit_json({result("a", 0.2, 0), result("b", 0, 0)}));
  ASSERT_EQ(two.size(), 1u);
  EXPECT_EQ(two["sets"][1]["label"], "b");
  EXPECT_EQ(two["sets"][0]["bll_claim_max_rel"], 0);
}

TEST(VolumeFitReport, CsvRows) {
  const std::string csv = volume_fit_csv({result("a", 0.2, NAN)});
  const auto nl = csv.find('\n');
  EXPECT_EQ(csv.substr(0, nl),
            "set,source,GA,volume_ml,bll_mm,volume_fit_ml,volume_study_ml,bll_fit_mm,bll_wang_mm,"
            "bll_tallinen_mm");
  // Study at 30: (0.59 30 - 12.77) 30 + 53.46 = 201.36; fit 30; BLL fit 60.
  const std::string row = csv.substr(nl + 1);
  EXPECT_EQ(row.substr(0, row.find(",201.")), "a,t.csv:2,30,31,59.5,30");
  EXPECT_NE(row.find(",60,"), std::string::npos) << row;
}

TEST(VolumeFitReport, SummaryAndFailures) {
  const auto lines = volume_fit_summary({result("a", 0.2, NAN)});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0],
            "set 'a': volume = 0 GA^2 + 1 GA + 0 ml (R^2 0.5), largest deviation from the study "
            "20% at GA 25.5");
  const std::vector<VolumeFitResult> r = {result("a", 0.2, NAN), result("b", 0.05, 0.3)};
  EXPECT_TRUE(volume_fit_failures(r, -1, -1).empty());
  const auto f = volume_fit_failures(r, 0.1, 0.25);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0],
            "set 'a': volume fit deviates from the study's fit by 20% (at GA 25.5), tolerance 10%");
  EXPECT_EQ(f[1],
            "set 'a': --check-bll: the set's BLL model is unknown (name the set wang or tallinen, "
            "or pass --bll-model)");
  EXPECT_EQ(f[2], "set 'b': measured BLL differs from the claimed BLL by 30%, tolerance 25%");
  EXPECT_TRUE(volume_fit_failures({result("b", 0.05, 0.3)}, 0.05, 0.3).empty());  // not above
}

TEST(VolumeChart, SeriesPerSetAndTheStudy) {
  VolumeFitResult a = result("a", 0, 0), b = result("b", 0, 0);
  b.ga_min = 20, b.ga_max = 34;
  const Chart c = volume_chart({a, b});
  ASSERT_EQ(c.series.size(), 5u);
  EXPECT_EQ(c.series[0].title, "a (simulated)");
  EXPECT_EQ(c.series[0].style, ChartSeries::Style::Points);
  EXPECT_EQ(c.series[1].title, "a fit: 0 GA^2 + 1 GA + 0");
  EXPECT_EQ(c.series[1].x.size(), 101u);
  EXPECT_EQ(c.series[1].x.front(), 24);
  EXPECT_EQ(c.series[1].y.back(), 30);  // v(30) = 30
  EXPECT_EQ(c.series[3].colour, 1);
  const ChartSeries& s = c.series[4];
  EXPECT_EQ(s.colour, 7);
  EXPECT_EQ(s.x.front(), 20);  // union of the ranges
  EXPECT_EQ(s.x.back(), 34);
  // Study at 20: (11.8 - 12.77) 20 + 53.46 = 34.06.
  EXPECT_NEAR(s.y.front(), 34.06, 1e-12);
}

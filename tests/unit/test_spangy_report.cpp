// spangy_report: the JSON of a hand-made spectrum of 6 eigenpairs and of
// one with 7 bands (folding power).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "spectral/spangy_report.hpp"

using namespace foldkit;

namespace {
SpangyReportInput small() {
  SpangyReportInput in;
  in.surface = "s.vtu";
  in.vertices = 10;
  in.area_mm2 = 12.5;
  in.eigenvalues.resize(6);
  in.eigenvalues << 0, 1, 1, 4, 9, 16;  // bands B0 {0}, B1 [1, 4], B2 (4, 16]
  in.curvature = "computed";
  in.clipped_vertices = 2;
  in.bands = {{0, 0}, {1, 3}, {4, 5}};
  in.power = {4.0, 1.0, 3.0};
  in.parcels = {{1, 2}, {3, 4}};
  in.sum_c2 = 8;
  in.integral_h2 = 8.5;
  in.timings = {0.5, 0.25, 0.125, 1, 2, 4};
  in.memory_estimate_gib = 0.75;
  return in;
}
}  // namespace

TEST(SpangyReport, SmallSpectrum) {
  const nlohmann::ordered_json j = spangy_report(small());
  EXPECT_EQ(j.dump(),
            "{\"surface\":\"s.vtu\",\"vertices\":10,\"area_mm2\":12.5,\"GA\":null,"
            "\"eigenpairs\":6,\"lambda_1\":1.0,\"lambda_max\":16.0,\"curvature\":\"computed\","
            "\"clipped_vertices\":2,\"band_ranges\":[[0,0],[1,3],[4,5]],"
            "\"band_wavelength_mm\":[[null,null],[" +
                nlohmann::json(2 * M_PI).dump() + "," + nlohmann::json(M_PI).dump() + "],[" +
                nlohmann::json(2 * M_PI / 3).dump() + "," + nlohmann::json(M_PI / 2).dump() +
                "]],\"band_power\":[4.0,1.0,3.0],\"relative_power\":[null,0.25,0.75],"
                "\"folding_power\":null,\"parcels\":[{\"band\":1,\"positive\":1,\"negative\":2},"
                "{\"band\":2,\"positive\":3,\"negative\":4}],\"sum_c2\":8.0,\"integral_h2\":8.5,"
                "\"timings_s\":{\"curvature\":0.5,\"assembly\":0.25,\"factorisation\":0.125,"
                "\"eigen_solve\":1.0,\"spectrum\":2.0,\"total\":4.0},"
                "\"memory_estimate_gib\":0.75,\"bands\":["
                "{\"name\":\"B0\",\"lambda_range\":[0.0,0.0],\"eigenpairs\":[0,0],"
                "\"wavelength_mm\":[null,null],\"power\":4.0,\"relative_power\":null},"
                "{\"name\":\"B1\",\"lambda_range\":[1.0,4.0],\"eigenpairs\":[1,3],"
                "\"wavelength_mm\":[" +
                nlohmann::json(2 * M_PI).dump() + "," + nlohmann::json(M_PI).dump() +
                "],\"power\":1.0,\"relative_power\":0.25},"
                "{\"name\":\"B2\",\"lambda_range\":[4.0,16.0],\"eigenpairs\":[4,5],"
                "\"wavelength_mm\":[" +
                nlohmann::json(2 * M_PI / 3).dump() + "," + nlohmann::json(M_PI / 2).dump() +
                "],\"power\":3.0,\"relative_power\":0.75}]}");
}

TEST(SpangyReport, BandNamesAndNominalLambdaRanges) {
  EXPECT_EQ(band_name(0), "B0");
  EXPECT_EQ(band_name(6), "B6");
  EXPECT_EQ(band_lambda_range(0, 0.5), (std::array<double, 2>{0.0, 0.0}));
  EXPECT_EQ(band_lambda_range(1, 0.5), (std::array<double, 2>{0.5, 2.0}));
  EXPECT_EQ(band_lambda_range(6, 0.5), (std::array<double, 2>{512.0, 2048.0}));  // 0.5 4^5, 4^6
}

TEST(SpangyReport, CoefficientsOnlyWhenAsked) {
  SpangyReportInput in = small();
  EXPECT_FALSE(spangy_report(in).contains("coefficients"));
  in.coefficients = Eigen::VectorXd::LinSpaced(6, 0.5, 3.0);  // 0.5 1 1.5 2 2.5 3
  const nlohmann::ordered_json j = spangy_report(in);
  EXPECT_EQ(j["coefficients"].dump(),
            "{\"lambda\":[0.0,1.0,1.0,4.0,9.0,16.0],\"c\":[0.5,1.0,1.5,2.0,2.5,3.0]}");
}

TEST(SpangyReport, BandsCsv) {
  SpangyReportInput in = small();
  in.eigenvalues << 0, 1, 1, 4, 4, 16;  // B2 from index 4: wavelengths pi and pi/2
  EXPECT_EQ(spangy_bands_csv(in),
            "band,name,lambda_min,lambda_max,first,last,wavelength_max_mm,wavelength_min_mm,"
            "power,relative_power\n"
            "0,B0,0,0,0,0,,,4,\n"
            "1,B1,1,4,1,3,6.2831853071795862,3.1415926535897931,1,0.25\n"
            "2,B2,4,16,4,5,3.1415926535897931,1.5707963267948966,3,0.75\n");
}

TEST(SpangyReport, GaSolverEmptyBandAndZeroPowers) {
  SpangyReportInput in = small();
  in.ga = 30.5;
  in.bands = {{0, 0}, {1, 5}, {6, 5}};  // band 2 empty
  in.power = {4.0, 0.0, 0.0};
  EigenSolveStats st;
  st.slices = 2;
  st.operator_applies = 99;
  st.restarts = 3;
  in.solver = st;
  const nlohmann::ordered_json j = spangy_report(in);
  EXPECT_EQ(j["GA"], 30.5);
  EXPECT_EQ(j["band_wavelength_mm"][2].dump(), "[null,null]");
  EXPECT_EQ(j["relative_power"].dump(), "[null,null,null]");  // bands 1.. sum to 0
  EXPECT_EQ(j["eigen_solver"].dump(),
            "{\"slices\":2,\"operator_applies\":99,\"restarts\":3,\"second_passes\":0}");
  // eigen_solver sits between timings_s and memory_estimate_gib.
  auto it = j.find("eigen_solver");
  ASSERT_NE(it, j.end());
  EXPECT_EQ((--it).key(), "timings_s");
}

TEST(SpangyReport, FoldingPowerIsB4ToB6) {
  SpangyReportInput in = small();
  in.eigenvalues.resize(8);
  in.eigenvalues << 0, 1, 4, 16, 64, 256, 1024, 4096;
  in.bands = {{0, 0}, {1, 2}, {3, 3}, {4, 4}, {5, 5}, {6, 6}, {7, 7}};
  in.power = {1, 1, 2, 3, 4, 5, 6};
  in.parcels.assign(6, {0, 0});
  const nlohmann::ordered_json j = spangy_report(in);
  EXPECT_EQ(j["folding_power"], 4.0 + 5.0 + 6.0);
  EXPECT_EQ(j["relative_power"][4], 4.0 / 21.0);
  EXPECT_EQ(j["parcels"].size(), 6u);
}

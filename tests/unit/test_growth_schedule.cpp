// GA <-> t and BLL models against the values printed in docs/design.md section 4.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "model/growth_schedule.hpp"

using namespace foldkit;

TEST(GrowthSchedule, TimeOfGaMatchesPublishedValues) {
  EXPECT_NEAR(t_of_ga(22.0), 0.0, 1e-15);
  EXPECT_NEAR(t_of_ga(29.0), 0.328, 5e-4);
  EXPECT_NEAR(t_of_ga(32.0), 0.441, 5e-4);
  EXPECT_NEAR(t_of_ga(34.0), 0.516, 5e-4);
  EXPECT_NEAR(t_of_ga(40.0), 0.774, 5e-4);
}

TEST(GrowthSchedule, RoundTrip) {
  for (double ga = 22.0; ga <= 44.0; ga += 0.37) EXPECT_NEAR(ga_of_t(t_of_ga(ga)), ga, 1e-10);
  EXPECT_THROW(ga_of_t(-0.1), Error);
  EXPECT_THROW(ga_of_t(2.0), Error);
}

TEST(GrowthSchedule, BllModels) {
  EXPECT_NEAR(bll_wang_mm(22), 59.0, 0.05);
  EXPECT_NEAR(bll_wang_mm(34), 99.9, 0.05);
  EXPECT_NEAR(bll_wang_mm(40), 113.2, 0.05);
  EXPECT_DOUBLE_EQ(bll_tallinen_mm(22), 59.0);
  EXPECT_NEAR(bll_tallinen_mm(40), 59.0 / (1 - 0.55 * 0.774), 0.05);
  EXPECT_NEAR(volume_reference_ml(22), 58.1, 0.05);
  EXPECT_NEAR(volume_reference_ml(34), 301.0, 0.5);
  EXPECT_NEAR(volume_reference_ml(40), 487.0, 0.5);
  EXPECT_EQ(parse_bll_model("tallinen"), BllModel::Tallinen);
  EXPECT_THROW(parse_bll_model("linear"), Error);
}

// grow_report: the --report JSON of a segment from hand-set numbers.
#include <gtest/gtest.h>

#include "model/grow_report.hpp"

using namespace foldkit;

TEST(GrowReport, KeysValuesAndOrder) {
  GrowSegment g;
  g.input = "a.vtu";
  g.output = "b.vtu";
  g.ga_from = 22;
  g.ga_to = 23;
  g.step_from = 10;
  g.step_to = 110;  // 100 steps
  g.dt = 0.5;
  g.mesh_spacing = 0.25;
  g.contact_distance = 0.05;
  g.tets = 50;
  g.nodes = 20;
  g.wall_s = 2;
  g.inverted_tets = 3;
  g.stability.min_altitude_over_a = 0.4;
  g.stability.min_nodal_length_over_a = 0.2;
  g.stability.estimate = 1.5;
  g.stability.bound = 4;
  g.substeps.substepped_steps = 7;
  g.substeps.substeps = 30;
  g.substeps.deepest_level = 3;
  g.substeps.deepest_deformed_level = 1;
  g.substeps.first_step = 0;  // t = 0: GA 22
  g.substeps.last_step = -1;  // (inconsistent on purpose: none gives null)
  g.substeps.min_bound_ratio = 0.75;
  g.substeps.max_base_displacement = 0.0625;  // 0.25 a
  g.contact = {2, 9, 140, 0.5};
  nlohmann::ordered_json j = grow_report(g);
  // GA of step 0 (t = 0) is 22 up to the bisection of ga_of_t.
  EXPECT_NEAR(j["substep_GA_first"].get<double>(), 22.0, 1e-12);
  j["substep_GA_first"] = 22.0;
  EXPECT_EQ(j.dump(),
            "{\"input\":\"a.vtu\",\"output\":\"b.vtu\",\"GA_from\":22.0,\"GA_to\":23.0,"
            "\"step_from\":10,\"step_to\":110,\"steps\":100,\"dt\":0.5,\"mesh_spacing\":0.25,"
            "\"contact_distance\":0.05,"
            "\"tets\":50,\"nodes\":20,\"wall_s\":2.0,\"ns_per_tet_step\":400000.0,"
            "\"inverted_tets\":3,\"min_altitude_over_a\":0.4,\"min_nodal_length_over_a\":0.2,"
            "\"dt_scale_estimate\":1.5,\"dt_scale_bound\":4.0,\"substepped_steps\":7,"
            "\"substeps\":30,\"substep_level_max\":3,\"substep_GA_first\":22.0,"
            "\"substep_GA_last\":null,\"substep_deformed_level_max\":1,"
            "\"deformed_bound_ratio_min\":0.75,\"max_base_step_displacement_over_a\":0.25,"
            "\"contact_rebuilds\":2,\"contact_updates\":9,\"contact_reanchored_nodes\":140,"
            "\"contact_wall_s\":0.5,\"contact_share\":0.25}");
}

TEST(GrowReport, NoStepsGiveZeroNsPerTetStep) {
  EXPECT_EQ(ns_per_tet_step(1.0, 0, 50), 0.0);
  EXPECT_EQ(ns_per_tet_step(3.0, 10, 0), 0.0);
  EXPECT_EQ(ns_per_tet_step(3.0, 10, 100), 3e6);
}

// study-table's row argument (lib/measure/study_row_spec).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/study_row_spec.hpp"

using namespace foldkit;

namespace {
std::string usage_message(const std::string& spec) {
  try {
    parse_study_row_spec(spec);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no UsageError)";
}
}  // namespace

TEST(StudyRowSpec, FourFields) {
  const StudyRowSpec r = parse_study_row_spec("2.48,s.vtu,gi.json,sp.json");
  EXPECT_EQ(r.hi_mm, 2.48);
  EXPECT_EQ(r.surface, "s.vtu");
  EXPECT_EQ(r.gi_json, "gi.json");
  EXPECT_EQ(r.spangy_json, "sp.json");
  // std::stod: leading spaces and trailing text are accepted.
  EXPECT_EQ(parse_study_row_spec(" 1.5mm,a,b,c").hi_mm, 1.5);
}

TEST(StudyRowSpec, RefusedRows) {
  EXPECT_EQ(usage_message("1,a,b"), "row '1,a,b': expected HI_MM,SURFACE,GI_JSON,SPANGY_JSON");
  EXPECT_EQ(usage_message("1,a,b,c,d"),
            "row '1,a,b,c,d': expected HI_MM,SURFACE,GI_JSON,SPANGY_JSON");
  EXPECT_EQ(usage_message("thick,a,b,c"), "row 'thick,a,b,c': 'thick' is not a thickness in mm");
  // A trailing comma leaves getline no empty fifth field: four fields.
  EXPECT_EQ(parse_study_row_spec("3,a,b,c,").spangy_json, "c");
}

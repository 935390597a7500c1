// study-table's row argument HI_MM,SURFACE,GI_JSON,SPANGY_JSON.
#pragma once
#include <string>

namespace foldkit {

struct StudyRowSpec {
  double hi_mm = 0;  // initial cortical thickness, mm
  std::string surface, gi_json, spangy_json;
};

// Splits at ',' (file names cannot contain one). UsageError "row '<spec>':
// expected HI_MM,SURFACE,GI_JSON,SPANGY_JSON" unless there are exactly four
// fields, and "row '<spec>': '<f>' is not a thickness in mm" when the first
// does not start with a number (std::stod: leading spaces and trailing text
// are accepted).
StudyRowSpec parse_study_row_spec(const std::string& spec);

}  // namespace foldkit

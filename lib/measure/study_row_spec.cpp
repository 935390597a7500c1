#include "measure/study_row_spec.hpp"

#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace foldkit {

StudyRowSpec parse_study_row_spec(const std::string& spec) {
  std::vector<std::string> f;
  std::stringstream ss(spec);
  for (std::string part; std::getline(ss, part, ',');) f.push_back(part);
  if (f.size() != 4)
    throw UsageError("row '" + spec + "': expected HI_MM,SURFACE,GI_JSON,SPANGY_JSON");
  StudyRowSpec r;
  try {
    r.hi_mm = std::stod(f[0]);
  } catch (const std::exception&) {
    throw UsageError("row '" + spec + "': '" + f[0] + "' is not a thickness in mm");
  }
  r.surface = f[1], r.gi_json = f[2], r.spangy_json = f[3];
  return r;
}

}  // namespace foldkit

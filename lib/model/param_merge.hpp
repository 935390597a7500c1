// grow's model parameters for one segment (docs/design.md section 4): the
// first segment sets them from its options (defaults where not given);
// later segments keep those stored in the state, and an option that differs
// from the stored value is refused unless --override-params.
#pragma once
#include <string>
#include <vector>

#include "model/model_params.hpp"

namespace foldkit {

// Which of grow's parameter options were given on the command line.
struct ParamsGiven {
  bool thickness_initial = false, thickening = false, alpha = false, mu_grey = false,
       mu_white = false, bulk = false, density = false, damping = false, dt_scale = false,
       contact_stiffness = false, contact_distance = false, contact = false, bll_model = false;
};

struct ParamMergeInput {
  ModelParams values;            // the option values (defaults where not given), model units
  ParamsGiven given;             // which options were given
  const ModelParams* stored;     // the state's parameters, nullptr when not set yet
  bool override_params = false;  // --override-params
  std::string source;            // the state's file name, for messages
};

struct ParamMerge {
  ModelParams params;  // the parameters of the segment
  // One entry per given option that differs from the stored value, in option
  // order, e.g. "--thickness-mm 1.98 mm (state: 2.48 mm)"; empty on the first
  // segment. Non-empty only with override_params (else the merge throws).
  std::vector<std::string> changes;
};

// Throws Error (exit 1) when given options differ from the stored values and
// override_params is false ("parameters differ from those stored in ...",
// listing them); throws UsageError (exit 2) naming the option and its value
// when a merged parameter is out of range ("--mu-grey -1: must be positive
// and finite"; "--damping -1: must be >= 0" for thickening and damping).
ParamMerge merge_params(const ParamMergeInput& in);

// The changes joined with "; ", as grow prints them.
std::string join_changes(const std::vector<std::string>& changes);

}  // namespace foldkit

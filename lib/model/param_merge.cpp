#include "model/param_merge.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/format_number.hpp"
#include "model/growth_schedule.hpp"

namespace foldkit {

namespace {

std::string num(double v) {
  return format_number(v, "%.10g");
}

// One floating-point option: its name, field, given flag, the factor from
// model units to the option's units and the unit shown.
struct Item {
  const char* name;
  double ModelParams::*field;
  bool ParamsGiven::*given;
  double shown_scale;  // stored value * scale = value in option units
  const char* unit;
  bool nonnegative;  // allowed to be 0 (else it must be positive)
};

constexpr Item kItems[] = {
    {"--thickness-mm", &ModelParams::thickness_initial, &ParamsGiven::thickness_initial,
     kMmPerModelUnit, " mm", false},
    {"--thickening-mm", &ModelParams::thickening, &ParamsGiven::thickening, kMmPerModelUnit, " mm",
     true},
    {"--alpha", &ModelParams::alpha, &ParamsGiven::alpha, 1, "", false},
    {"--mu-grey", &ModelParams::mu_grey, &ParamsGiven::mu_grey, 1, "", false},
    {"--mu-white", &ModelParams::mu_white, &ParamsGiven::mu_white, 1, "", false},
    {"--bulk", &ModelParams::bulk, &ParamsGiven::bulk, 1, "", false},
    {"--density", &ModelParams::density, &ParamsGiven::density, 1, "", false},
    {"--damping", &ModelParams::damping, &ParamsGiven::damping, 1, "", true},
    {"--dt-scale", &ModelParams::dt_scale, &ParamsGiven::dt_scale, 1, "", false},
    {"--contact-stiffness", &ModelParams::contact_stiffness, &ParamsGiven::contact_stiffness, 1, "",
     false},
    {"--contact-distance-mm", &ModelParams::contact_distance, &ParamsGiven::contact_distance,
     kMmPerModelUnit, " mm", true},
};

}  // namespace

std::string join_changes(const std::vector<std::string>& changes) {
  std::string list;
  for (const auto& c : changes) list += (list.empty() ? "" : "; ") + c;
  return list;
}

ParamMerge merge_params(const ParamMergeInput& in) {
  ParamMerge r;
  if (!in.stored) {
    r.params = in.values;  // defaults or the given values
  } else {
    ModelParams& want = r.params;
    want = *in.stored;
    for (const Item& it : kItems) {
      const double value = in.values.*it.field;
      double& field = want.*it.field;
      if (!(in.given.*it.given) || field == value) continue;
      r.changes.push_back(std::string(it.name) + " " + num(value * it.shown_scale) + it.unit +
                          " (state: " + num(field * it.shown_scale) + it.unit + ")");
      field = value;
    }
    if (in.given.contact && want.contact != in.values.contact) {
      r.changes.push_back("--no-contact (state: contact on)");
      want.contact = in.values.contact;
    }
    if (in.given.bll_model && want.bll_model != in.values.bll_model) {
      r.changes.push_back("--bll-model " + to_string(in.values.bll_model) +
                          " (state: " + to_string(want.bll_model) + ")");
      want.bll_model = in.values.bll_model;
    }
    if (!r.changes.empty() && !in.override_params)
      throw Error("parameters differ from those stored in '" + in.source +
                  "' (set by its first grow segment): " + join_changes(r.changes) +
                  "; pass --override-params to change them mid-run");
  }
  for (const Item& it : kItems) {
    const double v = r.params.*it.field;
    const bool ok = it.nonnegative ? v >= 0 : v > 0 && std::isfinite(v);
    if (ok) continue;
    const bool from_state = in.stored && !(in.given.*it.given);
    throw UsageError(std::string(it.name) + " " + num(v * it.shown_scale) + ": must be " +
                     (it.nonnegative ? ">= 0" : "positive and finite") +
                     (from_state ? " (stored in '" + in.source + "')" : ""));
  }
  return r;
}

}  // namespace foldkit

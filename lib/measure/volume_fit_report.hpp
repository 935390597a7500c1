// volume-fit's inputs and outputs around lib/measure/volume_fit.hpp
// (docs/design.md sections 4 and 5): gathering labelled sets of samples from
// surfaces and CSV tables, fitting them, and the JSON, CSV, summary lines
// and check failures the tool writes.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "measure/volume_fit.hpp"

namespace foldkit {

struct VolumeSet {
  std::string label;
  std::vector<VolumeSample> samples;
};

// The sets of a run, in this order:
//  - `surfaces` (if any) as one set labelled by the first surface's BLL
//    model: "wang" (0), "tallinen" (1), else "surfaces";
//  - each of `sets` = {LABEL, FILE...} (UsageError "--set needs a label and
//    at least one file" for fewer than 2 entries);
//  - each of `csv` = "[LABEL=]PATH" (label: the text before the first '=',
//    or when empty the file name without folder and extension).
// Surfaces are read with read_mesh ("-" = stdin, source "stdin"), tables
// with read_file. UsageError "two input sets are labelled '<label>'" when
// labels repeat.
std::vector<VolumeSet> gather_volume_sets(const std::vector<std::string>& surfaces,
                                          const std::vector<std::vector<std::string>>& sets,
                                          const std::vector<std::string>& csv);

// "[LABEL=]PATH" -> {label, path}; label as gather_volume_sets chooses it.
std::pair<std::string, std::string> split_csv_argument(const std::string& arg);

// The BLL model a set's label claims: "wang", "tallinen", else none.
std::optional<BllModel> model_of_label(const std::string& label);

// volume_fit of every set, with the model its label claims or else
// `fallback`; each set's notes go to `note` as soon as it is fitted.
std::vector<VolumeFitResult> fit_volume_sets(std::vector<VolumeSet> sets,
                                             std::optional<BllModel> fallback,
                                             const std::function<void(const std::string&)>& note);

// Text forms: "%.10g", "%.4g%%" of 100 v, and "0.59 GA^2 - 12.77 GA + 53.46"
// from {0.59, -12.77, 53.46} (coefficients highest power first).
std::string volume_number(double v);
std::string volume_percent(double v);
std::string quadratic_text(const std::vector<double>& c);

// The JSON of one result ({label, bll_model, ga_range, samples, volume_fit,
// bll_fit, bll_claim_max_rel}) or of several ({sets: [...]}); non-finite
// numbers as null; 2-space indent and a trailing newline.
std::string volume_fit_json(const std::vector<VolumeFitResult>& results);

// CSV: set,source,GA,volume_ml,bll_mm,volume_fit_ml,volume_study_ml,
// bll_fit_mm,bll_wang_mm,bll_tallinen_mm, one row per sample, 17 digits.
std::string volume_fit_csv(const std::vector<VolumeFitResult>& results);

// One line per set: its volume fit, R^2 and largest deviation from the study.
std::vector<std::string> volume_fit_summary(const std::vector<VolumeFitResult>& results);

// The failed checks, in set order: volume fit deviating from the study's by
// more than `check` (max_rel; < 0 = no check); measured BLL differing from
// the claimed one by more than `check_bll`, or unknown model (< 0 = no
// check). Empty when everything passes.
std::vector<std::string> volume_fit_failures(const std::vector<VolumeFitResult>& results,
                                             double check, double check_bll);

}  // namespace foldkit

// Brain volume and BLL over gestational age: per-surface measures, quadratic
// fits and their deviation from the study's reference curves (docs/design.md
// sections 4 and 5, volume-fit).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "measure/polyfit.hpp"
#include "mesh/mesh.hpp"
#include "model/growth_schedule.hpp"

namespace foldkit {

struct VolumeSample {
  double ga = 0.0;         // weeks
  double volume_ml = 0.0;  // enclosed volume, ml (= 1000 mm^3)
  double bll_mm = 0.0;     // measured BLL: extent along the long axis, mm
  // BLL the surface claims (field data bll_mm, i.e. its BLL model at GA), mm;
  // NaN when unknown (CSV rows, foreign surfaces).
  double bll_claimed_mm = 0.0;
  int bll_model = -1;  // field data bll_model: 0 Wang, 1 Tallinen, -1 unknown
  std::string source;  // file name or "file.csv:line"
};

// Measures a surface written by surface-extract (triangles in mm, field data
// GA; bll_mm, bll_model and long_axis_* used when present). The BLL is the
// extent along long_axis_*, or along the longest principal axis of the
// vertices when the surface does not say. Throws Error (naming `source`)
// when GA is missing, the surface is not a closed triangle surface, or the
// volume is not positive.
VolumeSample volume_sample_from_surface(const Mesh& surface, const std::string& source);

// Rows of a CSV table with a header naming the columns GA, volume_ml and
// bll_mm (any order, other columns ignored; '#' lines and blank lines
// skipped). Throws Error naming the line for missing columns, unparsable or
// non-finite values.
std::vector<VolumeSample> volume_samples_from_csv(const std::string& text,
                                                  const std::string& source);

// Relative deviation |f(GA) - ref(GA)| / |ref(GA)| of a fitted curve from a
// reference over [ga_min, ga_max] (1001 evenly spaced GAs), and at the data.
struct CurveDeviation {
  std::string reference;  // "study", "wang", "tallinen"
  std::string formula;    // the reference's formula as text
  double max_rel = 0.0, rms_rel = 0.0, ga_at_max = 0.0;
  double data_max_rel = 0.0;  // largest relative deviation of the samples themselves
};

struct CurveFit {
  PolyFit fit;  // quadratic in GA, coefficients highest power first
  std::vector<CurveDeviation> deviation;
};

struct VolumeFitResult {
  std::string label;
  std::optional<BllModel> bll_model;  // the set's claimed model, when known
  std::vector<VolumeSample> samples;  // sorted by GA, duplicates removed
  double ga_min = 0.0, ga_max = 0.0;
  CurveFit volume;  // ml; deviation from the study's fit
  CurveFit bll;     // mm; deviation from the Wang and the Tallinen models
  // Largest |measured BLL - claimed BLL| / claimed over the samples (the zoom
  // check); NaN when no claim is known.
  double bll_claim_max_rel = 0.0;
  std::vector<std::string> notes;  // e.g. dropped duplicates
};

// Fits one set. `model` is the set's BLL model when the caller knows it
// (used for the claim check of samples without bll_claimed_mm). Throws
// Error for fewer than 3 distinct GAs, a GA repeated with different values,
// non-finite or non-positive values, and samples claiming different BLL
// models.
VolumeFitResult volume_fit(const std::string& label, std::vector<VolumeSample> samples,
                           std::optional<BllModel> model = std::nullopt);

}  // namespace foldkit

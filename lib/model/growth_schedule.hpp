// The study's clocks and growth curves (docs/design.md section 4).
//
// Model time t in [0, 1] and gestational age GA in weeks are related by
// Tallinen's cubic t(GA); BLL (brain longitudinal length, mm) follows either
// the Wang quadratic in GA (default) or Tallinen's 59 / (1 - 0.55 t).
// Thicknesses in mm map to model units through 59 mm, the BLL at 22 GW.
#pragma once
#include <string>

namespace foldkit {

constexpr double kGaMin = 22.0;           // weeks; t(22) = 0
constexpr double kGaMax = 44.0;           // weeks; t(GA) is monotone on [22, 44]
constexpr double kMmPerModelUnit = 59.0;  // BLL at 22 GW, mm

// t(GA) = 6.926e-5 GA^3 - 0.00665 GA^2 + 0.250 GA - 3.0189, shifted by 2.0e-5
// so that t(22) = 0 exactly.
double t_of_ga(double ga_weeks);
// Inverse of t_of_ga on [22, 44] by bisection to machine precision; throws
// Error when t is outside [t(22), t(44)].
double ga_of_t(double t);

enum class BllModel { Wang, Tallinen };
BllModel parse_bll_model(const std::string& name);  // "wang" | "tallinen"; else Error
std::string to_string(BllModel m);
// Wang: BLL = -0.067 GA^2 + 7.16 GA - 66.05 (mm).
double bll_wang_mm(double ga_weeks);
// Tallinen: BLL = 59 / (1 - 0.55 t(GA)) (mm).
double bll_tallinen_mm(double ga_weeks);
double bll_mm(BllModel m, double ga_weeks);

// The study's fit of simulated brain volume: 0.59 GA^2 - 12.77 GA + 53.46 (ml).
double volume_reference_ml(double ga_weeks);

inline double mm_to_model(double mm) {
  return mm / kMmPerModelUnit;
}
inline double model_to_mm(double u) {
  return u * kMmPerModelUnit;
}

}  // namespace foldkit

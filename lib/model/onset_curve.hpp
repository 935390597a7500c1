// The onset strain of a film on a substrate as a function of the wrinkle
// wavelength, fitted with the shape of thin-film theory (docs/design.md
// section 6.4): bending of the film costs (k h)^2 / 12 and the substrate
// Ebar_s / (2 Ebar_f k h), k = 2 pi / lambda, so
//   eps(lambda) = a / lambda^2 + b lambda,   a, b > 0,
// is linear in (a, b): least squares over the scanned wavelengths, minimum
// at lambda* = (2 a / b)^(1/3), eps* = 3 a / lambda*^2. A fit of the
// theory's shape finds the minimum of a curve that is flat there, where a
// parabola through three points is at the mercy of 0.5% noise.
#pragma once
#include <vector>

namespace foldkit {

struct OnsetCurveFit {
  double a = 0, b = 0;          // coefficients, strain * length^2 and strain / length
  double wavelength = 0;        // lambda*, the units of the input wavelengths
  double onset = 0;             // eps*, the fitted curve's minimum
  double rms_residual = 0;      // of the fitted strains, strain units (0 for two points)
  bool minimum_inside = false;  // lambda* within [min, max] of the scanned wavelengths
};

// lambda[i], eps[i]: at least two wavelengths (> 0, distinct) and their onset
// strains. Throws Error when the fit is not a curve with a minimum (a <= 0 or
// b <= 0) or the input is too short or not positive.
OnsetCurveFit fit_onset_curve(const std::vector<double>& lambda, const std::vector<double>& eps);

// The lowest scanned point, refined to the vertex of the parabola through it
// and its two neighbours when it has both and the parabola opens upwards
// (the scan's summary before the fit existed; kept for comparison).
struct ScanMinimum {
  double wavelength = 0, onset = 0;
  bool interior = false;  // the lowest point has a neighbour on each side
};
// lambda, eps: the scan in its order (at least one point, same length).
ScanMinimum scan_minimum(const std::vector<double>& lambda, const std::vector<double>& eps);

}  // namespace foldkit

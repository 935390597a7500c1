// Least-squares fit of eps = a / lambda^2 + b lambda (onset_curve.hpp).
#include "model/onset_curve.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/format_number.hpp"

namespace foldkit {

OnsetCurveFit fit_onset_curve(const std::vector<double>& lambda, const std::vector<double>& eps) {
  if (lambda.size() != eps.size() || lambda.size() < 2)
    throw Error("onset curve: need at least two wavelengths with one onset strain each");
  for (std::size_t i = 0; i < lambda.size(); ++i)
    if (!(lambda[i] > 0) || !std::isfinite(lambda[i]) || !std::isfinite(eps[i]))
      throw Error("onset curve: wavelength " + format_number(lambda[i]) + " or its strain " +
                  format_number(eps[i]) + " is not a positive finite number");
  // Normal equations of the 2-column system [1/l^2, l] (a, b) = eps.
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    const double u = 1 / (lambda[i] * lambda[i]), v = lambda[i];
    s11 += u * u;
    s12 += u * v;
    s22 += v * v;
    r1 += u * eps[i];
    r2 += v * eps[i];
  }
  const double det = s11 * s22 - s12 * s12;
  if (!(std::abs(det) > 1e-14 * s11 * s22))
    throw Error("onset curve: the wavelengths do not determine the fit (all equal?)");
  OnsetCurveFit f;
  f.a = (r1 * s22 - r2 * s12) / det;
  f.b = (s11 * r2 - s12 * r1) / det;
  if (!(f.a > 0 && f.b > 0))
    throw Error("onset curve: fit a / lambda^2 + b lambda has no minimum (a = " +
                format_number(f.a, "%.4g") + ", b = " + format_number(f.b, "%.4g") +
                "): the scan does not bracket a bending and a substrate branch");
  f.wavelength = std::cbrt(2 * f.a / f.b);
  f.onset = 3 * f.a / (f.wavelength * f.wavelength);
  double ss = 0;
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    const double d = f.a / (lambda[i] * lambda[i]) + f.b * lambda[i] - eps[i];
    ss += d * d;
  }
  f.rms_residual = std::sqrt(ss / static_cast<double>(lambda.size()));
  const auto [lo, hi] = std::minmax_element(lambda.begin(), lambda.end());
  f.minimum_inside = f.wavelength >= *lo && f.wavelength <= *hi;
  return f;
}

ScanMinimum scan_minimum(const std::vector<double>& lam, const std::vector<double>& eps) {
  if (lam.empty() || lam.size() != eps.size())
    throw Error("scan minimum: " + std::to_string(lam.size()) + " wavelengths and " +
                std::to_string(eps.size()) + " onset strains");
  std::size_t k = 0;
  for (std::size_t i = 1; i < eps.size(); ++i)
    if (eps[i] < eps[k]) k = i;
  ScanMinimum m{lam[k], eps[k], k > 0 && k + 1 < eps.size()};
  if (m.interior) {
    const double x0 = lam[k - 1], x1 = lam[k], x2 = lam[k + 1];
    const double y0 = eps[k - 1], y1 = eps[k], y2 = eps[k + 1];
    const double d0 = (y1 - y0) / (x1 - x0), d1 = (y2 - y1) / (x2 - x1);
    const double a2 = (d1 - d0) / (x2 - x0);
    if (a2 > 0) {
      m.wavelength = 0.5 * (x0 + x1) - d0 / (2 * a2);
      m.onset = y1 + d0 * (m.wavelength - x1) + a2 * (m.wavelength - x0) * (m.wavelength - x1);
    }
  }
  return m;
}

}  // namespace foldkit

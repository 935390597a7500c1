// Least-squares polynomial fit y ~ c_d x^d + ... + c_1 x + c_0 (GSL
// gsl_multifit_linear, SVD based), with the textbook standard errors.
#pragma once
#include <vector>

namespace foldkit {

struct PolyFit {
  int degree = 0;
  // degree + 1 coefficients, highest power first (as the study writes its
  // formulas: 0.59 GA^2 - 12.77 GA + 53.46 is {0.59, -12.77, 53.46}).
  std::vector<double> coefficients;
  // Standard errors of the coefficients, same order: sqrt of the diagonal of
  // s^2 (X^T X)^-1 with s^2 = SS_res / (n - degree - 1). Empty when n equals
  // degree + 1 (no degree of freedom left: the fit interpolates).
  std::vector<double> stderr_;
  double r2 = 0.0;  // 1 - SS_res / SS_tot; NaN when SS_tot = 0 (constant y)
  double ss_res = 0.0;
  long long n = 0, dof = 0;

  double operator()(double x) const;  // Horner evaluation
};

// x, y: n samples each, finite. Throws Error when the sizes differ, n <
// degree + 1, a value is not finite, or the x values have fewer than
// degree + 1 distinct entries (the design matrix would be rank deficient).
PolyFit polyfit(const std::vector<double>& x, const std::vector<double>& y, int degree);

}  // namespace foldkit

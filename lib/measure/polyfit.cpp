#include "measure/polyfit.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/error.hpp"

namespace foldkit {

double PolyFit::operator()(double x) const {
  double s = 0.0;
  for (double c : coefficients) s = s * x + c;
  return s;
}

PolyFit polyfit(const std::vector<double>& x, const std::vector<double>& y, int degree) {
  if (degree < 0) throw Error("polynomial degree must be >= 0");
  if (x.size() != y.size())
    throw Error("polyfit: " + std::to_string(x.size()) + " x values but " +
                std::to_string(y.size()) + " y values");
  const std::size_t n = x.size(), p = static_cast<std::size_t>(degree) + 1;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw Error("polyfit: sample " + std::to_string(i) + " is not finite");
  std::vector<double> distinct = x;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < p)
    throw Error("a degree-" + std::to_string(degree) + " fit needs at least " + std::to_string(p) +
                " distinct x values, got " + std::to_string(distinct.size()));

  auto mat = std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)>(gsl_matrix_alloc(n, p),
                                                                     gsl_matrix_free);
  auto cov = std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)>(gsl_matrix_alloc(p, p),
                                                                     gsl_matrix_free);
  auto yv =
      std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)>(gsl_vector_alloc(n), gsl_vector_free);
  auto cv =
      std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)>(gsl_vector_alloc(p), gsl_vector_free);
  auto work = std::unique_ptr<gsl_multifit_linear_workspace, decltype(&gsl_multifit_linear_free)>(
      gsl_multifit_linear_alloc(n, p), gsl_multifit_linear_free);
  for (std::size_t i = 0; i < n; ++i) {
    double pw = 1.0;
    for (std::size_t j = 0; j < p; ++j) {
      gsl_matrix_set(mat.get(), i, j, pw);  // column j holds x^j
      pw *= x[i];
    }
    gsl_vector_set(yv.get(), i, y[i]);
  }
  double chisq = 0.0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int rc = gsl_multifit_linear(mat.get(), yv.get(), cv.get(), cov.get(), &chisq, work.get());
  gsl_set_error_handler(old);
  if (rc != GSL_SUCCESS)
    throw Error(std::string("gsl_multifit_linear failed: ") + gsl_strerror(rc));

  PolyFit f;
  f.degree = degree;
  f.n = static_cast<long long>(n);
  f.dof = static_cast<long long>(n - p);
  f.coefficients.resize(p);
  for (std::size_t j = 0; j < p; ++j) f.coefficients[p - 1 - j] = gsl_vector_get(cv.get(), j);
  // SS_res from our own residuals (GSL's chisq agrees, but this keeps the
  // R^2 numerator and denominator computed the same way).
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  double ss_tot = 0.0;
  f.ss_res = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - f(x[i]);
    f.ss_res += r * r;
    ss_tot += (y[i] - mean) * (y[i] - mean);
  }
  f.r2 = ss_tot > 0 ? 1.0 - f.ss_res / ss_tot : std::numeric_limits<double>::quiet_NaN();
  if (f.dof > 0) {
    // GSL's cov is s^2 (X^T X)^-1 with s^2 = chisq / (n - p).
    f.stderr_.resize(p);
    for (std::size_t j = 0; j < p; ++j)
      f.stderr_[p - 1 - j] = std::sqrt(std::max(0.0, gsl_matrix_get(cov.get(), j, j)));
  }
  for (double c : f.coefficients)
    if (!std::isfinite(c)) throw Error("polyfit: a fitted coefficient is not finite");
  return f;
}

}  // namespace foldkit

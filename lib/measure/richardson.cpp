// Observed order, Richardson extrapolation and GCI (richardson.hpp).
#include "measure/richardson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/format_number.hpp"

namespace foldkit {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_point(const LadderPoint& p, const char* which) {
  if (!std::isfinite(p.h) || p.h <= 0)
    throw Error(std::string("richardson: ") + which + " mesh size " + format_number(p.h) +
                " is not a positive number");
  if (!std::isfinite(p.value))
    throw Error(std::string("richardson: ") + which + " value is not finite");
}
}  // namespace

RichardsonTriple richardson_triple(LadderPoint fine, LadderPoint mid, LadderPoint coarse,
                                   double safety) {
  check_point(fine, "finest");
  check_point(mid, "middle");
  check_point(coarse, "coarsest");
  if (!(fine.h < mid.h && mid.h < coarse.h))
    throw Error("richardson: mesh sizes must increase from the finest to the coarsest, got " +
                format_number(fine.h) + ", " + format_number(mid.h) + ", " +
                format_number(coarse.h));
  RichardsonTriple t;
  t.fine = fine;
  t.mid = mid;
  t.coarse = coarse;
  t.r21 = mid.h / fine.h;
  t.r32 = coarse.h / mid.h;
  const double e21 = mid.value - fine.value, e32 = coarse.value - mid.value;
  t.rel_change = e21 == 0          ? 0.0
                 : fine.value == 0 ? std::numeric_limits<double>::infinity()
                                   : std::abs(e21 / fine.value);
  t.order = t.extrapolated = t.rel_error_extrapolated = t.gci_fine = kNaN;
  if (e21 == 0 && e32 == 0) {
    t.status = "exact";
    t.extrapolated = fine.value;
    t.rel_error_extrapolated = t.gci_fine = 0;
    return t;
  }
  if (e21 == 0 || e32 == 0) {
    t.status = "undetermined";
    return t;
  }
  const double s = (e32 / e21) > 0 ? 1.0 : -1.0;
  const double lr = std::log(std::abs(e32 / e21)), l21 = std::log(t.r21);
  // Fixed point of p = (ln|e32/e21| + q(p)) / ln r21. q = 0 for equal ratios.
  double p = lr / l21;
  bool ok = true;
  for (t.iterations = 1; t.iterations <= 200; ++t.iterations) {
    const double a = std::pow(t.r21, p) - s, b = std::pow(t.r32, p) - s;
    if (!(a > 0 && b > 0)) {  // r^p < 1 with s = 1: p < 0, the changes grow
      ok = false;
      break;
    }
    const double next = (lr + std::log(a / b)) / l21;
    if (!std::isfinite(next)) {
      ok = false;
      break;
    }
    const bool done = std::abs(next - p) <= 1e-12 * std::max(1.0, std::abs(p));
    p = next;
    if (done) break;
  }
  if (!ok || p <= 0 || t.iterations > 200) {
    t.status = "diverging";
    return t;
  }
  t.status = s > 0 ? "converging" : "oscillating";
  t.order = p;
  const double rp = std::pow(t.r21, p);
  t.extrapolated = (rp * fine.value - mid.value) / (rp - 1);
  t.rel_error_extrapolated =
      t.extrapolated == 0 ? kNaN : std::abs((t.extrapolated - fine.value) / t.extrapolated);
  t.gci_fine = safety * t.rel_change / (rp - 1);
  return t;
}

std::vector<RichardsonTriple> richardson_ladder(std::vector<LadderPoint> points, double safety) {
  if (points.size() < 3)
    throw Error("richardson: need at least 3 meshes, got " + std::to_string(points.size()));
  std::sort(points.begin(), points.end(),
            [](const LadderPoint& a, const LadderPoint& b) { return a.h > b.h; });
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].h == points[i - 1].h)
      throw Error("richardson: two meshes of the same size " + format_number(points[i].h));
  std::vector<RichardsonTriple> out;
  for (std::size_t i = 2; i < points.size(); ++i)
    out.push_back(richardson_triple(points[i], points[i - 1], points[i - 2], safety));
  return out;
}

}  // namespace foldkit

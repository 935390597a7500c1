#include "spectral/pinch_check.hpp"

#include "core/format_number.hpp"

#include <cmath>
#include <cstdio>

namespace foldkit {

namespace {
std::string g3(double v) {
  return format_number(v, "%.3g");
}
}  // namespace

PinchVerdict pinch_check(double lambda1, double lambda2, double area) {
  PinchVerdict v;
  v.ratio = lambda1 * area / (8 * M_PI);
  v.gap = lambda2 / lambda1;
  v.measures = "lambda_1 area / (8 pi) = " + g3(v.ratio) + ", lambda_2 / lambda_1 = " + g3(v.gap);
  v.pinched = v.ratio < kPinchRatioAlone || (v.ratio < kPinchRatio && v.gap > kPinchGap);
  if (v.pinched)
    v.message =
        "the surface is pinched (nearly disconnected, e.g. lobes joined by a thin neck): "
        "lambda_1 area / (8 pi) = " +
        g3(v.ratio) +
        " (1 for a sphere, at most 1 for any closed surface of genus 0, 0.56-0.89 on brain "
        "surfaces) and lambda_2 / lambda_1 = " +
        g3(v.gap) +
        " (at most 2.2 on brain surfaces): lambda_1 is the neck mode, and the bands, which "
        "start at lambda_1 (B1 = [l1, 4 l1], ...), hold other wavelengths than on an unpinched "
        "surface of this size";
  return v;
}

}  // namespace foldkit

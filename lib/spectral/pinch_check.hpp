// spangy's pinch rule (issue 7): a surface made of nearly disconnected lobes
// has a neck mode as its first eigenfunction, and its bands, which start at
// lambda_1, then mean other wavelengths (docs/design.md section 5).
//
// lambda_1 A / (8 pi) is at most 1 on every closed genus-0 surface, with
// equality for the round sphere only (Hersch 1970); measured on brain
// surfaces: 0.56-0.58 for the adult cortices lh.gii and slam_example_mesh,
// 0.65-0.89 for fetal brains and hemispheres (22 GW default brain,
// BrainGrowth meshes). A thin neck between two lobes gives a first
// eigenfunction that is +-1 on the lobes and changes sign in the neck:
// lambda_1 falls with the neck's conductance (0.17 for a neck of 0.2 lobe
// radii, 0.07 for 0.05) while lambda_2 stays a lobe mode, so
// lambda_2 / lambda_1 is large (11 and 28; at most 2.2 on the brains, 1 on a
// sphere). An elongated convex shape also has a small ratio (0.34 for a
// spheroid of aspect 4, 0.17 for 8) but its low modes are string modes with
// lambda_2 / lambda_1 < 4, and its bands are what the shape has. Pinched:
// the ratio below kPinchRatio with the first mode isolated (lambda_2 >
// kPinchGap lambda_1: band B1 = [l1, 4 l1] then holds the neck mode alone),
// or the ratio below kPinchRatioAlone whatever the gap (a chain of lobes has
// several neck modes; such a needle-thin shape is no cortex either).
#pragma once
#include <string>

namespace foldkit {

constexpr double kPinchRatio = 0.25, kPinchGap = 5.0, kPinchRatioAlone = 0.05;

struct PinchVerdict {
  double ratio = 0;  // lambda_1 A / (8 pi), 1 for a sphere
  double gap = 0;    // lambda_2 / lambda_1
  bool pinched = false;
  // "lambda_1 area / (8 pi) = 0.98, lambda_2 / lambda_1 = 1" (%.3g values)
  std::string measures;
  // When pinched: why the surface is refused, starting "the surface is
  // pinched (...)", for a message "<surface>: <message>"; else empty.
  std::string message;
};

// lambda1, lambda2: the first two nonzero eigenvalues (1/mm^2) of the
// Laplace-Beltrami operator of a closed surface of area `area` (mm^2).
PinchVerdict pinch_check(double lambda1, double lambda2, double area);

}  // namespace foldkit

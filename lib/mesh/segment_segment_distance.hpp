// Closest points of two segments (Ericson, Real-Time Collision Detection,
// section 5.1.9), for the edge-edge pairs of self-contact (docs/design.md
// section 4.7). Header-only because the contact loop calls it millions of
// times.
#pragma once
#include <Eigen/Core>
#include <algorithm>

namespace foldkit {

struct SegmentClosest {
  // Parameters of the closest points: p1 = (1 - s) a + s b on the first
  // segment, p2 = (1 - t) c + t d on the second, s and t in [0, 1].
  double s, t;
  Eigen::Vector3d p1, p2;
  double distance;  // |p1 - p2|, same units as the input
};

// Segments [a, b] and [c, d]. Degenerate segments (a == b or c == d) are
// points; parallel segments get s from the first segment's start (any pair of
// closest points is then valid, and this one is deterministic). Finite input
// gives a finite result.
inline SegmentClosest segment_segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                               const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d d1 = b - a, d2 = d - c, r = a - c;
  const double aa = d1.squaredNorm(), ee = d2.squaredNorm(), f = d2.dot(r);
  auto clamp01 = [](double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); };
  double s = 0.0, t = 0.0;
  if (!(aa > 0.0) && !(ee > 0.0)) {
    s = t = 0.0;
  } else if (!(aa > 0.0)) {
    t = clamp01(f / ee);
  } else {
    const double cc = d1.dot(r);
    if (!(ee > 0.0)) {
      s = clamp01(-cc / aa);
    } else {
      const double bb = d1.dot(d2), denom = aa * ee - bb * bb;
      // denom = |d1 x d2|^2 >= 0; relative test so that scale does not matter.
      s = denom > 1e-12 * aa * ee ? clamp01((bb * f - cc * ee) / denom) : 0.0;
      t = (bb * s + f) / ee;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-cc / aa);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((bb - cc) / aa);
      }
    }
  }
  SegmentClosest out;
  out.s = s;
  out.t = t;
  out.p1 = a + s * d1;
  out.p2 = c + t * d2;
  out.distance = (out.p1 - out.p2).norm();
  return out;
}

}  // namespace foldkit

// Closest point of a triangle to a point (Ericson, Real-Time Collision
// Detection, section 5.1.5: Voronoi regions of vertices, edges and face,
// tested in that order, no square roots, no division except in the final
// region). Header-only because the contact loop calls it millions of times.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace foldkit {

struct ClosestPoint {
  Eigen::Vector3d point;  // closest point of the triangle, same units as the input
  double u, v, w;         // barycentric weights: point = u a + v b + w c, all >= 0, sum 1
  double distance;        // |p - point|
};

namespace detail {
// Closest point of segment [a, b] to p, as the weight t of b.
inline double segment_weight(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return 0.0;
  const double t = (p - a).dot(ab) / len2;
  return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}
}  // namespace detail

// p: query point; a, b, c: triangle vertices. Degenerate (zero-area)
// triangles fall back to the nearest of their three edges, so the result is
// always finite for finite input.
inline ClosestPoint point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  auto done = [&](double u, double v, double w) {
    ClosestPoint r;
    r.point = u * a + v * b + w * c;
    r.u = u;
    r.v = v;
    r.w = w;
    r.distance = (p - r.point).norm();
    return r;
  };
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return done(1, 0, 0);  // vertex a

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return done(0, 1, 0);  // vertex b

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) {  // edge ab
    const double t = d1 / (d1 - d3);
    return done(1 - t, t, 0);
  }

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return done(0, 0, 1);  // vertex c

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) {  // edge ac
    const double t = d2 / (d2 - d6);
    return done(1 - t, 0, t);
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0) {  // bc
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return done(0, 1 - t, t);
  }

  const double denom = va + vb + vc;  // = |ab x ac|^2 for a proper triangle
  const double area2 = ab.cross(ac).squaredNorm();
  if (area2 > 0.0 && denom > 1e-12 * area2 && std::isfinite(denom)) {  // face interior
    const double v = vb / denom, w = vc / denom;
    return done(1 - v - w, v, w);
  }

  // Zero-area triangle (or rounding left no region): nearest of the three edges.
  const double tab = detail::segment_weight(p, a, b), tac = detail::segment_weight(p, a, c),
               tbc = detail::segment_weight(p, b, c);
  ClosestPoint best = done(1 - tab, tab, 0);
  ClosestPoint e2 = done(1 - tac, 0, tac);
  if (e2.distance < best.distance) best = e2;
  ClosestPoint e3 = done(0, 1 - tbc, tbc);
  if (e3.distance < best.distance) best = e3;
  return best;
}

}  // namespace foldkit

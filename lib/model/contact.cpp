#include "model/contact.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "mesh/boundary.hpp"
#include "mesh/edge_topology.hpp"
#include "mesh/point_triangle_distance.hpp"
#include "mesh/spatial_hash.hpp"

namespace foldkit {

namespace {

// Below this many items a parallel region costs more than it saves.
constexpr std::ptrdiff_t kMinParallel = 512;

Eigen::Vector3d row3(const Points& x, int i) {
  return x.row(i).transpose();
}

struct PairForce {
  Eigen::Vector3d f;  // force on the node; the triangle gets -f split by u, v, w
  double u, v, w;
  bool active;
};

struct EdgePairForce {
  Eigen::Vector3d f;  // force on the first edge, split (1 - s, s); the second gets -f by (1 - t, t)
  double s, t;
  bool active;
};

}  // namespace

Contact::Contact(const Tris& surface_faces, Eigen::Index num_points, double a, double bulk,
                 int hemispheres, int midplane_axis, double midplane_offset,
                 const Points& X_reference, double stiffness_factor)
    : faces_(surface_faces),
      num_points_(num_points),
      a_(a),
      bulk_(bulk),
      hs_(0.6 * a),
      hc_(0.2 * a),
      kc_(stiffness_factor * bulk),
      hemispheres_(hemispheres),
      axis_(midplane_axis),
      offset_(midplane_offset) {
  if (X_reference.rows() == num_points) reference_ = X_reference;
  if (!(stiffness_factor > 0.0) || !std::isfinite(stiffness_factor))
    throw Error("contact: stiffness factor kc/K = " + std::to_string(stiffness_factor) +
                " is not positive");
  if (!(a > 0.0) || !std::isfinite(a))
    throw Error("contact: mesh spacing a = " + std::to_string(a) + " is not positive");
  if (!(bulk > 0.0) || !std::isfinite(bulk))
    throw Error("contact: bulk modulus K = " + std::to_string(bulk) + " is not positive");
  if (hemispheres != 1 && hemispheres != 2)
    throw Error("contact: hemispheres = " + std::to_string(hemispheres) + ", expected 1 or 2");
  if (num_points < 0) throw Error("contact: negative point count");
  for (Eigen::Index t = 0; t < faces_.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      if (faces_(t, k) < 0 || faces_(t, k) >= num_points)
        throw Error("contact: surface face " + std::to_string(t) + " has vertex index " +
                    std::to_string(faces_(t, k)) + ", expected 0.." +
                    std::to_string(num_points - 1));
  surface_nodes_ = face_vertices(faces_);
  edges_ = edge_topology(faces_).edges;
  side_.assign(surface_nodes_.size(), 0);
  if (hemispheres == 2) {
    if (midplane_axis < 0 || midplane_axis > 2)
      throw Error("contact: midplane_axis = " + std::to_string(midplane_axis) +
                  ", expected 0, 1 or 2");
    if (!std::isfinite(midplane_offset)) throw Error("contact: midplane_offset is not finite");
    if (X_reference.rows() != num_points)
      throw Error("contact: reference positions have " + std::to_string(X_reference.rows()) +
                  " rows, expected " + std::to_string(num_points));
    for (std::size_t i = 0; i < surface_nodes_.size(); ++i) {
      const double s = X_reference(surface_nodes_[i], axis_) - offset_;
      side_[i] = s < -0.5 * a_ ? -1 : (s > 0.5 * a_ ? 1 : 0);
    }
  }
}

void Contact::check_rows(const Points& m, const char* what) const {
  if (m.rows() != num_points_)
    throw Error(std::string("contact: ") + what + " has " + std::to_string(m.rows()) +
                " rows, expected " + std::to_string(num_points_));
}

bool Contact::needs_rebuild(const Points& x) const {
  if (anchor_.rows() == 0) return true;
  check_rows(x, "positions");
  const double lim2 = rebuild_distance() * rebuild_distance();
  for (int n : surface_nodes_)
    if ((x.row(n) - anchor_.row(n)).squaredNorm() > lim2) return true;
  return false;
}

void Contact::rebuild(const Points& anchor) {
  check_rows(anchor, "anchor positions");
  for (int n : surface_nodes_)
    if (!anchor.row(n).allFinite())
      throw Error("contact: non-finite position at surface node " + std::to_string(n));

  const Eigen::Index nf = faces_.rows();
  Points lo(nf, 3), hi(nf, 3);
  double extent_sum = 0.0;
  for (Eigen::Index t = 0; t < nf; ++t) {
    const auto p0 = anchor.row(faces_(t, 0)), p1 = anchor.row(faces_(t, 1)),
               p2 = anchor.row(faces_(t, 2));
    lo.row(t) = p0.cwiseMin(p1).cwiseMin(p2);
    hi.row(t) = p0.cwiseMax(p1).cwiseMax(p2);
    extent_sum += (hi.row(t) - lo.row(t)).maxCoeff();
  }
  const double cell = std::max(3.0 * hs_, nf > 0 ? extent_sum / static_cast<double>(nf) : 0.0);
  const SpatialHash grid(lo, hi, cell);

  const std::ptrdiff_t ns = static_cast<std::ptrdiff_t>(surface_nodes_.size());
  std::vector<std::vector<int>> lists(surface_nodes_.size());
  const double hs = hs_;
#pragma omp parallel for schedule(dynamic, 64) if (ns > kMinParallel)
  for (std::ptrdiff_t i = 0; i < ns; ++i) {
    const int node = surface_nodes_[static_cast<std::size_t>(i)];
    const Eigen::RowVector3d p = anchor.row(node);
    const Eigen::Vector3d pv = p.transpose();
    std::vector<int>& out = lists[static_cast<std::size_t>(i)];
    grid.query(p.array() - hs, p.array() + hs, [&](int t) {
      if (faces_(t, 0) == node || faces_(t, 1) == node || faces_(t, 2) == node) return;
      // Cheap box test before the exact distance.
      if (((p - hi.row(t)).array() > hs).any() || ((lo.row(t) - p).array() > hs).any()) return;
      const ClosestPoint c = point_triangle_distance(
          pv, row3(anchor, faces_(t, 0)), row3(anchor, faces_(t, 1)), row3(anchor, faces_(t, 2)));
      if (c.distance < hs) out.push_back(t);
    });
    std::sort(out.begin(), out.end());
  }

  std::size_t total = 0;
  for (const auto& l : lists) total += l.size();
  pair_node_.clear();
  pair_tri_.clear();
  pair_node_.reserve(total);
  pair_tri_.reserve(total);
  for (std::size_t i = 0; i < lists.size(); ++i)
    for (int t : lists[i]) {
      pair_node_.push_back(surface_nodes_[i]);
      pair_tri_.push_back(t);
    }
  // Rest gap of every pair, from the reference positions (the stress-free
  // state): a function of the pair alone, so a rebuild at a stored anchor
  // reproduces it and no state is needed beyond X.
  rest_gap_.assign(pair_node_.size(), hc_);
  if (reference_.rows() == num_points_) {
    const std::ptrdiff_t np = static_cast<std::ptrdiff_t>(pair_node_.size());
#pragma omp parallel for schedule(static) if (np > kMinParallel)
    for (std::ptrdiff_t q = 0; q < np; ++q) {
      const std::size_t k = static_cast<std::size_t>(q);
      const int t = pair_tri_[k];
      const Eigen::Vector3d p = row3(reference_, pair_node_[k]), a = row3(reference_, faces_(t, 0)),
                            b = row3(reference_, faces_(t, 1)), c = row3(reference_, faces_(t, 2));
      const ClosestPoint cp = point_triangle_distance(p, a, b, c);
      // Touching at rest: resist only further approach.
      if (cp.distance < hc_) rest_gap_[k] = cp.distance;
    }
  }
  rebuild_edge_pairs(anchor);
  anchor_ = anchor;
}

void Contact::rebuild_edge_pairs(const Points& anchor) {
  // Same skin argument as the node-triangle lists: every point of an edge is
  // a convex combination of its two vertices, so while no surface node has
  // moved more than 0.5 (hs - hc) a pair's distance has changed by at most
  // hs - hc, and every edge pair now closer than hc is in the list.
  const Eigen::Index ne = edges_.rows();
  Points lo(ne, 3), hi(ne, 3);
  double extent_sum = 0.0;
  for (Eigen::Index e = 0; e < ne; ++e) {
    const auto p0 = anchor.row(edges_(e, 0)), p1 = anchor.row(edges_(e, 1));
    lo.row(e) = p0.cwiseMin(p1);
    hi.row(e) = p0.cwiseMax(p1);
    extent_sum += (hi.row(e) - lo.row(e)).maxCoeff();
  }
  const double cell = std::max(3.0 * hs_, ne > 0 ? extent_sum / static_cast<double>(ne) : 0.0);
  const SpatialHash grid(lo, hi, cell);
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(ne));
  const double hs = hs_;
  const bool has_reference = reference_.rows() == num_points_;
  const std::ptrdiff_t nep = static_cast<std::ptrdiff_t>(ne);
#pragma omp parallel for schedule(dynamic, 64) if (nep > kMinParallel)
  for (std::ptrdiff_t i = 0; i < nep; ++i) {
    const int a0 = edges_(i, 0), a1 = edges_(i, 1);
    std::vector<int>& out = lists[static_cast<std::size_t>(i)];
    grid.query(lo.row(i).array() - hs, hi.row(i).array() + hs, [&](int e) {
      if (e <= i) return;  // each unordered pair once, listed under its first edge
      const int b0 = edges_(e, 0), b1 = edges_(e, 1);
      if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1) return;  // adjacent edges
      if (((lo.row(i) - hi.row(e)).array() > hs).any() ||
          ((lo.row(e) - hi.row(i)).array() > hs).any())
        return;
      const SegmentClosest c = segment_segment_distance(row3(anchor, a0), row3(anchor, a1),
                                                        row3(anchor, b0), row3(anchor, b1));
      if (!(c.distance < hs)) return;
      // Edges closer than the edge gap in the reference are a fine patch of
      // one sheet, not two surfaces meeting: left to the node-triangle pairs
      // (docs/design.md section 4.7).
      if (has_reference && segment_segment_distance(row3(reference_, a0), row3(reference_, a1),
                                                    row3(reference_, b0), row3(reference_, b1))
                                   .distance < edge_gap())
        return;
      out.push_back(e);
    });
    std::sort(out.begin(), out.end());
  }
  std::size_t total = 0;
  for (const auto& l : lists) total += l.size();
  edge_first_.clear();
  edge_second_.clear();
  edge_first_.reserve(total);
  edge_second_.reserve(total);
  for (std::size_t i = 0; i < lists.size(); ++i)
    for (int e : lists[i]) {
      edge_first_.push_back(static_cast<int>(i));
      edge_second_.push_back(e);
    }
}

void Contact::add_forces(const Points& x, Points& f) const {
  add_forces(x, f, nullptr, 0.0);
}

void Contact::add_forces(const Points& x, Points& f, const std::vector<double>& mass,
                         double reference_mass) const {
  if (mass.size() != static_cast<std::size_t>(num_points_))
    throw Error("contact: " + std::to_string(mass.size()) + " node masses, expected " +
                std::to_string(num_points_));
  if (!(reference_mass > 0.0) || !std::isfinite(reference_mass))
    throw Error("contact: reference mass is not positive");
  for (int n : surface_nodes_)
    if (!(mass[static_cast<std::size_t>(n)] > 0.0))
      throw Error("contact: surface node " + std::to_string(n) + " has no positive mass");
  add_forces(x, f, mass.data(), reference_mass);
}

Contact::PairLaw Contact::pair_law(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                   double rest_gap) const {
  PairLaw r{};
  r.cp = point_triangle_distance(p, a, b, c);
  if (!(r.cp.distance < hc_)) return r;
  if (!(r.cp.distance < rest_gap)) return r;
  if (r.cp.distance > 1e-6 * hc_) {
    r.dir = (p - r.cp.point) / r.cp.distance;
  } else {
    // Node on the triangle: push it out along the outward normal.
    r.dir = (b - a).cross(c - a);
    const double len = r.dir.norm();
    if (!(len > 0.0)) return r;
    r.dir /= len;
  }
  r.depth = rest_gap - r.cp.distance;
  r.active = true;
  return r;
}

Contact::EdgeLaw Contact::edge_law(const Points& x, int first, int second) const {
  EdgeLaw r{};
  r.sc = segment_segment_distance(row3(x, edges_(first, 0)), row3(x, edges_(first, 1)),
                                  row3(x, edges_(second, 0)), row3(x, edges_(second, 1)));
  if (!(r.sc.distance < edge_gap())) return r;
  // Edges through each other (measure zero): no direction, no force; the
  // neighbouring pairs see the crossing first.
  if (!(r.sc.distance > 1e-6 * hc_)) return r;
  r.dir = (r.sc.p1 - r.sc.p2) / r.sc.distance;
  r.depth = edge_gap() - r.sc.distance;
  // Near-parallel edges: their closest points jump along the edges, and the
  // node-triangle pairs hold such surfaces apart; fade the pair out below
  // sin^2 = kEdgeParallelSin2 so the force stays continuous.
  const Eigen::Vector3d d1 = row3(x, edges_(first, 1)) - row3(x, edges_(first, 0)),
                        d2 = row3(x, edges_(second, 1)) - row3(x, edges_(second, 0));
  const double l2 = d1.squaredNorm() * d2.squaredNorm();
  const double sin2 = l2 > 0.0 ? d1.cross(d2).squaredNorm() / l2 : 0.0;
  r.depth *= std::min(1.0, sin2 / kEdgeParallelSin2);
  r.active = r.depth > 0.0;
  return r;
}

void Contact::add_forces(const Points& x, Points& f, const double* mass,
                         double reference_mass) const {
  check_rows(x, "positions");
  check_rows(f, "forces");
  const std::ptrdiff_t np = static_cast<std::ptrdiff_t>(pair_node_.size());
  std::vector<PairForce> pf(pair_node_.size());
  const double scale = kc_ * a_ * a_ / hc_;
#pragma omp parallel for schedule(static) if (np > kMinParallel)
  for (std::ptrdiff_t q = 0; q < np; ++q) {
    const std::size_t k = static_cast<std::size_t>(q);
    PairForce& r = pf[k];
    r.active = false;
    const int t = pair_tri_[k], n = pair_node_[k];
    const PairLaw law = pair_law(row3(x, n), row3(x, faces_(t, 0)), row3(x, faces_(t, 1)),
                                 row3(x, faces_(t, 2)), rest_gap_[k]);
    if (!law.active) continue;
    double stiffness = scale;
    if (mass) {
      // Reduced mass of the node against the closest point of the triangle
      // (force f on the node, -u f, -v f, -w f on the vertices).
      const double inv_m = 1.0 / mass[n] + law.cp.u * law.cp.u / mass[faces_(t, 0)] +
                           law.cp.v * law.cp.v / mass[faces_(t, 1)] +
                           law.cp.w * law.cp.w / mass[faces_(t, 2)];
      stiffness = scale * std::min(1.0, 1.0 / (inv_m * reference_mass));
    }
    r.f = stiffness * law.depth * law.dir;
    r.u = law.cp.u;
    r.v = law.cp.v;
    r.w = law.cp.w;
    r.active = true;
  }
  // Fixed sequential order: the sums do not depend on the thread count.
  for (std::ptrdiff_t q = 0; q < np; ++q) {
    const PairForce& r = pf[static_cast<std::size_t>(q)];
    if (!r.active) continue;
    const int t = pair_tri_[static_cast<std::size_t>(q)];
    f.row(pair_node_[static_cast<std::size_t>(q)]) += r.f.transpose();
    f.row(faces_(t, 0)) -= r.u * r.f.transpose();
    f.row(faces_(t, 1)) -= r.v * r.f.transpose();
    f.row(faces_(t, 2)) -= r.w * r.f.transpose();
  }

  // Edge-edge pairs: the same law between the closest points of two edges,
  // the force split linearly over their end nodes (docs/design.md section 4.7).
  const std::ptrdiff_t ne = static_cast<std::ptrdiff_t>(edge_first_.size());
  std::vector<EdgePairForce> ef(edge_first_.size());
#pragma omp parallel for schedule(static) if (ne > kMinParallel)
  for (std::ptrdiff_t q = 0; q < ne; ++q) {
    const std::size_t k = static_cast<std::size_t>(q);
    EdgePairForce& r = ef[k];
    r.active = false;
    const int i = edge_first_[k], e = edge_second_[k];
    const EdgeLaw law = edge_law(x, i, e);
    if (!law.active) continue;
    double stiffness = scale;
    if (mass) {
      const double s = law.sc.s, t = law.sc.t;
      const double inv_m = (1 - s) * (1 - s) / mass[edges_(i, 0)] + s * s / mass[edges_(i, 1)] +
                           (1 - t) * (1 - t) / mass[edges_(e, 0)] + t * t / mass[edges_(e, 1)];
      stiffness = scale * std::min(1.0, 1.0 / (inv_m * reference_mass));
    }
    r.f = stiffness * law.depth * law.dir;
    r.s = law.sc.s;
    r.t = law.sc.t;
    r.active = true;
  }
  for (std::ptrdiff_t q = 0; q < ne; ++q) {
    const EdgePairForce& r = ef[static_cast<std::size_t>(q)];
    if (!r.active) continue;
    const int i = edge_first_[static_cast<std::size_t>(q)],
              e = edge_second_[static_cast<std::size_t>(q)];
    f.row(edges_(i, 0)) += (1 - r.s) * r.f.transpose();
    f.row(edges_(i, 1)) += r.s * r.f.transpose();
    f.row(edges_(e, 0)) -= (1 - r.t) * r.f.transpose();
    f.row(edges_(e, 1)) -= r.t * r.f.transpose();
  }

  if (hemispheres_ != 2) return;
  const double k_mid = a_ * a_ * bulk_ / hc_;
  const std::ptrdiff_t ns = static_cast<std::ptrdiff_t>(surface_nodes_.size());
#pragma omp parallel for schedule(static) if (ns > kMinParallel)
  for (std::ptrdiff_t i = 0; i < ns; ++i) {
    const int s = side_[static_cast<std::size_t>(i)];
    if (s == 0) continue;
    const int node = surface_nodes_[static_cast<std::size_t>(i)];
    const double depth = x(node, axis_) - offset_;
    if ((s < 0 && depth > 0.0) || (s > 0 && depth < 0.0)) f(node, axis_) -= depth * k_mid;
  }
}

std::size_t Contact::active_pairs(const Points& x) const {
  check_rows(x, "positions");
  std::size_t n = 0;
  for (std::size_t q = 0; q < pair_node_.size(); ++q) {
    const int t = pair_tri_[q];
    const ClosestPoint cp = point_triangle_distance(row3(x, pair_node_[q]), row3(x, faces_(t, 0)),
                                                    row3(x, faces_(t, 1)), row3(x, faces_(t, 2)));
    if (cp.distance < hc_) ++n;
  }
  return n;
}

std::size_t Contact::loaded_pairs(const Points& x) const {
  check_rows(x, "positions");
  std::size_t n = 0;
  for (std::size_t q = 0; q < pair_node_.size(); ++q) {
    const int t = pair_tri_[q];
    if (pair_law(row3(x, pair_node_[q]), row3(x, faces_(t, 0)), row3(x, faces_(t, 1)),
                 row3(x, faces_(t, 2)), rest_gap_[q])
            .active)
      ++n;
  }
  return n;
}

std::size_t Contact::loaded_edge_pairs(const Points& x) const {
  check_rows(x, "positions");
  std::size_t n = 0;
  for (std::size_t q = 0; q < edge_first_.size(); ++q)
    if (edge_law(x, edge_first_[q], edge_second_[q]).active) ++n;
  return n;
}

std::size_t Contact::midplane_crossings(const Points& x) const {
  if (hemispheres_ != 2) return 0;
  check_rows(x, "positions");
  std::size_t n = 0;
  for (std::size_t i = 0; i < surface_nodes_.size(); ++i) {
    const double depth = x(surface_nodes_[i], axis_) - offset_;
    if ((side_[i] < 0 && depth > 0.0) || (side_[i] > 0 && depth < 0.0)) ++n;
  }
  return n;
}

}  // namespace foldkit

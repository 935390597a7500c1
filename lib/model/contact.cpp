#include "model/contact.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"
#include "mesh/edge_topology.hpp"
#include "mesh/point_triangle_distance.hpp"
#include "mesh/spatial_hash.hpp"

namespace foldkit {

namespace {

// Below this many items a parallel region costs more than it saves.
constexpr std::ptrdiff_t kMinParallel = 512;
// The same for the per-step loops of add_forces, whose items mostly cost a
// skip test of a few nanoseconds: starting a region wakes the sleeping
// thread (grow's passive waiting), tens of microseconds on this VM. On the
// folded default brain (34 -> 36 GW, 2 threads) contact took 61 ms with
// 512, 52 ms with 32768, the same as with no parallel loop at all; the
// 2M-tet brain's loops stay parallel.
constexpr std::ptrdiff_t kMinParallelPairs = 32768;

// Bounding boxes of the cells (#C x k vertex ids: faces, k = 3, or edges,
// k = 2) at positions p (#V x 3) into lo, hi (#C x 3); returns the sum of
// each box's largest extent.
template <class Cells>
double cell_boxes(const Cells& cells, const Points& p, Points& lo, Points& hi) {
  const Eigen::Index nc = cells.rows(), k = cells.cols();
  lo.resize(nc, 3);
  hi.resize(nc, 3);
  double extent_sum = 0.0;
  for (Eigen::Index t = 0; t < nc; ++t) {
    lo.row(t) = p.row(cells(t, 0));
    hi.row(t) = lo.row(t);
    for (Eigen::Index c = 1; c < k; ++c) {
      lo.row(t) = lo.row(t).cwiseMin(p.row(cells(t, c)));
      hi.row(t) = hi.row(t).cwiseMax(p.row(cells(t, c)));
    }
    extent_sum += (hi.row(t) - lo.row(t)).maxCoeff();
  }
  return extent_sum;
}

// Brings b (Contact::AnchorBoxes) up to date with the anchors p (#V x 3)
// for the cells (#C x k vertex ids) with changed[c] nonzero, or all of them
// when changed is null (or b is new), the grown boxes too when grow > 0.
// Returns the sum of every box's largest extent.
template <class Cells, class Boxes>
double refresh_boxes(const Cells& cells, const Points& p, const char* changed, double grow,
                     Boxes& b) {
  const Eigen::Index nc = cells.rows(), k = cells.cols();
  if (b.lo.rows() != nc) {
    b.lo.resize(nc, 3);
    b.hi.resize(nc, 3);
    b.rec.resize(static_cast<std::size_t>(nc));
    if (grow > 0.0) {
      b.glo.resize(nc, 3);
      b.ghi.resize(nc, 3);
    }
    changed = nullptr;
  }
  double extent_sum = 0.0;
  for (Eigen::Index t = 0; t < nc; ++t) {
    if (!changed || changed[t]) {
      b.lo.row(t) = p.row(cells(t, 0));
      b.hi.row(t) = b.lo.row(t);
      for (Eigen::Index c = 1; c < k; ++c) {
        b.lo.row(t) = b.lo.row(t).cwiseMin(p.row(cells(t, c)));
        b.hi.row(t) = b.hi.row(t).cwiseMax(p.row(cells(t, c)));
      }
      auto& r = b.rec[static_cast<std::size_t>(t)];
      for (int j = 0; j < 3; ++j) {
        r.lo[j] = b.lo(t, j);
        r.hi[j] = b.hi(t, j);
        r.v[j] = j < k ? cells(t, j) : -1;
      }
      if (grow > 0.0) {
        b.glo.row(t) = b.lo.row(t).array() - grow;
        b.ghi.row(t) = b.hi.row(t).array() + grow;
      }
    }
    extent_sum += (b.hi.row(t) - b.lo.row(t)).maxCoeff();
  }
  return extent_sum;
}

// hits: the indices c < n with active[c] set, ascending: the pairs' order
// (the packed arrays are in pair order), the order the forces are summed in
// whatever the thread count.
void active_in_pair_order(const std::vector<char>& active, std::size_t n, std::vector<int>& hits) {
  hits.clear();
  for (std::size_t c = 0; c < n; ++c)
    if (active[c]) hits.push_back(static_cast<int>(c));
}

// Cell width of the edge pairs' grid, in skins hs (or the mean edge box,
// if larger).
constexpr double kEdgeCellSkins = 3.0;

// Padding, in units of a, of the proximity queries beyond the box tests'
// radius: far above the rounding of coordinates of size 1, far below a cell.
constexpr double kQueryPad = 1e-9;

// update() re-anchors every surface node when more than this fraction of
// them moved: measured on the default brain 34 -> 36 GW (8-58% of the nodes
// moved per update) against the 2M-tet 0.0125 mesh (0.01-0.25%). With the
// edge pairs from the grid's join (session 13) the contact time of the
// former run was 53, 50, 58, 73 and 84 ms with 0.1, 0.15, 0.2, 0.3 and 0.7
// (the moved nodes are spread out, so a partial update of a fifth of them
// re-lists the pairs of most triangles and edges from both sides); the
// latter stays below every one of them.
constexpr double kFullRebuildFraction = 0.15;
// Re-anchoring leads a node by its movement since its last anchor, at most
// this fraction of reanchor_distance() (Contact::update). At the full
// distance a re-anchored node would sit on the threshold of the next
// update, which costs more than it saves when nodes wander (test_contact's
// random walk: 64% of the nodes re-anchored per update instead of under
// half); 0.75 still gives a steadily moving node 1.375 rebuild distances
// of travel between updates instead of one.
constexpr double kAnchorLead = 0.75;
// ... and only when its velocity is within acos(kLeadCosine) = 26 degrees
// of that movement. With 0.5 (60 degrees) a random walk whose velocity is
// its last step was led often enough to be re-anchored 16% more than
// without velocities (test_contact); with 0.9, 5% more, while the default
// brain keeps the whole gain (34 -> 36 GW: 21,850 node-times re-anchored,
// 21,810 with 0.5, 28,905 without the lead).
constexpr double kLeadCosine = 0.9;

// Margin, in units of a, of the skip test in add_forces: far above the
// rounding of distances between points of size 1 (1e-16), far below any
// penetration that produces a force worth having.
constexpr double kSkipMargin = 1e-9;

Eigen::Vector3d row3(const Points& x, int i) {
  return x.row(i).transpose();
}

// Relative allowance of the separation test in add_forces for the single
// precision of its direction: the stored direction's length is within
// 1 + 1e-7 of 1 (rounding of each component by 2^-24), so a separation
// along it above (1 + kDirectionSlack) times the contact distance is one
// above the contact distance along the exact unit direction.
constexpr double kDirectionSlack = 1e-6;

// d >= 0 rounded to a float no larger than d (NearPair's distance).
float float_below(double d) {
  float f = static_cast<float>(d);
  if (static_cast<double>(f) > d) f = std::nextafter(f, 0.0f);
  return f;
}

// x_v . u for point v of x (#V x 3, row-major) and the single-precision
// direction u.
double along(const Points& x, int v, const float u[3]) {
  const double* p = x.data() + 3 * static_cast<std::ptrdiff_t>(v);
  return p[0] * static_cast<double>(u[0]) + p[1] * static_cast<double>(u[1]) +
         p[2] * static_cast<double>(u[2]);
}

// The proximity skin hs = max(kSkinSpacings a, kSkinContacts hc): 0.7 a at
// Tallinen's hc = 0.2 a, where Tallinen lists within 0.6 a. The skin decides
// only how often the lists are made again, never a force; with the
// separation test of add_forces the pairs a larger skin adds cost little,
// and 0.7 a gave the least contact time on a folded 2M-tet brain, the
// default brain's being flat from 0.6 to 0.7 a (docs/design.md section 4.7,
// "Skin").
constexpr double kSkinSpacings = 0.7, kSkinContacts = 3.5;

// hc: the given contact distance, or 0.2 a when it is 0 (Tallinen's).
double resolved_hc(double a, double contact_distance) {
  return contact_distance > 0.0 ? contact_distance : 0.2 * a;
}

}  // namespace

Contact::Contact(const Tris& surface_faces, Eigen::Index num_points, double a, double bulk,
                 int hemispheres, int midplane_axis, double midplane_offset,
                 const Points& X_reference, double stiffness_factor, double contact_distance)
    : faces_(surface_faces),
      num_points_(num_points),
      a_(a),
      bulk_(bulk),
      hs_(std::max(kSkinSpacings * a, kSkinContacts * resolved_hc(a, contact_distance))),
      hc_(resolved_hc(a, contact_distance)),
      kc_(stiffness_factor * bulk),
      hemispheres_(hemispheres),
      axis_(midplane_axis),
      offset_(midplane_offset) {
  if (X_reference.rows() == num_points) reference_ = X_reference;
  if (!(stiffness_factor > 0.0) || !std::isfinite(stiffness_factor))
    throw Error("contact: stiffness factor kc/K = " + std::to_string(stiffness_factor) +
                " is not positive");
  if (!(contact_distance >= 0.0) || !std::isfinite(contact_distance))
    throw Error("contact: contact distance hc = " + std::to_string(contact_distance) +
                " is negative or not finite");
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
  if (reference_.rows() == num_points_) find_rest_pairs();
}

void Contact::find_rest_pairs() {
  // Once, at the reference positions: the pairs a rebuild treats as touching
  // at rest. A rebuild looks them up instead of computing every listed pair's
  // reference distance again; the distances come from the same functions on
  // the same points, so the lists and gaps are the ones that computation gave.
  const Eigen::Index ne = edges_.rows();
  const double hc = hc_, gap = edge_gap();
  {
    Points lo, hi;
    cell_boxes(faces_, reference_, lo, hi);
    const SpatialHash grid(lo, hi, std::max(3.0 * hc, a_));
    for (int node : surface_nodes_) {
      const Eigen::RowVector3d p = reference_.row(node);
      grid.query(p.array() - hc, p.array() + hc, [&](int t) {
        if (faces_(t, 0) == node || faces_(t, 1) == node || faces_(t, 2) == node) return;
        if (((p - hi.row(t)).array() > hc).any() || ((lo.row(t) - p).array() > hc).any()) return;
        const ClosestPoint c =
            point_triangle_distance(p.transpose(), row3(reference_, faces_(t, 0)),
                                    row3(reference_, faces_(t, 1)), row3(reference_, faces_(t, 2)));
        if (c.distance < hc) rest_pairs_.push_back({node, t, c.distance});
      });
    }
    std::sort(rest_pairs_.begin(), rest_pairs_.end());
  }
  Points lo, hi;
  cell_boxes(edges_, reference_, lo, hi);
  const SpatialHash grid(lo, hi, std::max(3.0 * gap, a_));
  for (Eigen::Index i = 0; i < ne; ++i) {
    const int a0 = edges_(i, 0), a1 = edges_(i, 1);
    grid.query(lo.row(i).array() - gap, hi.row(i).array() + gap, [&](int e) {
      if (e <= i) return;
      const int b0 = edges_(e, 0), b1 = edges_(e, 1);
      if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1) return;
      if (((lo.row(i) - hi.row(e)).array() > gap).any() ||
          ((lo.row(e) - hi.row(i)).array() > gap).any())
        return;
      if (segment_segment_distance(row3(reference_, a0), row3(reference_, a1), row3(reference_, b0),
                                   row3(reference_, b1))
              .distance < gap)
        rest_edge_pairs_.emplace_back(static_cast<int>(i), e);
    });
  }
  std::sort(rest_edge_pairs_.begin(), rest_edge_pairs_.end());
}

void Contact::near_direction(const Eigen::Vector3d& d, double distance, float dir[3]) const {
  const bool apart = distance > 1e-6 * hc_;
  for (int k = 0; k < 3; ++k) dir[k] = apart ? static_cast<float>(d[k] / distance) : 0.0f;
}

void Contact::relist(const std::vector<char>& is_moved, const std::vector<int>& moved) {
  // The two kinds of pair share nothing they write (the node-triangle side
  // its triangle boxes and pair arrays, the edge side its edge boxes and
  // edge pairs), so each side is a task, and their loops are task loops:
  // the serial parts of one side (grid construction, sorting, merging)
  // overlap the other's work, and a thread done with its side takes up the
  // other's loop (docs/design.md section 4.7, "Cost"). Each loop writes per
  // item or per chunk and the lists are sorted after, so they do not depend
  // on the threads. An exception leaves its side and is rethrown here.
  std::exception_ptr error[2];
#pragma omp parallel if (omp_get_max_threads() > 1)
#pragma omp single
  {
#pragma omp task default(shared)
    try {
      relist_node_pairs(anchor_, is_moved, moved);
    } catch (...) {
      error[0] = std::current_exception();
    }
#pragma omp task default(shared)
    try {
      relist_edge_pairs(anchor_, is_moved);
    } catch (...) {
      error[1] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
}

void Contact::check_rows(const Points& m, const char* what) const {
  if (m.rows() != num_points_)
    throw Error(std::string("contact: ") + what + " has " + std::to_string(m.rows()) +
                " rows, expected " + std::to_string(num_points_));
}

bool Contact::needs_rebuild(const Points& x) const {
  if (anchor_.rows() == 0) return true;
  check_rows(x, "positions");
  moved_since_anchor(x);
  return moved_max2_ > rebuild_distance() * rebuild_distance();
}

void Contact::rebuild(const Points& anchor) {
  check_rows(anchor, "anchor positions");
  for (int n : surface_nodes_)
    if (!anchor.row(n).allFinite())
      throw Error("contact: non-finite position at surface node " + std::to_string(n));
  // Everything anew: every surface node re-anchored, no pair kept.
  std::vector<char> is_moved(static_cast<std::size_t>(num_points_), 0);
  for (int n : surface_nodes_) is_moved[static_cast<std::size_t>(n)] = 1;
  pair_node_.clear();
  pair_tri_.clear();
  rest_gap_.clear();
  edge_first_.clear();
  edge_second_.clear();
  pair_near_.clear();
  edge_near_.clear();
  anchor_ = anchor;
  relist(is_moved, surface_nodes_);
  reanchored_ += surface_nodes_.size();
  ++rebuilds_;
}

void Contact::update(const Points& x, const Points* v) {
  if (anchor_.rows() != num_points_) {
    rebuild(x);
    return;
  }
  check_rows(x, "positions");
  if (v) check_rows(*v, "velocities");
  const double lim2 = reanchor_distance() * reanchor_distance();
  std::vector<char> is_moved(static_cast<std::size_t>(num_points_), 0);
  std::vector<int> moved;
  for (int n : surface_nodes_) {
    if (!x.row(n).allFinite())
      throw Error("contact: non-finite position at surface node " + std::to_string(n));
    if ((x.row(n) - anchor_.row(n)).squaredNorm() > lim2) {
      is_moved[static_cast<std::size_t>(n)] = 1;
      moved.push_back(n);
    }
  }
  // Given velocities, a node whose velocity points along its movement
  // since its last anchor (within kLeadCosine: the motion persists) is
  // re-anchored ahead of where it is, along that movement, by the movement
  // but at most kAnchorLead reanchor_distance(): a node moving steadily
  // then travels 1.375 rebuild distances before it is due again instead of
  // one. A wandering node (velocity across or against its movement) is
  // anchored where it is, since a lead would only put it nearer the next
  // threshold. Every node stays within reanchor_distance() of its new
  // anchor, so the skin argument holds as before (docs/design.md section
  // 4.7, "Anchor lead").
  auto led = [&](int n) -> Eigen::RowVector3d {
    if (!v) return x.row(n);
    const Eigen::RowVector3d d = x.row(n) - anchor_.row(n), vn = v->row(n);
    const double len = d.norm(), speed = vn.norm();
    // `!(... > ...)` also keeps a node that did not move, or a non-finite
    // movement or velocity, at x (an infinite len would give inf / inf).
    if (!(d.dot(vn) > kLeadCosine * len * speed) || !std::isfinite(len)) return x.row(n);
    return x.row(n) + (std::min(len, kAnchorLead * reanchor_distance()) / len) * d;
  };
  // When many nodes moved (a coarse mesh grows nearly uniformly between
  // updates), re-listing their pairs from both sides costs more than
  // listing all pairs once: every node is re-anchored instead.
  if (moved.size() > kFullRebuildFraction * static_cast<double>(surface_nodes_.size())) {
    Points ahead = x;
    for (int n : surface_nodes_) ahead.row(n) = led(n);
    rebuild(ahead);
    return;
  }
  for (int n : moved) anchor_.row(n) = led(n);
  relist(is_moved, moved);
  reanchored_ += moved.size();
  ++updates_;
}

namespace {

// The lists after an update, in pair order: walks the entries k < n that
// stay (not dropped(k)) and the nfresh new ones (sorted in the same order;
// fresh_before(f, k): new entry f comes before entry k) together, calling
// keep(k) or add(f) for each in turn.
template <class Dropped, class FreshBefore, class Keep, class Add>
void merge_in_pair_order(std::size_t n, std::size_t nfresh, Dropped dropped,
                         FreshBefore fresh_before, Keep keep, Add add) {
  std::size_t f = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (dropped(k)) continue;
    while (f < nfresh && fresh_before(f, k)) add(f++);
    keep(k);
  }
  while (f < nfresh) add(f++);
}

}  // namespace

void Contact::relist_node_pairs(const Points& anchor, const std::vector<char>& is_moved,
                                const std::vector<int>& moved) {
  const Eigen::Index nf = faces_.rows();
  auto moved_node = [&](int n) { return is_moved[static_cast<std::size_t>(n)] != 0; };
  std::vector<char> tri_moved(static_cast<std::size_t>(nf), 0);
  std::vector<int> moved_tris;
  for (Eigen::Index t = 0; t < nf; ++t)
    if (moved_node(faces_(t, 0)) || moved_node(faces_(t, 1)) || moved_node(faces_(t, 2))) {
      tri_moved[static_cast<std::size_t>(t)] = 1;
      moved_tris.push_back(static_cast<int>(t));
    }
  const bool all_moved = moved.size() == surface_nodes_.size();

  const double extent_sum =
      refresh_boxes(faces_, anchor, all_moved ? nullptr : tri_moved.data(), 0.0, tri_boxes_);
  const Points &lo = tri_boxes_.lo, &hi = tri_boxes_.hi;
  const double cell = std::max(3.0 * hs_, nf > 0 ? extent_sum / static_cast<double>(nf) : 0.0);
  const double hs = hs_;
  // The grids' queries are padded by kQueryPad a beyond the box tests'
  // radius, so that their candidates hold every pair the box test passes
  // whatever the rounding of the query corners and of the cells: the same
  // pairs whichever side (node or triangle, either edge) asks.
  const double pad = kQueryPad * a_;
  // Pair (node, t) at the anchor: the box test, then the exact distance
  // (the same expressions whichever side of the pair asks).
  const std::vector<CellRecord>& tris = tri_boxes_.rec;
  // A pair found from one side: the other side's id, the anchor distance
  // and direction.
  struct Found {
    int id;
    double distance;
    float dir[3];
  };
  auto listed = [&](int node, int t, std::vector<Found>& out, int id) {
    // Cheap tests before the exact distance, without branches (as for the
    // edge pairs): a triangle of the node's own, the box test.
    const CellRecord& c = tris[static_cast<std::size_t>(t)];
    const double* p = anchor.data() + 3 * node;
    bool skip = (c.v[0] == node) | (c.v[1] == node) | (c.v[2] == node);
    for (int k = 0; k < 3; ++k) skip |= (p[k] - c.hi[k] > hs) | (c.lo[k] - p[k] > hs);
    if (skip) return;
    const Eigen::Vector3d pn = row3(anchor, node);
    const ClosestPoint cp = point_triangle_distance(pn, row3(anchor, c.v[0]), row3(anchor, c.v[1]),
                                                    row3(anchor, c.v[2]));
    if (!(cp.distance < hs)) return;
    Found f{id, cp.distance, {}};
    near_direction(pn - cp.point, cp.distance, f.dir);
    out.push_back(f);
  };
  // Per moved node: the pairs with all triangles (id: the triangle); per
  // moved triangle: those with unmoved nodes (id: the node).
  std::vector<std::vector<Found>> by_node(moved.size()), by_tri(moved_tris.size());
  {
    const SpatialHash grid(lo, hi, cell);
    const std::ptrdiff_t nm = static_cast<std::ptrdiff_t>(moved.size());
#pragma omp taskloop default(shared) grainsize(64) if (nm > kMinParallel)
    for (std::ptrdiff_t i = 0; i < nm; ++i) {
      const int node = moved[static_cast<std::size_t>(i)];
      const Eigen::RowVector3d p = anchor.row(node);
      auto& out = by_node[static_cast<std::size_t>(i)];
      grid.query(p.array() - (hs + pad), p.array() + (hs + pad),
                 [&](int t) { listed(node, t, out, t); });
    }
  }
  if (!all_moved) {
    // The unmoved nodes near each moved triangle: a grid of their points.
    std::vector<int> still;
    for (int n : surface_nodes_)
      if (!moved_node(n)) still.push_back(n);
    Points plo(static_cast<Eigen::Index>(still.size()), 3);
    for (std::size_t k = 0; k < still.size(); ++k)
      plo.row(static_cast<Eigen::Index>(k)) = anchor.row(still[k]);
    const SpatialHash points(plo, plo, cell);
    const std::ptrdiff_t nt = static_cast<std::ptrdiff_t>(moved_tris.size());
#pragma omp taskloop default(shared) grainsize(64) if (nt > kMinParallel)
    for (std::ptrdiff_t i = 0; i < nt; ++i) {
      const int t = moved_tris[static_cast<std::size_t>(i)];
      auto& out = by_tri[static_cast<std::size_t>(i)];
      points.query(lo.row(t).array() - (hs + pad), hi.row(t).array() + (hs + pad), [&](int k) {
        const int node = still[static_cast<std::size_t>(k)];
        listed(node, t, out, node);
      });
    }
  }
  // The new pairs, sorted by (node, triangle).
  struct Fresh {
    int node, tri;
    const Found* found;
    bool operator<(const Fresh& o) const {
      return node < o.node || (node == o.node && tri < o.tri);
    }
  };
  std::vector<Fresh> fresh;
  for (std::size_t i = 0; i < moved.size(); ++i)
    for (const Found& q : by_node[i]) fresh.push_back({moved[i], q.id, &q});
  for (std::size_t i = 0; i < moved_tris.size(); ++i)
    for (const Found& q : by_tri[i]) fresh.push_back({q.id, moved_tris[i], &q});
  std::sort(fresh.begin(), fresh.end());

  // Kept pairs (neither the node nor a vertex re-anchored) merged with the
  // new ones in (node, triangle) order.
  const std::size_t np = pair_node_.size();
  std::vector<int> node, tri;
  std::vector<double> gap;
  std::vector<NearPair> near;
  node.reserve(np + fresh.size());
  tri.reserve(np + fresh.size());
  gap.reserve(np + fresh.size());
  near.reserve(np + fresh.size());
  merge_in_pair_order(
      np, fresh.size(),
      [&](std::size_t k) {
        return moved_node(pair_node_[k]) || tri_moved[static_cast<std::size_t>(pair_tri_[k])];
      },
      [&](std::size_t f, std::size_t k) {
        return fresh[f] < Fresh{pair_node_[k], pair_tri_[k], nullptr};
      },
      [&](std::size_t k) {
        near.push_back(pair_near_[k]);
        node.push_back(pair_node_[k]);
        tri.push_back(pair_tri_[k]);
        gap.push_back(rest_gap_[k]);
      },
      [&](std::size_t f) {
        const Fresh& q = fresh[f];
        // Rest gap from the reference positions (the stress-free state): a
        // function of the pair alone, so a rebuild at a stored anchor
        // reproduces it and no state is needed beyond X.
        double g = hc_;
        const auto it =
            std::lower_bound(rest_pairs_.begin(), rest_pairs_.end(), RestPair{q.node, q.tri, 0.0});
        if (it != rest_pairs_.end() && it->node == q.node && it->tri == q.tri) g = it->distance;
        near.push_back({float_below(q.found->distance),
                        {q.node, faces_(q.tri, 0), faces_(q.tri, 1), faces_(q.tri, 2)},
                        {q.found->dir[0], q.found->dir[1], q.found->dir[2]}});
        node.push_back(q.node);
        tri.push_back(q.tri);
        gap.push_back(g);
      });
  pair_node_.swap(node);
  pair_tri_.swap(tri);
  rest_gap_.swap(gap);
  pair_near_.swap(near);
}

void Contact::relist_edge_pairs(const Points& anchor, const std::vector<char>& is_moved) {
  // Same skin argument as the node-triangle lists: every point of an edge is
  // a convex combination of its two vertices, so while no surface node has
  // moved more than 0.5 (hs - hc) a pair's distance has changed by at most
  // hs - hc, and every edge pair now closer than the edge gap is in a list
  // of radius edge_gap + hs - hc (0.6 a at the defaults, not hs = 0.7 a:
  // edge pairs act only below 0.5 hc).
  const Eigen::Index ne = edges_.rows();
  std::vector<char> edge_moved(static_cast<std::size_t>(ne), 0);
  Eigen::Index moved_edges = 0;
  for (Eigen::Index i = 0; i < ne; ++i)
    if (is_moved[static_cast<std::size_t>(edges_(i, 0))] ||
        is_moved[static_cast<std::size_t>(edges_(i, 1))]) {
      edge_moved[static_cast<std::size_t>(i)] = 1;
      ++moved_edges;
    }
  const bool all_moved = moved_edges == ne;
  const double r = edge_list_radius(), grow = 0.5 * (r + kQueryPad * a_);
  const double extent_sum =
      refresh_boxes(edges_, anchor, all_moved ? nullptr : edge_moved.data(), grow, edge_boxes_);
  const std::vector<CellRecord>& rec = edge_boxes_.rec;
  // A pair is listed when its edges' boxes are within r of each other
  // along every axis and then their distance is below r: boxes grown by
  // r / 2 (and the pad, as in relist_node_pairs) meet for every such pair,
  // so the grid's self-join over the grown boxes finds each candidate once,
  // in the lowest cell the two share, instead of a query per moved edge
  // reading every edge of the cells around it (docs/design.md section 4.7,
  // "Search").
  const double cell =
      std::max(kEdgeCellSkins * hs_, ne > 0 ? extent_sum / static_cast<double>(ne) : 0.0);
  const char* selected = all_moved ? nullptr : edge_moved.data();
  // Keys: the edges' vertices, so adjacent edges are left out in the join.
  const SpatialHash grid(edge_boxes_.glo, edge_boxes_.ghi, cell, selected, edges_.data());
  struct Fresh {
    int first, second;
    double distance;
    float dir[3];
    bool operator<(const Fresh& o) const {
      return first < o.first || (first == o.first && second < o.second);
    }
  };
  // Candidates (i, e), i < e, sharing no vertex, with at least one moved
  // edge (the join skips the others: their pairs are kept), then the exact
  // tests: the box test, the distance.
  auto test = [&](int i, int e, std::vector<Fresh>& out) {
    const CellRecord &ci = rec[static_cast<std::size_t>(i)], &ce = rec[static_cast<std::size_t>(e)];
    const int a0 = ci.v[0], a1 = ci.v[1], b0 = ce.v[0], b1 = ce.v[1];
    bool skip = false;
    for (int k = 0; k < 3; ++k) skip |= (ci.lo[k] - ce.hi[k] > r) | (ce.lo[k] - ci.hi[k] > r);
    if (skip) return;
    const SegmentClosest c = segment_segment_distance(row3(anchor, a0), row3(anchor, a1),
                                                      row3(anchor, b0), row3(anchor, b1));
    if (!(c.distance < r)) return;
    // Edges closer than the edge gap in the reference are a fine patch of
    // one sheet, not two surfaces meeting: left to the node-triangle pairs
    // (docs/design.md section 4.7).
    if (std::binary_search(rest_edge_pairs_.begin(), rest_edge_pairs_.end(), std::make_pair(i, e)))
      return;
    Fresh q{i, e, c.distance, {}};
    near_direction(c.p1 - c.p2, c.distance, q.dir);
    out.push_back(q);
  };
  // Cells in chunks of kJoinChunk, a task each, its pairs in its own list.
  constexpr std::ptrdiff_t kJoinChunk = 64;
  const std::ptrdiff_t nk = static_cast<std::ptrdiff_t>(grid.occupied_cells());
  const std::ptrdiff_t nchunks = (nk + kJoinChunk - 1) / kJoinChunk;
  std::vector<std::vector<Fresh>> found(static_cast<std::size_t>(nchunks));
#pragma omp taskloop default(shared) grainsize(1) if (nk > kMinParallel)
  for (std::ptrdiff_t c = 0; c < nchunks; ++c) {
    std::vector<Fresh>& mine = found[static_cast<std::size_t>(c)];
    for (std::ptrdiff_t k = c * kJoinChunk; k < std::min(nk, (c + 1) * kJoinChunk); ++k)
      grid.cell_pairs(static_cast<std::size_t>(k), selected,
                      [&](int i, int e) { test(i, e, mine); });
  }
  std::vector<Fresh> fresh;
  for (const std::vector<Fresh>& f : found) fresh.insert(fresh.end(), f.begin(), f.end());
  std::sort(fresh.begin(), fresh.end());

  const std::size_t np = edge_first_.size();
  std::vector<int> first, second;
  std::vector<NearPair> near;
  first.reserve(np + fresh.size());
  second.reserve(np + fresh.size());
  near.reserve(np + fresh.size());
  merge_in_pair_order(
      np, fresh.size(),
      [&](std::size_t k) {
        return edge_moved[static_cast<std::size_t>(edge_first_[k])] ||
               edge_moved[static_cast<std::size_t>(edge_second_[k])];
      },
      [&](std::size_t f, std::size_t k) {
        return fresh[f] < Fresh{edge_first_[k], edge_second_[k], 0.0, {}};
      },
      [&](std::size_t k) {
        near.push_back(edge_near_[k]);
        first.push_back(edge_first_[k]);
        second.push_back(edge_second_[k]);
      },
      [&](std::size_t f) {
        const Fresh& q = fresh[f];
        near.push_back(
            {float_below(q.distance),
             {edges_(q.first, 0), edges_(q.first, 1), edges_(q.second, 0), edges_(q.second, 1)},
             {q.dir[0], q.dir[1], q.dir[2]}});
        first.push_back(q.first);
        second.push_back(q.second);
      });
  edge_first_.swap(first);
  edge_second_.swap(second);
  edge_near_.swap(near);
}

void Contact::add_forces(const Points& x, Points& f) const {
  check_rows(x, "positions");
  add_forces(x, f, nullptr, 0.0, moved_since_anchor(x));
}

void Contact::add_forces(const Points& x, Points& f, const std::vector<double>& mass,
                         double reference_mass) const {
  check_masses(mass, reference_mass);
  check_rows(x, "positions");
  add_forces(x, f, mass.data(), reference_mass, moved_since_anchor(x));
}

void Contact::step_forces(const Points& x, const Points* v, Points& f,
                          const std::vector<double>& mass, double reference_mass) {
  check_masses(mass, reference_mass);
  check_rows(x, "positions");
  // needs_rebuild leaves the surface's movement in moved_scratch_ for the
  // skip tests; only an update makes it stale.
  if (needs_rebuild(x)) {
    update(x, v);
    moved_since_anchor(x);
  }
  add_forces(x, f, mass.data(), reference_mass, moved_scratch_);
}

void Contact::check_masses(const std::vector<double>& mass, double reference_mass) const {
  if (mass.size() != static_cast<std::size_t>(num_points_))
    throw Error("contact: " + std::to_string(mass.size()) + " node masses, expected " +
                std::to_string(num_points_));
  if (!(reference_mass > 0.0) || !std::isfinite(reference_mass))
    throw Error("contact: reference mass is not positive");
  for (int n : surface_nodes_)
    if (!(mass[static_cast<std::size_t>(n)] > 0.0))
      throw Error("contact: surface node " + std::to_string(n) + " has no positive mass");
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

void Contact::add_forces(const Points& x, Points& f, const double* mass, double reference_mass,
                         const std::vector<double>& moved) const {
  check_rows(f, "forces");
  const double moved_max = std::sqrt(moved_max2_);
  const double scale = kc_ * a_ * a_ / hc_;
  // A pair acts only below its contact distance (at most hc for node-triangle
  // pairs, edge_gap() for edge pairs). Its distance now is at least its
  // distance at the anchor less the movement of its nodes since (the closest
  // points are convex combinations of the nodes). So only the pairs whose
  // anchor distance is below the contact distance plus twice the largest
  // movement of any node can act (read in order from the packed pair
  // records, in pair order: on a 2M-tet brain two thirds of the pairs pass
  // it late between updates, and their nodes' movements are then read
  // nearly in order too, where an order by anchor distance read them at
  // random); each of those is tested with its own nodes' movement before its
  // distance is computed. The pairs left out would have been inactive, and
  // the active ones are summed in pair order as before, so the forces are
  // the same bytes. kSkipMargin absorbs the rounding of the distances. Only
  // the active pairs' results are written (a flag per pair besides).
  const double skip_nt = hc_ + kSkipMargin * a_, skip_edge = edge_gap() + kSkipMargin * a_;
  const double skip_dir_nt = (1.0 + kDirectionSlack) * skip_nt,
               skip_dir_edge = (1.0 + kDirectionSlack) * skip_edge;
  std::vector<int>& hits = hit_scratch_;

  std::vector<char>& act = active_scratch_;
  const double reach = 2.0 * moved_max;
  const std::size_t nc = pair_near_.size();
  // Scratch kept between calls: a result is written, and read, only where
  // its flag is set.
  std::vector<PairForce>& pf = pair_scratch_;
  if (pf.size() < nc) pf.resize(nc);
  if (act.size() < std::max(nc, edge_near_.size())) act.resize(std::max(nc, edge_near_.size()));
  const std::ptrdiff_t npc = static_cast<std::ptrdiff_t>(nc);
#pragma omp parallel for schedule(static) if (npc > kMinParallelPairs)
  for (std::ptrdiff_t c = 0; c < npc; ++c) {
    const NearPair& p = pair_near_[static_cast<std::size_t>(c)];
    act[static_cast<std::size_t>(c)] = 0;
    if (p.distance - reach > skip_nt) continue;
    const int n = p.nodes[0], va = p.nodes[1], vb = p.nodes[2], vc = p.nodes[3];
    if (p.distance - (moved[n] + std::max({moved[va], moved[vb], moved[vc]})) > skip_nt) continue;
    // Separated along the anchor's direction (the node above the triangle's
    // highest vertex by more than the contact distance): the distance is
    // larger still. Leaves out two thirds of the pairs that come here.
    if (along(x, n, p.dir) -
            std::max({along(x, va, p.dir), along(x, vb, p.dir), along(x, vc, p.dir)}) >
        skip_dir_nt)
      continue;
    const PairLaw law = pair_law(row3(x, n), row3(x, va), row3(x, vb), row3(x, vc),
                                 rest_gap_[static_cast<std::size_t>(c)]);
    if (!law.active) continue;
    double stiffness = scale;
    if (mass) {
      // Reduced mass of the node against the closest point of the triangle
      // (force f on the node, -u f, -v f, -w f on the vertices).
      const double inv_m = 1.0 / mass[n] + law.cp.u * law.cp.u / mass[va] +
                           law.cp.v * law.cp.v / mass[vb] + law.cp.w * law.cp.w / mass[vc];
      stiffness = scale * std::min(1.0, 1.0 / (inv_m * reference_mass));
    }
    PairForce& r = pf[static_cast<std::size_t>(c)];
    r.f = stiffness * law.depth * law.dir;
    r.u = law.cp.u;
    r.v = law.cp.v;
    r.w = law.cp.w;
    act[static_cast<std::size_t>(c)] = 1;
  }
  // Fixed sequential order, that of the pairs: the sums do not depend on the
  // thread count.
  active_in_pair_order(act, nc, hits);
  for (int c : hits) {
    const PairForce& r = pf[static_cast<std::size_t>(c)];
    const int t = pair_tri_[static_cast<std::size_t>(c)];
    f.row(pair_node_[static_cast<std::size_t>(c)]) += r.f.transpose();
    f.row(faces_(t, 0)) -= r.u * r.f.transpose();
    f.row(faces_(t, 1)) -= r.v * r.f.transpose();
    f.row(faces_(t, 2)) -= r.w * r.f.transpose();
  }

  // Edge-edge pairs: the same law between the closest points of two edges,
  // the force split linearly over their end nodes (docs/design.md section 4.7).
  const std::size_t nce = edge_near_.size();
  std::vector<EdgePairForce>& ef = edge_scratch_;
  if (ef.size() < nce) ef.resize(nce);
  const std::ptrdiff_t nec = static_cast<std::ptrdiff_t>(nce);
#pragma omp parallel for schedule(static) if (nec > kMinParallelPairs)
  for (std::ptrdiff_t c = 0; c < nec; ++c) {
    const NearPair& p = edge_near_[static_cast<std::size_t>(c)];
    act[static_cast<std::size_t>(c)] = 0;
    if (p.distance - reach > skip_edge) continue;
    const double edges_moved = std::max(moved[p.nodes[0]], moved[p.nodes[1]]) +
                               std::max(moved[p.nodes[2]], moved[p.nodes[3]]);
    if (p.distance - edges_moved > skip_edge) continue;
    // Separated along the anchor's direction: on a folded brain all but 2%
    // of the pairs that come here (near edges moving together).
    if (std::min(along(x, p.nodes[0], p.dir), along(x, p.nodes[1], p.dir)) -
            std::max(along(x, p.nodes[2], p.dir), along(x, p.nodes[3], p.dir)) >
        skip_dir_edge)
      continue;
    const std::size_t k = static_cast<std::size_t>(c);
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
    EdgePairForce& r = ef[static_cast<std::size_t>(c)];
    r.f = stiffness * law.depth * law.dir;
    r.s = law.sc.s;
    r.t = law.sc.t;
    act[static_cast<std::size_t>(c)] = 1;
  }
  active_in_pair_order(act, nce, hits);
  for (int c : hits) {
    const EdgePairForce& r = ef[static_cast<std::size_t>(c)];
    const int i = edge_first_[static_cast<std::size_t>(c)],
              e = edge_second_[static_cast<std::size_t>(c)];
    f.row(edges_(i, 0)) += (1 - r.s) * r.f.transpose();
    f.row(edges_(i, 1)) += r.s * r.f.transpose();
    f.row(edges_(e, 0)) -= (1 - r.t) * r.f.transpose();
    f.row(edges_(e, 1)) -= r.t * r.f.transpose();
  }

  if (hemispheres_ != 2) return;
  const double k_mid = a_ * a_ * bulk_ / hc_;
  const std::ptrdiff_t ns = static_cast<std::ptrdiff_t>(surface_nodes_.size());
#pragma omp parallel for schedule(static) if (ns > kMinParallelPairs)
  for (std::ptrdiff_t i = 0; i < ns; ++i) {
    const int s = side_[static_cast<std::size_t>(i)];
    if (s == 0) continue;
    const int node = surface_nodes_[static_cast<std::size_t>(i)];
    const double depth = x(node, axis_) - offset_;
    if ((s < 0 && depth > 0.0) || (s > 0 && depth < 0.0)) f(node, axis_) -= depth * k_mid;
  }
}

const std::vector<double>& Contact::moved_since_anchor(const Points& x) const {
  std::vector<double>& moved = moved_scratch_;
  // Only surface rows are read (every pair's nodes are surface nodes).
  moved.resize(static_cast<std::size_t>(num_points_));
  double max2 = 0.0;
  moved_max2_ = 0.0;
  // Without an anchor there are no pairs to skip.
  if (anchor_.rows() != num_points_) return moved;
  const std::ptrdiff_t ns = static_cast<std::ptrdiff_t>(surface_nodes_.size());
  // A maximum does not depend on the order of its terms: the same bytes for
  // any thread count. (A NaN is never the maximum: a non-finite position
  // does not call for a rebuild, and the blow-up check reports it.)
#pragma omp parallel for schedule(static) reduction(max : max2) if (ns > kMinParallelPairs)
  for (std::ptrdiff_t i = 0; i < ns; ++i) {
    const int n = surface_nodes_[static_cast<std::size_t>(i)];
    const double d2 = (x.row(n) - anchor_.row(n)).squaredNorm();
    moved[static_cast<std::size_t>(n)] = std::sqrt(d2);
    max2 = std::max(max2, d2);
  }
  moved_max2_ = max2;
  return moved;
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

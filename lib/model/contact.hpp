// Penalty self-contact between surface nodes and surface triangles, and
// Tallinen's midplane constraint for whole brains (docs/design.md section 4).
//
// Contact: every surface node is repelled by every surface triangle that does
// not contain it and is closer than hc = 0.2 a, with force
// kc a^2 (hc - d) / hc, kc = 10 K, along the separation (from the closest
// point of the triangle toward the node). The opposite force goes to the
// triangle's vertices with the barycentric weights of the closest point, so
// linear and angular momentum are conserved.
//
// Proximity lists (Verlet skin): rebuild(anchor) lists every node-triangle
// pair closer than hs = 0.6 a at the anchor. While no surface node has moved
// more than delta = 0.5 (hs - hc) from the anchor, no point of any triangle
// has moved more than delta either (it is a convex combination of its
// vertices), so a pair's distance has changed by at most 2 delta = hs - hc:
// every pair now closer than hc was closer than hs at the anchor and is in
// the list. Call needs_rebuild(x) before every add_forces(x).
//
// Cell size: the search runs at the anchor positions, so the grid only has to
// find pairs within hs there; the rebuild margin plays no part in it. Tallinen
// bins triangles by centroid and searches the 27 neighbour cells of width 8 a,
// which is correct only while hs plus the largest centroid-to-vertex distance
// stays below 8 a (growth stretches surface triangles by up to ~2.8x). Here
// each triangle is binned into every cell its bounding box overlaps and a node
// queries the cells overlapping the cube [p - hs, p + hs], which finds every
// pair for any cell width and any triangle size. The width is the larger of
// 3 hs and the mean triangle bounding-box extent: at most 8 cells per query,
// few triangles per cell (2 hs to 4 hs measured within 20% of each other).
//
// Midplane (hemispheres = 2 only): a surface node whose reference position
// lies more than 0.5 a to one side of the plane x[axis] = offset, and that is
// now on the other side, gets the force (offset - x[axis]) / hc * a^2 * K along
// the axis, which points back toward its own side. (The public Tallinen codes
// write this term with the opposite sign, i.e. pushing the node further
// across; we follow the intended restoring behaviour.)
//
// Determinism and restart: lists are sorted by node then triangle; forces are
// computed per pair (in parallel) and summed in pair order, so add_forces
// gives the same bytes for any thread count. add_forces depends only on the
// anchor of the last rebuild and on x, so rebuild(stored anchor) after a
// restart reproduces the run exactly.
#pragma once
#include <cstddef>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

class Contact {
 public:
  // surface_faces: #F x 3 outward boundary triangles, indices into the
  //   num_points mesh points;
  // a: mesh spacing, model units (> 0); bulk: K, model units (> 0);
  // hemispheres: 1 (no midplane constraint) or 2;
  // midplane_axis 0..2 and midplane_offset (model units): the plane x[axis] = offset;
  // X_reference: num_points x 3 reference positions, model units (may have
  //   0 rows when hemispheres = 1).
  // stiffness_factor: kc / K (docs/design.md section 4: 10).
  // Throws Error naming the problem for out-of-range indices or parameters.
  Contact(const Tris& surface_faces, Eigen::Index num_points, double a, double bulk,
          int hemispheres, int midplane_axis, double midplane_offset, const Points& X_reference,
          double stiffness_factor = 10.0);

  // True if there is no anchor yet or any surface node of x (#V x 3) is more
  // than 0.5 (hs - hc) from its anchor position.
  bool needs_rebuild(const Points& x) const;
  // Builds the proximity lists at anchor (#V x 3; only surface rows are read,
  // all rows are kept). Throws Error on a non-finite surface position.
  void rebuild(const Points& anchor);
  // #V x 3 positions of the last rebuild (0 rows before the first).
  const Points& anchor() const { return anchor_; }
  // ADDS contact and midplane forces at positions x (#V x 3) to f (#V x 3).
  // Deterministic for any thread count. Throws Error if x or f has the wrong
  // number of rows.
  void add_forces(const Points& x, Points& f) const;
  // Node-triangle pairs in the proximity lists.
  std::size_t pairs() const { return pair_node_.size(); }
  // Pairs currently closer than hc.
  std::size_t active_pairs(const Points& x) const;

  // Pair p is (pair_nodes()[p], pair_triangles()[p]), sorted by node, then
  // triangle; triangle ids are rows of surface_faces.
  const std::vector<int>& pair_nodes() const { return pair_node_; }
  const std::vector<int>& pair_triangles() const { return pair_tri_; }
  // Sorted distinct vertices of the surface faces.
  const std::vector<int>& surface_nodes() const { return surface_nodes_; }
  // Surface nodes currently held by the midplane constraint.
  std::size_t midplane_crossings(const Points& x) const;

  double hs() const { return hs_; }
  double hc() const { return hc_; }
  double kc() const { return kc_; }
  double rebuild_distance() const { return 0.5 * (hs_ - hc_); }

 private:
  void check_rows(const Points& m, const char* what) const;

  Tris faces_;
  Eigen::Index num_points_;
  double a_, bulk_, hs_, hc_, kc_;
  int hemispheres_, axis_;
  double offset_;
  std::vector<int> surface_nodes_;
  std::vector<signed char>
      side_;  // per surface node: -1 / +1 side of the midplane at reference, 0 none
  Points anchor_;
  std::vector<int> pair_node_, pair_tri_;
};

}  // namespace foldkit

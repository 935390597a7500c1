// Penalty self-contact between surface nodes and surface triangles, and
// Tallinen's midplane constraint for whole brains (docs/design.md section 4.7).
//
// Contact: every surface node is repelled by every surface triangle that does
// not contain it and is closer than its pair's contact distance g, with force
// kc a^2 (g - d) / hc, kc = 10 K, hc = 0.2 a, along the separation (from the
// closest point of the triangle toward the node). The opposite force goes to
// the triangle's vertices with the barycentric weights of the closest point,
// so linear and angular momentum are conserved.
//
// Rest gaps (given reference positions X): a pair already closer than hc in
// X has g = its distance in X, so the stress-free start exerts no force and
// the gap only resists further approach; other pairs have g = hc. g is a
// function of X and the pair only, so a rebuild at a stored anchor
// reproduces it. (Tallinen's push of crossed nodes along the triangle normal
// was measured and left out: docs/design.md section 4.7.)
//
// Light nodes: with node masses, a pair's stiffness kc a^2 / hc is scaled by
// min(1, m / m_ref), m the reduced mass of the node and the triangle's closest
// point, m_ref = kContactReferenceVolume rho a^3. A node of 0.002 rho a^3 (as
// on real brain meshes, whose surface is finer than a in places) would
// otherwise oscillate at omega dt = 8 and explode within a few steps.
//
// Edge-edge pairs: two surface edges sharing no vertex, closer than
// kEdgeGapFraction hc = 0.5 hc, get the same law between their closest points
// (force kc a^2 (0.5 hc - d) / hc, split linearly over the end nodes, faded
// out for near-parallel edges), because node-triangle pairs alone let two
// surfaces whose triangles are many hc wide pass edge through edge with every
// node more than hc from the other triangle (brain_simp_red at 40 GW). Edge
// pairs closer than 0.5 hc in X (fine patches of one sheet) are not listed.
//
// Proximity lists (Verlet skin): rebuild(anchor) lists every node-triangle
// pair closer than hs = 0.7 a at the anchor. While no surface node has moved
// more than delta = 0.5 (hs - hc) from the anchor, no point of any triangle
// has moved more than delta either (it is a convex combination of its
// vertices), so a pair's distance has changed by at most 2 delta = hs - hc:
// every pair now closer than hc was closer than hs at the anchor and is in
// the list. Call needs_rebuild(x) before every add_forces(x) (step_forces
// does both, and the update). The anchor
// is per node: update(x) re-anchors only the nodes that moved and re-lists
// their pairs (a folding brain moves a few nodes far and the rest little),
// leaving the lists those of rebuild() at the anchors (docs/design.md
// section 4.7, "Partial updates").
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
// Edge pairs come from the grid's join of the edge boxes grown by half the
// list radius, adjacent edges left out inside it (SpatialHash::cell_pairs;
// docs/design.md section 4.7, "Search").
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
// anchors, the reference X, the masses and x, so rebuild(stored anchors)
// after a restart reproduces the run exactly.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "mesh/edge_topology.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_triangle_distance.hpp"
#include "mesh/segment_segment_distance.hpp"

namespace foldkit {

// Reference mass of a contact pair, in units of rho a^3 (docs/design.md
// section 4.7): a pair whose reduced mass m is below it gets the penalty
// scaled by m / m_ref, so its one-step response k dt^2 / m never exceeds the
// reference pair's, 0.125 (kc / 10 K) dt_scale^2 / 0.5 = 0.25 at the defaults.
constexpr double kContactReferenceVolume = 0.5;
// Edge-edge pairs (docs/design.md section 4.7): contact distance, in units of
// hc, and the sin^2 of the angle between the edges below which the pair
// fades out linearly (near-parallel edges are held by node-triangle pairs).
constexpr double kEdgeGapFraction = 0.5;
constexpr double kEdgeParallelSin2 = 0.1;

class Contact {
 public:
  // surface_faces: #F x 3 outward boundary triangles, indices into the
  //   num_points mesh points;
  // a: mesh spacing, model units (> 0); bulk: K, model units (> 0);
  // hemispheres: 1 (no midplane constraint) or 2;
  // midplane_axis 0..2 and midplane_offset (model units): the plane x[axis] = offset;
  // X_reference: num_points x 3 reference positions, model units, for the
  //   rest gaps and sides; with any other row count (allowed only when
  //   hemispheres = 1) every pair has g = hc and no rest side.
  // stiffness_factor: kc / K (docs/design.md section 4: 10).
  // contact_distance: hc, model units; 0 (the default) is 0.2 a. The
  //   proximity skin is hs = max(0.7 a, 3.5 hc).
  // Throws Error naming the problem for out-of-range indices or parameters.
  Contact(const Tris& surface_faces, Eigen::Index num_points, double a, double bulk,
          int hemispheres, int midplane_axis, double midplane_offset, const Points& X_reference,
          double stiffness_factor = 10.0, double contact_distance = 0.0);

  // True if there is no anchor yet or any surface node of x (#V x 3) is more
  // than 0.5 (hs - hc) from its anchor position. Computes every surface
  // node's movement into the scratch that add_forces reads, so it is not
  // to be called concurrently with add_forces on one Contact.
  bool needs_rebuild(const Points& x) const;
  // Builds the proximity lists at anchor (#V x 3; only surface rows are read,
  // all rows are kept). Throws Error on a non-finite surface position.
  void rebuild(const Points& anchor);
  // Re-anchors only the surface nodes of x (#V x 3) that are more than
  // reanchor_distance() from their anchors (all of them, in a full
  // rebuild, when more than 15% did) and lists again every pair one of
  // them belongs to (as the node, a triangle's vertex or an edge's end);
  // the other pairs keep their anchor distances. A node is anchored at x,
  // or, given velocities v (#V x 3) and a velocity within 26 degrees of its
  // movement since its last anchor, ahead of x along that movement by the
  // movement but at most 0.75 reanchor_distance() (docs/design.md section
  // 4.7, "Anchor lead"). The lists are then exactly those rebuild() gives
  // at the new anchors (every node's own), so a restart from the stored
  // anchors continues with the same bytes. Call it where rebuild(x) would
  // be called, after needs_rebuild(x); without an anchor it is rebuild(x).
  // Throws as rebuild does, or on v of the wrong row count.
  void update(const Points& x, const Points* v = nullptr);
  // 0.5 rebuild_distance(): after update() every surface node is within
  // it of its anchor, so the next update is due only when one has moved
  // another half of the rebuild distance (docs/design.md section 4.7).
  double reanchor_distance() const { return 0.5 * rebuild_distance(); }
  // Surface nodes re-anchored by rebuild() and update() so far (a rebuild
  // counts them all), and the number of calls of each.
  std::size_t reanchored_nodes() const { return reanchored_; }
  std::size_t rebuilds() const { return rebuilds_; }
  std::size_t updates() const { return updates_; }
  // #V x 3 anchor positions (0 rows before the first rebuild): rebuild(a)
  // sets them to a; update() moves those of the nodes it re-anchors (ahead
  // of their positions; a full rebuild inside it, all of them).
  const Points& anchor() const { return anchor_; }
  // ADDS contact and midplane forces at positions x (#V x 3) to f (#V x 3).
  // Deterministic for any thread count. Throws Error if x or f has the wrong
  // number of rows. Not reentrant: one call at a time per Contact (scratch
  // buffers, see below).
  void add_forces(const Points& x, Points& f) const;
  // The same with every pair's stiffness scaled by min(1, m_pair / reference_mass),
  // m_pair the reduced mass 1 / (1/m_node + u^2/m_a + v^2/m_b + w^2/m_c) of
  // the node and the triangle's closest point (barycentric u, v, w), so light
  // nodes get no larger a one-step response than a pair of reference_mass.
  // mass: #V node masses (rho Vn0, positive on surface nodes); reference_mass > 0.
  void add_forces(const Points& x, Points& f, const std::vector<double>& mass,
                  double reference_mass) const;
  // A force evaluation of a time step: update(x, v) if there is no anchor
  // or needs_rebuild(x), then add_forces(x, f, mass, reference_mass), with
  // the same results (v may be null, as for update). The surface nodes'
  // movement, which the check and the skip tests of add_forces both need,
  // is computed once when no update is due (one pass over the surface
  // instead of two).
  void step_forces(const Points& x, const Points* v, Points& f, const std::vector<double>& mass,
                   double reference_mass);
  // Node-triangle pairs in the proximity lists.
  std::size_t pairs() const { return pair_node_.size(); }
  // Pairs currently closer than hc (whether loaded or not).
  std::size_t active_pairs(const Points& x) const;
  // Pairs currently exerting a force: closer than their rest gap.
  std::size_t loaded_pairs(const Points& x) const;
  // Per pair (same order as pair_nodes()): its contact distance g, hc or the
  // smaller distance at the reference positions.
  const std::vector<double>& rest_gaps() const { return rest_gap_; }

  // Pair p is (pair_nodes()[p], pair_triangles()[p]), sorted by node, then
  // triangle; triangle ids are rows of surface_faces.
  const std::vector<int>& pair_nodes() const { return pair_node_; }
  const std::vector<int>& pair_triangles() const { return pair_tri_; }

  // Edge-edge pairs (docs/design.md section 4.7): surface edges #E x 2
  // (vertex ids, smaller first, rows sorted); pair q is (edge_pair_first()[q],
  // edge_pair_second()[q]), rows of surface_edges(), first < second, sorted,
  // the two edges sharing no vertex, closer than hs at the anchor and not
  // closer than edge_gap() in the reference positions (a fine patch).
  const Edges& surface_edges() const { return edges_; }
  std::size_t edge_pairs() const { return edge_first_.size(); }
  const std::vector<int>& edge_pair_first() const { return edge_first_; }
  const std::vector<int>& edge_pair_second() const { return edge_second_; }
  // Edge pairs currently closer than their rest gap (exerting a force).
  std::size_t loaded_edge_pairs(const Points& x) const;
  // Sorted distinct vertices of the surface faces.
  const std::vector<int>& surface_nodes() const { return surface_nodes_; }
  // Surface nodes currently held by the midplane constraint.
  std::size_t midplane_crossings(const Points& x) const;

  double hs() const { return hs_; }
  double hc() const { return hc_; }
  double kc() const { return kc_; }
  double rebuild_distance() const { return 0.5 * (hs_ - hc_); }
  // Contact distance of the edge-edge pairs, kEdgeGapFraction hc.
  double edge_gap() const { return kEdgeGapFraction * hc_; }
  // Radius of the edge-pair lists: edge_gap() + (hs - hc), the smallest
  // that still holds every edge pair closer than edge_gap() until the next
  // rebuild (each of the four end nodes moves at most rebuild_distance()).
  double edge_list_radius() const { return edge_gap() + (hs_ - hc_); }

 private:
  struct PairLaw {
    ClosestPoint cp;
    Eigen::Vector3d dir;  // unit direction of the force on the node
    double depth;         // penetration: force = stiffness * depth * dir
    bool active;
  };
  PairLaw pair_law(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c, double rest_gap) const;
  struct EdgeLaw {
    SegmentClosest sc;
    Eigen::Vector3d dir;  // unit direction of the force on the first edge
    double depth;
    bool active;
  };
  EdgeLaw edge_law(const Points& x, int first, int second) const;
  // Node-triangle pairs of update(): those of the nodes in `moved` (sorted
  // surface node ids) and of the triangles with a vertex in it, at anchor.
  void relist_node_pairs(const Points& anchor, const std::vector<char>& is_moved,
                         const std::vector<int>& moved);
  void relist_edge_pairs(const Points& anchor, const std::vector<char>& is_moved);
  // Both of the above at anchor_, side by side on two threads.
  void relist(const std::vector<char>& is_moved, const std::vector<int>& moved);
  // moved: moved_since_anchor(x), computed by the caller.
  void add_forces(const Points& x, Points& f, const double* mass, double reference_mass,
                  const std::vector<double>& moved) const;
  void check_masses(const std::vector<double>& mass, double reference_mass) const;
  void check_rows(const Points& m, const char* what) const;
  // #V: distance of each surface node of x from its anchor position (other
  // rows unspecified; nothing before the first rebuild, when there are no
  // pairs), and the largest square of them in moved_max2_ (the check of
  // needs_rebuild, which leaves them there). Returns moved_scratch_.
  const std::vector<double>& moved_since_anchor(const Points& x) const;
  // A listed pair with what the skip tests of add_forces read, packed so
  // that they scan memory in order: its distance at the anchor, its nodes
  // (node-triangle: node, then the triangle's three; edge pair: the first
  // edge's two, then the second's) and the unit direction at the anchor
  // from the second part's closest point to the first's (triangle to node,
  // second edge to first), or zero where the two touch (distance at most
  // 1e-6 hc): the axis of the separation test (docs/design.md section 4.7,
  // "Cost"). Single precision, 32 bytes: the distance rounded down (so
  // the tests that subtract movements from it stay on the safe side), the
  // direction's rounding allowed for by its test.
  struct NearPair {
    float distance;
    int nodes[4];
    float dir[3];
  };
  // The direction of NearPair from a difference d of closest points at
  // distance |d|.
  void near_direction(const Eigen::Vector3d& d, double distance, float dir[3]) const;
  // Node-triangle pair closer than hc in the reference positions, and its
  // distance there (its rest gap); ordered by (node, tri).
  struct RestPair {
    int node, tri;
    double distance;
    bool operator<(const RestPair& o) const {
      return node < o.node || (node == o.node && tri < o.tri);
    }
  };
  // Fills rest_pairs_ and rest_edge_pairs_ from reference_ (constructor).
  void find_rest_pairs();
  struct PairForce {
    Eigen::Vector3d f;  // force on the node; the triangle gets -f split by u, v, w
    double u, v, w;
  };
  // Force on the first edge, split (1 - s, s); the second gets -f by (1 - t, t).
  struct EdgePairForce {
    Eigen::Vector3d f;
    double s, t;
  };

  Tris faces_;
  Eigen::Index num_points_;
  double a_, bulk_, hs_, hc_, kc_;
  int hemispheres_, axis_;
  double offset_;
  std::vector<int> surface_nodes_;
  std::vector<signed char>
      side_;          // per surface node: -1 / +1 side of the midplane at reference, 0 none
  Points reference_;  // #V x 3 reference positions, or 0 rows (no rest gaps)
  Points anchor_;
  std::vector<int> pair_node_, pair_tri_;
  std::vector<double> rest_gap_;
  Edges edges_;
  std::vector<int> edge_first_, edge_second_;
  // Per-call scratch of add_forces, kept so that a step allocates and zeroes
  // nothing (the edge pairs of a folded brain are megabytes): add_forces is
  // therefore not to be called concurrently on one Contact.
  mutable std::vector<PairForce> pair_scratch_;
  mutable std::vector<EdgePairForce> edge_scratch_;
  mutable std::vector<double> moved_scratch_;
  mutable double moved_max2_ = 0.0;
  mutable std::vector<int> hit_scratch_;
  mutable std::vector<char> active_scratch_;  // per pair: its result written
  // The boxes at the anchors of the surface triangles (tri_boxes_) and
  // edges (edge_boxes_), kept between list events: an update recomputes
  // those with a re-anchored vertex only (the others' anchors, and so their
  // bytes, are unchanged). rec packs each box with its vertices in one
  // 64-byte record: a candidate test reads one cache line.
  struct alignas(64) CellRecord {
    double lo[3], hi[3];
    int v[3];  // the vertices (an edge's third is -1)
  };
  struct AnchorBoxes {
    Points lo, hi;    // #C x 3
    Points glo, ghi;  // #C x 3, grown by the join's half radius (edges; empty for triangles)
    std::vector<CellRecord> rec;
  };
  AnchorBoxes tri_boxes_, edge_boxes_;
  // Pairs touching at rest (reference positions), found once: node-triangle
  // pairs closer than hc with their distance, sorted; edge pairs (rows of
  // edges_, first < second) closer than edge_gap(), sorted.
  std::vector<RestPair> rest_pairs_;
  std::vector<std::pair<int, int>> rest_edge_pairs_;
  // Per pair, in pair order: its anchor distance and nodes, for the skip
  // test of add_forces.
  std::vector<NearPair> pair_near_, edge_near_;
  std::size_t reanchored_ = 0, rebuilds_ = 0, updates_ = 0;
};

}  // namespace foldkit

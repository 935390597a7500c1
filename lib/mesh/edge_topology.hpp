// Edge topology of a triangle list: its undirected edges, the triangles on
// each edge, whether they agree in orientation, and the edge-connected
// components of triangles. The one primitive behind every closedness,
// manifoldness and connectivity check of a surface (check_closed_surface,
// surface_check, surface_stats, boundary_edge_count, prepare_state); which
// checker needs which property, and why, is in docs/design.md section 5.3.
//
// Terms: triangle f has the three half-edges F(f,k) -> F(f,(k+1)%3),
// k = 0, 1, 2. An edge is an unordered vertex pair {a, b} used by at least
// one half-edge; its incidence is the number of half-edges on it: 1 =
// boundary edge, 2 = manifold edge, more = non-manifold edge. A manifold
// edge is oriented when its two triangles traverse it in opposite
// directions (as on a consistently oriented surface).
//
// Cost: one counting sort of the 3 #F half-edges by their lower vertex, then
// a sort by the upper vertex within each vertex's bucket (insertion sort for
// the usual handful of entries, O(d log d) at a vertex of degree d): O(#F +
// #V) time and memory on meshes of bounded degree. No hashing and no
// comparison sort of the whole list, so it is fast and the result is fully
// deterministic. Indices are int: up to ~350 million triangles.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

// #E by 2 vertex pairs, edges(e, 0) <= edges(e, 1) (equal only for the
// degenerate edge of a triangle that repeats a vertex), rows in
// lexicographic order.
using Edges = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;

struct EdgeTopology {
  // 1 + the largest vertex index in F (0 for no triangles): the length of
  // vertex-indexed arrays built from this topology (vertex_fans).
  int num_vertices = 0;
  // Distinct vertex indices used by F.
  long long used_vertices = 0;

  Edges edges;  // #E by 2, see above

  // Half-edges per edge, CSR: edge e owns slots offset[e] .. offset[e+1]-1
  // of `face`, `local` and `forward` (offset has #E + 1 entries, the slot
  // arrays 3 #F). Within an edge the slots are in ascending (face, k)
  // order, so a triangle that repeats a vertex may appear twice.
  std::vector<int> offset;
  std::vector<int> face;      // triangle of the half-edge (row of F)
  std::vector<char> local;    // k: the half-edge is F(face,k) -> F(face,(k+1)%3)
  std::vector<char> forward;  // 1 if it runs from edges(e,0) to edges(e,1)

  // #E: 1 for a boundary edge and for an oriented manifold edge; 0 for a
  // manifold edge both triangles traverse the same way (one of them is
  // flipped) and for every non-manifold edge (no orientation can agree).
  std::vector<char> agree;

  long long boundary = 0;     // edges with incidence 1
  long long manifold = 0;     // edges with incidence 2
  long long nonmanifold = 0;  // edges with incidence > 2
  long long misoriented = 0;  // manifold edges with agree = 0

  // Components of triangles connected through shared edges (any incidence
  // >= 2, non-manifold included): component[f] for each row of F (#F), the
  // components numbered 0, 1, ... in the order of their lowest triangle;
  // component_size[c] triangles in component c.
  std::vector<int> component;
  std::vector<long long> component_size;

  Eigen::Index num_edges() const { return edges.rows(); }
  int incidence(Eigen::Index e) const { return offset[e + 1] - offset[e]; }
  Eigen::Index num_components() const { return static_cast<Eigen::Index>(component_size.size()); }
};

// F #F by 3 triangles (0-based). Throws Error naming the first triangle with
// a negative vertex index; the upper bound is the caller's to check (indices
// past the vertex list only enlarge num_vertices).
EdgeTopology edge_topology(const Tris& F);

// Number of triangle fans at each vertex (#num_vertices): the triangles
// around vertex v, grouped by sharing an edge incident to v. 1 at a
// manifold vertex (its triangles form one disc, or one half-disc on a
// boundary), 0 at a vertex no triangle uses, > 1 where separate fans touch
// at one vertex (a non-manifold "bowtie" vertex). One union-find over the 3
// #F triangle corners, O(#F) given the topology. Meant for triangles that
// do not repeat a vertex (such a triangle's corners at that vertex count as
// separate fans unless an edge joins them).
//   F     the triangles `topo` was built from
std::vector<int> vertex_fans(const Tris& F, const EdgeTopology& topo);

}  // namespace foldkit

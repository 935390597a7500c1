// Checks that a triangle surface is a closed, connected 2-manifold without
// degenerate parts, which the spectral analysis (spangy) requires: the
// Laplace-Beltrami spectrum of an open surface depends on the boundary
// condition (the FEM matrices silently impose Neumann), a non-manifold edge
// or vertex has no well-defined tangent plane or cotangent weights, each
// further component adds a zero eigenvalue so lambda_1 and the band
// definition (band k from lambda_1 4^(k-1)) break, and a zero-area triangle
// or unused vertex makes the mass matrix singular. Orientation is not
// checked here: the mean curvature needs it, and read_mesh has already
// made every component consistent and outward (mesh/orientation.hpp). Steps, in order, each
// throwing at its first failure: indices, degenerate triangles, duplicate
// vertices, unused vertices, edges, components, vertex fans; edges,
// components and fans come from mesh/edge_topology.hpp. docs/design.md
// section 5.3.
#pragma once
#include "mesh/mesh.hpp"

namespace foldkit {

// Inputs:
//   V  #V by 3 vertex positions
//   F  #F by 3 triangles (0-based)
// Throws Error naming the first problem found and a few offending elements:
// no triangles, an index out of range, a triangle repeating a vertex or with
// zero area (below 1e-12 times the mean triangle area), duplicate vertices
// (used vertices with identical coordinates: the message names a pair and
// the position and asks to merge them), vertices used by no triangle (named
// with the used vertex they copy, if any; never dropped silently), boundary
// edges (used by one triangle; the message adds boundary vertices that lie
// within 1e-6 of the bounding-box diagonal of each other, i.e. copies that
// differ by rounding), non-manifold edges (more than two), non-manifold
// vertices (triangle fan not a single disc), more than one connected
// component.
void surface_check(const Points& V, const Tris& F);

}  // namespace foldkit

// Per-vertex mean curvature of a triangle surface as slam computes it
// (slam.curvature.curvatures_and_derivatives, after Rusinkiewicz 2004), so
// that spectra are comparable with the literature (docs/design.md section 5).
#pragma once
#include <Eigen/Core>

#include "mesh/mesh.hpp"

namespace foldkit {

// Inputs:
//   V  #V by 3 vertex positions (mm, say)
//   F  #F by 3 triangles, consistently and outward oriented
// Output: #V mean curvature H = (k1 + k2)/2 in 1/length, positive on convex
// (gyral) parts: a sphere of radius R gives +1/R.
//
// Vertex normals: unit face normals weighted by face area over the squared
// lengths of the two edges meeting at the vertex (Max 1999). Per face, the
// second fundamental form is the least-squares fit to the differences of
// vertex normals along the three edges, in a face frame; each vertex
// accumulates it with weight corner area / vertex area (Meyer et al. 2002
// mixed Voronoi areas). H only needs the trace, which the rotation into the
// vertex frame preserves, so no vertex frame is built.
Eigen::VectorXd mean_curvature(const Points& V, const Tris& F);

// #V by 3 unit vertex normals (Max 1999 weights), as used above.
Eigen::MatrixX3d vertex_normals_max(const Points& V, const Tris& F);

}  // namespace foldkit

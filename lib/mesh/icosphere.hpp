// Subdivided icosahedron: a closed triangle surface close to a sphere, used as
// a test mesh with known Laplace-Beltrami spectrum (l(l+1)/R^2, multiplicity
// 2l+1 in the limit) and known mean curvature (1/R).
#pragma once
#include "mesh/mesh.hpp"

namespace foldkit {

// Icosahedron, subdivided `subdivisions` times (each triangle split into four
// at edge midpoints, then every vertex projected back onto the sphere).
// Output: a surface Mesh with
//   points  #V by 3 vertex positions on the sphere of `radius` centred at 0,
//           #V = 10 * 4^subdivisions + 2,
//   cells   #F by 3 triangles, counter-clockwise seen from outside (outward),
//           #F = 20 * 4^subdivisions.
// Deterministic: the same subdivisions give the same vertex order.
Mesh icosphere(int subdivisions, double radius = 1.0);

}  // namespace foldkit

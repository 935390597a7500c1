// Analytic test shapes as in-memory meshes, for property tests of measures
// (GI, area, volume, zoom). Not used by the tools.
#pragma once
#include <functional>

#include "mesh/mesh.hpp"

namespace foldkit {

// Unit sphere from an icosahedron whose faces are split into level^2
// triangles (level >= 1), vertices projected onto the sphere. Outward
// oriented, closed, 10 level^2 + 2 vertices, 20 level^2 triangles.
// Typical edge length ~ 1.1 / level.
Mesh test_geodesic_sphere(int level);

// UV sphere of radius 1: `rings` >= 2 latitude bands, `segments` >= 3
// longitudes, poles as single vertices. Outward oriented, closed.
Mesh test_uv_sphere(int rings, int segments);

// Maps every vertex of a sphere mesh (unit radius) to the radial surface
// r(theta, phi) = radius(theta, phi) along its direction; theta in [0, pi]
// from +z, phi in (-pi, pi] from +x.
Mesh test_radial_surface(const Mesh& unit_sphere,
                         const std::function<double(double theta, double phi)>& radius);

// Scales every vertex by (a, b, c): a sphere becomes the ellipsoid with those
// semi-axes.
Mesh test_scaled(const Mesh& m, double a, double b, double c);

// An icosphere (mesh/icosphere.hpp) of `subdivisions` made an ellipsoid
// (semi-axes 1.3, 0.9, 0.8) with a smooth bump: a closed surface without
// symmetry, so its Laplace-Beltrami eigenvalues are simple (spectral tests).
Mesh test_generic_surface(int subdivisions);

// Tetrahedral box [x0, x1] x [y0, y1] x [z0, z1] of nx x ny x nz cubes, each
// split into 6 positive tets (Kuhn), so the boundary is conforming.
Mesh test_tet_box(int nx, int ny, int nz, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

}  // namespace foldkit

// Area of the convex hull of a point set (CGAL convex_hull_3 with exact
// predicates; CGAL stays inside convex_hull_area.cpp).
#pragma once
#include "mesh/mesh.hpp"

namespace foldkit {

struct ConvexHullArea {
  double area = 0.0;  // L^2 (units of the points squared)
  long long hull_vertices = 0;
  long long hull_faces = 0;  // triangles of the hull
};

// points  #V x 3 positions (any length unit L), all finite.
// Throws Error for fewer than 4 points, for points that all coincide, are
// collinear or coplanar (each named: the hull has no interior, a GI would be
// meaningless), and for a zero or non-finite hull area (underflow or
// overflow of the squared lengths). Duplicated points are allowed.
ConvexHullArea convex_hull_area(const Points& points);

}  // namespace foldkit

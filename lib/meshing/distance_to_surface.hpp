// Distance of every node of a mesh to its surface (docs/design.md section 4).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

enum class DistanceMethod {
  Triangle,  // distance to the nearest surface triangle (default, exact)
  Node,      // distance to the nearest surface node (Tallinen's public code)
};
DistanceMethod parse_distance_method(const std::string& name);  // "triangle" | "node"
std::string to_string(DistanceMethod m);

// V  #V by 3 node positions
// F  #F by 3 surface triangles (indices into V)
// y  #V distances (units of V); exactly 0 on nodes used by F
// nearest_surface_node  #V index (into V) of the surface node closest to
//    each node (itself for surface nodes); ties go to the lower index
//    as far as the k-d tree resolves them deterministically.
// Deterministic for any thread count.
void distance_to_surface(const Points& V, const Tris& F, DistanceMethod method, Eigen::VectorXd& y,
                         std::vector<int>& nearest_surface_node);

}  // namespace foldkit

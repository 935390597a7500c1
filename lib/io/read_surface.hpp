// Reads a triangle surface for a measuring tool: any registered format ('-'
// = stdin), refusing a tetrahedral mesh with the hint to extract its surface
// first.
#pragma once
#include <string>

#include "mesh/mesh.hpp"

namespace foldkit {

// Returns the mesh at path (cells #C by 3, vertex indices); `source` receives
// the name used in messages ("stdin" for '-'). Throws Error naming the file
// when it holds tetrahedra.
Mesh read_surface(const std::string& path, std::string* source = nullptr);

}  // namespace foldkit

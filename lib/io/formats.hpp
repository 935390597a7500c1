// The format descriptors the registry in mesh_io.cpp lists, one file each
// (format_vtu.cpp, format_vtk.cpp, ...).
#pragma once
#include "io/mesh_io.hpp"

namespace foldkit {
const MeshFormat& vtu_format();
const MeshFormat& vtk_format();
const MeshFormat& gifti_format();
const MeshFormat& netgen_format();
const MeshFormat& stl_format();
const MeshFormat& off_format();
}  // namespace foldkit

// The format descriptors the registry in mesh_io.cpp lists, one file each
// (format_vtu.cpp, format_vtk.cpp, ...).
//
// The GIFTI parts (.surf.gii geometry, .shape.gii scalar measures,
// .label.gii labels, docs/design.md section 3.2) read as .gii does and write
// only their part; they are chosen by the double extension, never sniffed,
// so they are not in mesh_formats(). FreeSurfer surfaces have no extension
// and are recognised by their magic bytes.
#pragma once
#include "io/mesh_io.hpp"

namespace foldkit {
const MeshFormat& vtu_format();
const MeshFormat& vtk_format();
const MeshFormat& gifti_format();
const MeshFormat& gifti_surface_format();  // .surf.gii
const MeshFormat& gifti_shape_format();    // .shape.gii
const MeshFormat& gifti_label_format();    // .label.gii
const MeshFormat& freesurfer_format();     // lh.white, lh.pial, ...
const MeshFormat& netgen_format();
const MeshFormat& stl_format();
const MeshFormat& off_format();
}  // namespace foldkit

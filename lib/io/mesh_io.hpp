// Reading and writing meshes: one registry of formats, chosen by extension
// (or, for "-" = stdin, by sniffing the content).
//
// Formats: .vtu (VTK XML, binary base64 + zlib, UInt64 headers; ASCII read),
// .vtk (legacy ASCII/binary, UNSTRUCTURED_GRID and POLYDATA), .gii (GIFTI
// surfaces; .surf.gii, .shape.gii and .label.gii write one part each, as
// Workbench wants them), .mesh (Netgen/Tallinen text), .stl (ASCII/binary),
// .off, and FreeSurfer binary surfaces (lh.white, ...: read when a file's
// extension is unknown and its magic bytes match; written with --format
// freesurfer).
#pragma once
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

struct MeshFormat {
  std::string name;                     // "vtu"
  std::vector<std::string> extensions;  // {".vtu"}
  bool reads_tets, writes_tets;         // what the format can hold
  // True when the first bytes of a stream look like this format.
  bool (*sniff)(std::string_view head);
  // Parse a whole file held in memory. `source` names it in error messages.
  Mesh (*read)(const std::string& bytes, const std::string& source);
  // Serialise; throws Error if the mesh cannot be held (e.g. tets in STL).
  void (*write)(const Mesh& mesh, std::ostream& out);
};

// Every registered format, in sniffing order.
const std::vector<const MeshFormat*>& mesh_formats();
// Format by name ("vtu") or extension (".vtu"); nullptr if unknown.
const MeshFormat* find_format(const std::string& name_or_extension);
// Format for a path by its extension; throws Error listing known extensions.
const MeshFormat& format_for_path(const std::string& path);

// Reads a mesh ("-" = stdin, format sniffed). Validates indices and finite
// values, and repairs orientation (positive tets; surfaces consistently and
// outward oriented). Errors name the file.
Mesh read_mesh(const std::string& path);

// The file as stored: parsed, but neither validated nor re-oriented (for
// tools that compare exactly what another tool wrote, e.g. mesh-diff).
Mesh read_mesh_as_stored(const std::string& path);

// Writes atomically. `format` empty: by extension of `path`, or vtu for "-".
void write_mesh(const Mesh& mesh, const std::string& path, const std::string& format = "");

}  // namespace foldkit

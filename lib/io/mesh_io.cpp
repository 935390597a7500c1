#include "io/mesh_io.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/formats.hpp"
#include "mesh/orientation.hpp"

namespace foldkit {

const std::vector<const MeshFormat*>& mesh_formats() {
  // Sniffing order: the most specific signatures first.
  static const std::vector<const MeshFormat*> all = {
      &vtu_format(), &gifti_format(), &freesurfer_format(), &vtk_format(),
      &off_format(), &stl_format(),   &netgen_format()};
  return all;
}

namespace {
// Formats chosen by a double extension, looked at before the last one.
const std::vector<const MeshFormat*>& part_formats() {
  static const std::vector<const MeshFormat*> all = {&gifti_surface_format(), &gifti_shape_format(),
                                                     &gifti_label_format()};
  return all;
}
}  // namespace

namespace {
std::string extension_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}
std::string known_extensions() {
  std::string s;
  for (const auto* f : mesh_formats())
    for (const auto& e : f->extensions) s += (s.empty() ? "" : " ") + e;
  for (const auto* f : part_formats())
    for (const auto& e : f->extensions) s += " " + e;
  return s;
}
// An existing file that is not a regular one (/dev/null, a FIFO): outputs
// are written through to it (docs/design.md section 2.4).
bool is_special_file(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}
std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
// The part format whose double extension ends the path, if any.
const MeshFormat* part_format_for(const std::string& path) {
  const std::string p = lowercase(path);
  for (const auto* f : part_formats())
    for (const auto& e : f->extensions)
      if (p.size() > e.size() && p.compare(p.size() - e.size(), e.size(), e) == 0 &&
          p[p.size() - e.size() - 1] != '/')
        return f;
  return nullptr;
}
}  // namespace

const MeshFormat* find_format(const std::string& key) {
  for (const auto* f : part_formats()) {
    if (f->name == key) return f;
    for (const auto& e : f->extensions)
      if (e == key) return f;
  }
  for (const auto* f : mesh_formats()) {
    if (f->name == key) return f;
    for (const auto& e : f->extensions)
      if (e == key) return f;
  }
  return nullptr;
}

const MeshFormat& format_for_path(const std::string& path) {
  if (const MeshFormat* part = part_format_for(path)) return *part;
  const MeshFormat* f = find_format(extension_of(path));
  if (!f)
    throw Error("'" + path + "': unknown file extension '" + extension_of(path) +
                "' (known: " + known_extensions() + ")");
  return *f;
}

Mesh read_mesh_as_stored(const std::string& path) {
  return with_context("reading " + (path == "-" ? std::string("stdin") : path), [&] {
    std::string bytes = read_file(path);
    const MeshFormat* fmt = nullptr;
    if (path == "-") {
      std::string_view head(bytes.data(), std::min<std::size_t>(bytes.size(), 4096));
      for (const auto* f : mesh_formats())
        if (f->sniff(head)) {
          fmt = f;
          break;
        }
      if (!fmt) throw Error("cannot recognise the format of the data on stdin");
    } else if (part_format_for(path) || find_format(extension_of(path))) {
      fmt = &format_for_path(path);
    } else if (freesurfer_format().sniff(bytes)) {
      fmt = &freesurfer_format();  // lh.white, lh.pial: no extension of their own
    } else {
      fmt = &format_for_path(path);  // the unknown-extension error
    }
    if (bytes.empty()) throw Error("file is empty");
    return fmt->read(bytes, path == "-" ? "stdin" : path);
  });
}

Mesh read_mesh(const std::string& path) {
  Mesh m = read_mesh_as_stored(path);
  with_context("reading " + (path == "-" ? std::string("stdin") : path), [&] {
    validate(m);
    repair_orientation(m);
  });
  return m;
}

void write_mesh(const Mesh& mesh, const std::string& path, const std::string& format) {
  with_context("writing " + (path == "-" ? std::string("stdout") : path), [&] {
    const MeshFormat* fmt = nullptr;
    if (!format.empty()) {
      fmt = find_format(format);
      if (!fmt) throw Error("unknown format '" + format + "' (known: " + known_extensions() + ")");
    } else if (path == "-" || (!part_format_for(path) && !find_format(extension_of(path)) &&
                               is_special_file(path))) {
      fmt = &vtu_format();  // stdout, /dev/null, a FIFO: no extension to go by
    } else {
      fmt = &format_for_path(path);
    }
    if (mesh.is_tet() && !fmt->writes_tets)
      throw Error("format '" + fmt->name + "' cannot hold a tetrahedral mesh");
    AtomicFile out(path);
    fmt->write(mesh, out.stream());
    out.commit();
  });
}

}  // namespace foldkit

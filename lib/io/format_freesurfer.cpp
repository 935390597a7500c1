// FreeSurfer binary triangle surfaces (lh.white, lh.pial, rh.sphere, ...).
//
// Layout (FreeSurfer's TRIANGLE_FILE_MAGIC_NUMBER file, as mris_write and
// nibabel.freesurfer.write_geometry produce it): the 3 bytes FF FF FE, a
// comment line ending in "\n" and usually a second "\n", int32 #V, int32 #F,
// #V x 3 float32 coordinates (mm), #F x 3 int32 0-based vertex indices, all
// big-endian; an optional trailer (volume geometry, tags) follows and is
// ignored. Little-endian files are accepted too: their magic reads FE FF FF,
// which no big-endian file can start with. The file has no extension of its
// own: mesh_io recognises it by the magic.
//
// Reader: the structure (AnatomicalStructurePrimary/Secondary, GeometricType,
// docs/design.md section 3.2) is guessed from FreeSurfer's file names:
// "lh." / "rh." prefix, and the surface name after it (white, pial, ...).
// Writer: big-endian, comment "created by foldkit" and a blank line, no
// trailer (so the bytes depend only on the mesh); coordinates as float32.
// Surfaces only; point, cell and field data have no place in the file.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "core/text_tokens.hpp"
#include "io/formats.hpp"

static_assert(std::endian::native == std::endian::little, "foldkit assumes a little-endian host");

namespace foldkit {
namespace {

bool big_endian_magic(std::string_view h) {
  return h.size() >= 3 && static_cast<unsigned char>(h[0]) == 0xFF &&
         static_cast<unsigned char>(h[1]) == 0xFF && static_cast<unsigned char>(h[2]) == 0xFE;
}
bool little_endian_magic(std::string_view h) {
  return h.size() >= 3 && static_cast<unsigned char>(h[0]) == 0xFE &&
         static_cast<unsigned char>(h[1]) == 0xFF && static_cast<unsigned char>(h[2]) == 0xFF;
}

bool sniff(std::string_view head) {
  return big_endian_magic(head) || little_endian_magic(head);
}

template <class T>
T load(const std::string& b, std::size_t at, bool swap) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, b.data() + at, sizeof(T));
  if (swap) std::reverse(raw, raw + sizeof(T));
  T v;
  std::memcpy(&v, raw, sizeof(T));
  return v;
}

// The structure entries a FreeSurfer file name implies ("lh.pial" ->
// CortexLeft, Pial, Anatomical); nothing for names it does not follow.
void structure_from_name(const std::string& source, Mesh& m) {
  const auto slash = source.find_last_of('/');
  const std::string base = slash == std::string::npos ? source : source.substr(slash + 1);
  if (base.rfind("lh.", 0) == 0) m.metadata["AnatomicalStructurePrimary"] = "CortexLeft";
  if (base.rfind("rh.", 0) == 0) m.metadata["AnatomicalStructurePrimary"] = "CortexRight";
  if (base.size() < 4 || (base.rfind("lh.", 0) != 0 && base.rfind("rh.", 0) != 0)) return;
  const std::string surf = base.substr(3);
  struct Kind {
    const char *name, *secondary, *geometric;
  };
  static const Kind kinds[] = {{"white", "GrayWhite", "Anatomical"},
                               {"pial", "Pial", "Anatomical"},
                               {"midthickness", "MidThickness", "Anatomical"},
                               {"graymid", "MidThickness", "Anatomical"},
                               {"smoothwm", "GrayWhite", "Reconstruction"},
                               {"orig", "GrayWhite", "Reconstruction"},
                               {"inflated", nullptr, "Inflated"},
                               {"sphere", nullptr, "Spherical"}};
  for (const Kind& k : kinds)
    if (surf == k.name) {
      if (k.secondary) m.metadata["AnatomicalStructureSecondary"] = k.secondary;
      m.metadata["GeometricType"] = k.geometric;
    }
}

Mesh read(const std::string& b, const std::string& source) {
  const bool le = little_endian_magic(b);
  if (!le && !big_endian_magic(b))
    throw Error("not a FreeSurfer triangle surface (magic bytes FF FF FE missing)");
  const bool swap = !le;
  // Comment line, then an optional blank line (nibabel's reading).
  std::size_t at = b.find('\n', 3);
  if (at == std::string::npos || at > 3 + 4096)
    throw Error("FreeSurfer surface: no end to the comment line after the magic bytes");
  ++at;
  if (at < b.size() && b[at] == '\n') ++at;
  if (b.size() < at + 8) throw Error("FreeSurfer surface: truncated before the counts");
  const std::int32_t nv = load<std::int32_t>(b, at, swap);
  const std::int32_t nf = load<std::int32_t>(b, at + 4, swap);
  at += 8;
  if (nv < 0 || nf < 0)
    throw Error("FreeSurfer surface: negative counts (" + std::to_string(nv) + " vertices, " +
                std::to_string(nf) + " faces)");
  const std::size_t need = (static_cast<std::size_t>(nv) + static_cast<std::size_t>(nf)) * 12;
  if (b.size() - at < need)
    throw Error("FreeSurfer surface: truncated: " + std::to_string(nv) + " vertices and " +
                std::to_string(nf) + " faces need " + std::to_string(need) + " bytes, " +
                std::to_string(b.size() - at) + " follow the counts");
  Mesh m;
  m.points.resize(nv, 3);
  for (std::int32_t i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) {
      const float x = load<float>(b, at + (static_cast<std::size_t>(i) * 3 + k) * 4, swap);
      if (!std::isfinite(x))
        throw Error("FreeSurfer surface: vertex " + std::to_string(i) +
                    " has a non-finite coordinate");
      m.points(i, k) = x;
    }
  at += static_cast<std::size_t>(nv) * 12;
  m.cells.resize(nf, 3);
  for (std::int32_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t v =
          load<std::int32_t>(b, at + (static_cast<std::size_t>(f) * 3 + k) * 4, swap);
      if (v < 0 || v >= nv)
        throw Error("FreeSurfer surface: face " + std::to_string(f) + " refers to vertex " +
                    std::to_string(v) + ", out of range [0, " + std::to_string(nv) + ")");
      m.cells(f, k) = v;
    }
  structure_from_name(source, m);
  return m;
}

void put_be32(std::string& out, std::uint32_t u) {
  for (int s = 24; s >= 0; s -= 8) out += static_cast<char>((u >> s) & 0xFF);
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (!m.is_surface() && m.num_cells() > 0) throw Error("FreeSurfer surfaces hold triangles only");
  if (m.num_points() > std::numeric_limits<std::int32_t>::max() ||
      m.num_cells() > std::numeric_limits<std::int32_t>::max())
    throw Error("too many vertices or faces for a FreeSurfer surface");
  std::string out = "\xFF\xFF\xFE";
  out += "created by foldkit\n\n";
  put_be32(out, static_cast<std::uint32_t>(m.num_points()));
  put_be32(out, static_cast<std::uint32_t>(m.num_cells()));
  for (Eigen::Index i = 0; i < m.num_points(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = m.points(i, k);
      if (std::fabs(x) > std::numeric_limits<float>::max())
        throw Error("vertex " + std::to_string(i) + ": coordinate " + format_number(x) +
                    " does not fit in float32");
      put_be32(out, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
    }
  for (Eigen::Index f = 0; f < m.num_cells(); ++f)
    for (int k = 0; k < 3; ++k) put_be32(out, static_cast<std::uint32_t>(m.cells(f, k)));
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace

const MeshFormat& freesurfer_format() {
  static const MeshFormat f{"freesurfer", {}, false, false, sniff, read, write};
  return f;
}

}  // namespace foldkit

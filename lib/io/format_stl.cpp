// STL (.stl), ASCII and binary.
//
// Reader: binary when the size is 84 + 50 * (count in the header), else ASCII
// ("solid ... facet normal ... outer loop vertex x y z ..."). Vertices with
// exactly equal coordinates are merged, numbered in order of first
// appearance, so the result is deterministic. Normals in the file are
// ignored (orientation comes from the vertex order and is repaired on read).
//
// Writer: binary, float32 coordinates, unit normals from the vertex order,
// an 80-byte header "foldkit binary STL" padded with zeros. Triangle surfaces
// only; point, cell and field data have no place in STL and are not written.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "core/text_tokens.hpp"
#include "io/formats.hpp"

static_assert(std::endian::native == std::endian::little, "foldkit assumes a little-endian host");

namespace foldkit {
namespace {

class VertexMerger {
 public:
  int add(const std::array<double, 3>& p) {
    auto [it, inserted] = index_.emplace(p, static_cast<int>(points_.size()));
    if (inserted) points_.push_back(p);
    return it->second;
  }
  Mesh finish(const std::vector<std::array<int, 3>>& tris) const {
    Mesh m;
    m.points.resize(static_cast<Eigen::Index>(points_.size()), 3);
    for (std::size_t i = 0; i < points_.size(); ++i)
      for (int k = 0; k < 3; ++k) m.points(static_cast<Eigen::Index>(i), k) = points_[i][k];
    m.cells.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (std::size_t f = 0; f < tris.size(); ++f)
      for (int k = 0; k < 3; ++k) m.cells(static_cast<Eigen::Index>(f), k) = tris[f][k];
    return m;
  }

 private:
  std::map<std::array<double, 3>, int> index_;
  std::vector<std::array<double, 3>> points_;
};

bool looks_ascii(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.compare(i, 5, "solid") == 0;
}

Mesh read_binary(const std::string& b) {
  if (b.size() < 84)
    throw Error("binary STL truncated: " + std::to_string(b.size()) +
                " bytes, the header alone has 84");
  std::uint32_t n;
  std::memcpy(&n, b.data() + 80, 4);
  const std::uint64_t need = 84ull + 50ull * n;
  if (b.size() < need)
    throw Error("binary STL truncated: the header announces " + std::to_string(n) + " triangles (" +
                std::to_string(need) + " bytes), the file has " + std::to_string(b.size()) +
                " bytes");
  if (b.size() > need)
    throw Error("binary STL size mismatch: the header announces " + std::to_string(n) +
                " triangles (" + std::to_string(need) + " bytes), the file has " +
                std::to_string(b.size()) + " bytes");
  VertexMerger merge;
  std::vector<std::array<int, 3>> tris(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* rec = b.data() + 84 + 50ull * f;
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * v, 12);
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(xyz[k]))
          throw Error("triangle " + std::to_string(f) + " has a non-finite coordinate");
      tris[f][v] = merge.add({double(xyz[0]), double(xyz[1]), double(xyz[2])});
    }
  }
  return merge.finish(tris);
}

Mesh read_ascii(const std::string& b) {
  TextTokens tok(b);
  VertexMerger merge;
  std::vector<std::array<int, 3>> tris;
  int in_facet = -1;  // vertices seen in the current facet, -1 outside
  std::array<int, 3> cur{};
  std::size_t facet_line = 0;
  for (std::string_view t = tok.next(); !t.empty(); t = tok.next()) {
    if (t == "facet") {
      if (in_facet >= 0)
        throw Error("line " + std::to_string(tok.line()) + ": facet inside a facet");
      in_facet = 0;
      facet_line = tok.line();
    } else if (t == "vertex") {
      if (in_facet < 0)
        throw Error("line " + std::to_string(tok.line()) + ": vertex outside a facet");
      std::array<double, 3> p;
      for (int k = 0; k < 3; ++k) {
        p[k] = tok.next_double("a vertex coordinate");
        if (!std::isfinite(p[k]))
          throw Error("line " + std::to_string(tok.line()) + ": non-finite coordinate");
      }
      if (in_facet >= 3)
        throw Error("line " + std::to_string(tok.line()) +
                    ": facet has more than 3 vertices (only triangles are supported)");
      cur[in_facet++] = merge.add(p);
    } else if (t == "endfacet") {
      if (in_facet != 3)
        throw Error("line " + std::to_string(facet_line) + ": facet has " +
                    std::to_string(std::max(in_facet, 0)) + " vertices, expected 3");
      tris.push_back(cur);
      in_facet = -1;
    } else if (t == "solid" || t == "endsolid") {
      tok.rest_of_line();  // the solid's name
    }
    // "normal nx ny nz", "outer loop", "endloop": nothing to keep.
  }
  if (in_facet >= 0)
    throw Error("file truncated: the facet starting at line " + std::to_string(facet_line) +
                " has no 'endfacet'");
  return merge.finish(tris);
}

Mesh read(const std::string& bytes, const std::string&) {
  if (bytes.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84ull + 50ull * n == bytes.size()) return read_binary(bytes);
  }
  if (looks_ascii(bytes)) return read_ascii(bytes);
  return read_binary(bytes);
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (!m.is_surface() && m.num_cells() > 0) throw Error("STL holds triangle surfaces only");
  if (m.num_cells() > std::numeric_limits<std::uint32_t>::max())
    throw Error("too many triangles for STL");
  std::string out(80, '\0');
  const char title[] = "foldkit binary STL";
  std::memcpy(out.data(), title, sizeof title - 1);
  std::uint32_t n = static_cast<std::uint32_t>(m.num_cells());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (Eigen::Index f = 0; f < m.num_cells(); ++f) {
    Eigen::Vector3d a = m.points.row(m.cells(f, 0)), b = m.points.row(m.cells(f, 1)),
                    c = m.points.row(m.cells(f, 2));
    Eigen::Vector3d nrm = (b - a).cross(c - a);
    double len = nrm.norm();
    if (len > 0) nrm /= len;
    float rec[12];
    for (int k = 0; k < 3; ++k) {
      rec[k] = static_cast<float>(nrm[k]);
      rec[3 + k] = static_cast<float>(a[k]);
      rec[6 + k] = static_cast<float>(b[k]);
      rec[9 + k] = static_cast<float>(c[k]);
    }
    out.append(reinterpret_cast<const char*>(rec), sizeof rec);
    out.append(2, '\0');
  }
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

bool sniff(std::string_view head) {
  if (!looks_ascii(head)) {
    // Binary STL has no signature: accept a head that is not text (sniffed
    // after every text format, so this only decides between STL and .mesh).
    if (head.size() < 84) return false;
    return std::any_of(head.begin(), head.end(), [](char c) {
      auto u = static_cast<unsigned char>(c);
      return u == 0 || u >= 0x80 || (u < 0x20 && !std::isspace(u));
    });
  }
  // "solid" also starts some binary headers: require a facet or endsolid.
  return head.find("facet") != std::string_view::npos ||
         head.find("endsolid") != std::string_view::npos;
}

}  // namespace

const MeshFormat& stl_format() {
  static const MeshFormat f{"stl", {".stl"}, false, false, sniff, read, write};
  return f;
}

}  // namespace foldkit

// Object File Format (.off).
//
// Reader: "OFF" (optionally followed on the same line by the counts), then
// "nv nf ne", nv lines "x y z", nf lines "n i0 ... i(n-1)" (0-based); '#'
// starts a comment; anything after a face's indices (colours) is ignored.
// Polygons with more than 3 vertices are split into a fan of triangles
// (i0, ik, ik+1); the variants COFF, NOFF, 4OFF, nOFF are not supported.
//
// Writer: "OFF", counts with ne = 0, shortest round-trip coordinates, "3 a b c"
// faces. Triangle surfaces only; data arrays are not written.
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "core/text_tokens.hpp"
#include "io/formats.hpp"

namespace foldkit {
namespace {

Mesh read(const std::string& bytes, const std::string&) {
  TextTokens tok(bytes);
  tok.set_comment_char('#');
  std::string_view head = tok.expect("'OFF'");
  if (head != "OFF") {
    if (head.size() > 3 && head.substr(head.size() - 3) == "OFF")
      throw Error("OFF variant '" + std::string(head) + "' is not supported (only plain OFF)");
    throw Error("line " + std::to_string(tok.line()) + ": expected 'OFF', found '" +
                std::string(head.substr(0, 40)) + "'");
  }
  auto count = [&](const char* what) {
    long long n = tok.next_integer(what);
    if (n < 0 || n > (1ll << 31) - 1)
      throw Error("line " + std::to_string(tok.line()) + ": bad " + what + " " + std::to_string(n));
    return n;
  };
  const long long nv = count("vertex count");
  const long long nf = count("face count");
  count("edge count");
  if ((nv > 1000000 || nf > 1000000) && (nv > static_cast<long long>(bytes.size() / 6) ||
                                         nf > static_cast<long long>(bytes.size() / 8)))
    throw Error("file truncated: " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                " faces announced in " + std::to_string(bytes.size()) + " bytes");
  Mesh m;
  m.points.resize(nv, 3);
  for (long long i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) {
      if (tok.at_end())
        throw Error("file truncated: it ends after " + std::to_string(i) + " of " +
                    std::to_string(nv) + " vertices");
      double v = tok.next_double("a coordinate");
      if (!std::isfinite(v))
        throw Error("line " + std::to_string(tok.line()) + ": vertex " + std::to_string(i) +
                    " has a non-finite coordinate");
      m.points(i, k) = v;
    }
  std::vector<std::array<int, 3>> tris;
  tris.reserve(static_cast<std::size_t>(nf));
  std::vector<int> poly;
  for (long long f = 0; f < nf; ++f) {
    if (tok.at_end())
      throw Error("file truncated: it ends after " + std::to_string(f) + " of " +
                  std::to_string(nf) + " faces");
    long long n = tok.next_integer("a face's vertex count");
    if (n < 3)
      throw Error("line " + std::to_string(tok.line()) + ": face " + std::to_string(f) + " has " +
                  std::to_string(n) + " vertices");
    const std::size_t line = tok.line();
    poly.clear();
    for (long long k = 0; k < n; ++k) {
      long long v = tok.next_integer("a vertex index");
      if (tok.line() != line)
        throw Error("line " + std::to_string(line) + ": face " + std::to_string(f) +
                    " lists fewer than " + std::to_string(n) + " vertices");
      if (v < 0 || v >= nv)
        throw Error("line " + std::to_string(line) + ": vertex index " + std::to_string(v) +
                    " out of range [0, " + std::to_string(nv) + ")");
      poly.push_back(static_cast<int>(v));
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      tris.push_back({poly[0], poly[k], poly[k + 1]});
    tok.rest_of_line();  // optional colour
  }
  if (!tok.at_end())
    throw Error("line " + std::to_string(tok.line()) +
                ": unexpected content after the last face; do the counts match?");
  m.cells.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) m.cells(static_cast<Eigen::Index>(f), k) = tris[f][k];
  return m;
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (!m.is_surface() && m.num_cells() > 0) throw Error("OFF holds triangle surfaces only");
  std::string out =
      "OFF\n" + std::to_string(m.num_points()) + " " + std::to_string(m.num_cells()) + " 0\n";
  for (Eigen::Index i = 0; i < m.num_points(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      append_number(out, m.points(i, k));
    }
    out += '\n';
  }
  for (Eigen::Index f = 0; f < m.num_cells(); ++f)
    out += "3 " + std::to_string(m.cells(f, 0)) + " " + std::to_string(m.cells(f, 1)) + " " +
           std::to_string(m.cells(f, 2)) + "\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

bool sniff(std::string_view head) {
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  return head.compare(i, 3, "OFF") == 0 &&
         (i + 3 == head.size() || std::isspace(static_cast<unsigned char>(head[i + 3])));
}

}  // namespace

const MeshFormat& off_format() {
  static const MeshFormat f{"off", {".off"}, false, false, sniff, read, write};
  return f;
}

}  // namespace foldkit

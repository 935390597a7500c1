// Netgen/Tallinen tetrahedral mesh text (.mesh):
//   nn            then nn lines "x y z"
//   ne            then ne lines "dom n1 n2 n3 n4"  (1-based; "n1 n2 n3 n4" accepted)
//   nf            then nf lines "dom a b c"         (1-based boundary triangles)
// LF or CRLF line endings. The face section may be absent; its indices are
// validated but the faces themselves are dropped (boundary faces are
// recomputed from the tets, consistently oriented). The domain label is kept
// as Int32 cell data "domain" unless every tet has label 1.
//
// Writer: the same layout with LF endings, shortest round-trip coordinates,
// and the outward boundary faces of the (positively oriented) tets.
#include <cmath>
#include <limits>
#include <string_view>

#include "core/error.hpp"
#include "core/text_tokens.hpp"
#include "io/formats.hpp"
#include "mesh/boundary.hpp"

namespace foldkit {
namespace {

class Lines {
 public:
  explicit Lines(std::string_view s) : s_(s) {}
  // Next non-blank line, split into tokens; false at the end of the file.
  bool next(std::vector<std::string_view>& tok) {
    while (pos_ < s_.size()) {
      std::size_t e = s_.find('\n', pos_);
      if (e == std::string_view::npos) e = s_.size();
      std::string_view line = s_.substr(pos_, e - pos_);
      pos_ = e + 1;
      ++line_;
      tok.clear();
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        std::size_t b = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > b) tok.push_back(line.substr(b, i - b));
      }
      if (!tok.empty()) return true;
    }
    return false;
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view s_;
  std::size_t pos_ = 0, line_ = 0;
};

std::string at(std::size_t line) {
  return "line " + std::to_string(line) + ": ";
}

long long read_count(Lines& in, std::vector<std::string_view>& tok, const char* what, bool optional,
                     bool& present) {
  present = in.next(tok);
  if (!present) {
    if (optional) return 0;
    throw Error("file ends before the " + std::string(what) + " count");
  }
  long long n;
  if (tok.size() != 1 || !parse_integer(tok[0], n) || n < 0 || n > (1ll << 31) - 1)
    throw Error(at(in.line()) + "bad " + what + " count '" + std::string(tok[0].substr(0, 40)) +
                "'" + (tok.size() != 1 ? " (expected a single integer on the line)" : ""));
  return n;
}

Mesh read(const std::string& bytes, const std::string&) {
  Lines in(bytes);
  std::vector<std::string_view> tok;
  bool present;
  Mesh m;
  const long long nn = read_count(in, tok, "vertex", false, present);
  // Each line takes at least 6 bytes ("0 0 0\n"): refuse large counts the
  // file cannot hold before allocating for them.
  if (nn > 1000000 && nn > static_cast<long long>(bytes.size() / 6))
    throw Error("file truncated: " + std::to_string(nn) + " vertices announced in " +
                std::to_string(bytes.size()) + " bytes");
  m.points.resize(nn, 3);
  for (long long i = 0; i < nn; ++i) {
    if (!in.next(tok))
      throw Error("file truncated: it ends after " + std::to_string(i) + " of " +
                  std::to_string(nn) + " vertex lines");
    if (tok.size() != 3)
      throw Error(at(in.line()) + "vertex " + std::to_string(i + 1) + " has " +
                  std::to_string(tok.size()) + " values, expected 3 coordinates");
    for (int k = 0; k < 3; ++k) {
      double v;
      if (!parse_double(tok[k], v))
        throw Error(at(in.line()) + "bad coordinate '" + std::string(tok[k].substr(0, 40)) + "'");
      if (!std::isfinite(v))
        throw Error(at(in.line()) + "vertex " + std::to_string(i + 1) +
                    " has a non-finite coordinate '" + std::string(tok[k]) + "'");
      m.points(i, k) = v;
    }
  }
  auto index = [&](std::string_view t, const char* what) {
    long long v;
    if (!parse_integer(t, v))
      throw Error(at(in.line()) + "bad " + what + " '" + std::string(t.substr(0, 40)) + "'");
    if (v < 1 || v > nn)
      throw Error(at(in.line()) + "vertex index " + std::to_string(v) + " out of range [1, " +
                  std::to_string(nn) + "]");
    return static_cast<int>(v - 1);
  };
  const long long ne = read_count(in, tok, "tetrahedron", false, present);
  if (ne > 1000000 && ne > static_cast<long long>(bytes.size() / 8))
    throw Error("file truncated: " + std::to_string(ne) + " tetrahedra announced in " +
                std::to_string(bytes.size()) + " bytes");
  m.cells.resize(ne, 4);
  std::vector<double> domain(static_cast<std::size_t>(ne), 1.0);
  bool all_one = true;
  for (long long t = 0; t < ne; ++t) {
    if (!in.next(tok))
      throw Error("file truncated: it ends after " + std::to_string(t) + " of " +
                  std::to_string(ne) + " tetrahedron lines");
    if (tok.size() != 5 && tok.size() != 4)
      throw Error(at(in.line()) + "tetrahedron " + std::to_string(t + 1) + " has " +
                  std::to_string(tok.size()) + " values, expected 'domain n1 n2 n3 n4'");
    std::size_t off = tok.size() - 4;
    if (off) {
      long long d;
      if (!parse_integer(tok[0], d) || d < std::numeric_limits<int>::min() ||
          d > std::numeric_limits<int>::max())
        throw Error(at(in.line()) + "bad domain label '" + std::string(tok[0].substr(0, 40)) + "'");
      domain[t] = static_cast<double>(d);
      if (d != 1) all_one = false;
    }
    for (int k = 0; k < 4; ++k) m.cells(t, k) = index(tok[off + k], "vertex index");
  }
  const long long nf = read_count(in, tok, "boundary face", true, present);
  for (long long f = 0; f < nf; ++f) {
    if (!in.next(tok))
      throw Error("file truncated: it ends after " + std::to_string(f) + " of " +
                  std::to_string(nf) + " boundary face lines");
    if (tok.size() != 4 && tok.size() != 3)
      throw Error(at(in.line()) + "boundary face " + std::to_string(f + 1) + " has " +
                  std::to_string(tok.size()) + " values, expected 'domain a b c'");
    for (std::size_t k = tok.size() - 3; k < tok.size(); ++k) index(tok[k], "vertex index");
  }
  if (in.next(tok))
    throw Error(at(in.line()) + "unexpected content after the last section ('" +
                std::string(tok[0].substr(0, 40)) + "'); do the counts match the lines?");
  if (!all_one) m.cell_data["domain"] = DataArray{1, std::move(domain), ScalarType::Int32};
  return m;
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (!m.is_tet() && m.num_cells() > 0)
    throw Error("the Netgen .mesh format holds tetrahedral meshes only");
  const DataArray* dom = nullptr;
  if (auto it = m.cell_data.find("domain"); it != m.cell_data.end() && it->second.components == 1)
    dom = &it->second;
  std::string out;
  out.reserve(static_cast<std::size_t>(m.num_points()) * 40 + m.num_cells() * 30);
  out += std::to_string(m.num_points()) + "\n";
  for (Eigen::Index i = 0; i < m.num_points(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      append_number(out, m.points(i, k));
    }
    out += '\n';
  }
  out += std::to_string(m.num_cells()) + "\n";
  for (Eigen::Index t = 0; t < m.num_cells(); ++t) {
    out += dom ? std::to_string(static_cast<long long>(dom->values[t])) : std::string("1");
    for (int k = 0; k < 4; ++k) out += ' ' + std::to_string(m.cells(t, k) + 1);
    out += '\n';
  }
  Tris faces = m.num_cells() > 0 ? boundary_faces(m.cells) : Tris(0, 3);
  out += std::to_string(faces.rows()) + "\n";
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    out += '1';
    for (int k = 0; k < 3; ++k) out += ' ' + std::to_string(faces(f, k) + 1);
    out += '\n';
  }
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

bool sniff(std::string_view head) {
  Lines in(head);
  std::vector<std::string_view> tok;
  long long n;
  double v;
  if (!in.next(tok) || tok.size() != 1 || !parse_integer(tok[0], n) || n < 0) return false;
  if (!in.next(tok)) return n == 0;
  if (tok.size() != 3) return false;
  for (auto t : tok)
    if (!parse_double(t, v)) return false;
  return true;
}

}  // namespace

const MeshFormat& netgen_format() {
  static const MeshFormat f{"mesh", {".mesh"}, true, true, sniff, read, write};
  return f;
}

}  // namespace foldkit

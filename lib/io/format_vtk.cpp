// Legacy VTK (.vtk).
//
// Reader: ASCII and BINARY (big-endian) files, versions up to 5.1 (both the
// classic "CELLS n size" layout and the OFFSETS/CONNECTIVITY layout of 5.x);
// DATASET UNSTRUCTURED_GRID (all tetrahedra or all triangles) and POLYDATA
// (POLYGONS, triangles only); POINT_DATA/CELL_DATA SCALARS, VECTORS, NORMALS,
// TENSORS, TEXTURE_COORDINATES and FIELD arrays; dataset-level FIELD data;
// METADATA blocks and LOOKUP_TABLEs are skipped.
//
// Writer: version 4.2 BINARY (exact doubles, readable by VTK 5 to 9, ParaView
// and meshio), DATASET UNSTRUCTURED_GRID; field, point and cell data as FIELD
// arrays ("double", or "int" for Int32). Spaces in names are written as %20.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "core/provenance.hpp"
#include "core/text_tokens.hpp"
#include "io/formats.hpp"

static_assert(std::endian::native == std::endian::little, "foldkit assumes a little-endian host");

namespace foldkit {
namespace {

constexpr int kVtkTriangle = 5, kVtkTetra = 10;

struct VtkType {
  int size;
  bool is_float, is_signed;
};

bool vtk_type(std::string t, VtkType& out) {
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  static const std::pair<const char*, VtkType> table[] = {
      {"unsigned_char", {1, false, false}},
      {"char", {1, false, true}},
      {"short", {2, false, true}},
      {"unsigned_short", {2, false, false}},
      {"int", {4, false, true}},
      {"unsigned_int", {4, false, false}},
      {"long", {8, false, true}},
      {"unsigned_long", {8, false, false}},
      {"float", {4, true, true}},
      {"double", {8, true, true}},
      {"vtktypeint64", {8, false, true}},
      {"vtktypeuint64", {8, false, false}},
      {"vtktypeint32", {4, false, true}},
      {"vtktypeuint32", {4, false, false}},
      {"vtkidtype", {4, false, true}},
      {"bit", {0, false, false}},
  };
  for (const auto& [n, v] : table)
    if (t == n) {
      out = v;
      return true;
    }
  return false;
}

double big_endian_value(const std::uint8_t* p, const VtkType& t) {
  std::uint8_t b[8];
  for (int i = 0; i < t.size; ++i) b[i] = p[t.size - 1 - i];
  if (t.is_float) {
    if (t.size == 4) {
      float f;
      std::memcpy(&f, b, 4);
      return f;
    }
    double d;
    std::memcpy(&d, b, 8);
    return d;
  }
  std::uint64_t u = 0;
  for (int i = 0; i < t.size && i < 8; ++i) u |= std::uint64_t(b[i]) << (8 * i);
  if (t.is_signed && t.size < 8 && (u >> (8 * t.size - 1)) & 1) u |= ~0ull << (8 * t.size);
  return t.is_signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
}

std::string decode_name(std::string_view s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      o += static_cast<char>(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      o += s[i];
    }
  }
  return o;
}

std::string encode_name(const std::string& s) {
  std::string o;
  for (unsigned char c : s) {
    if (c <= ' ' || c == '%' || c >= 127) {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      o += buf;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o.empty() ? std::string("unnamed") : o;
}

std::string upper(std::string_view s) {
  std::string o(s);
  std::transform(o.begin(), o.end(), o.begin(), [](unsigned char c) { return std::toupper(c); });
  return o;
}

class Reader {
 public:
  Reader(const std::string& bytes) : bytes_(bytes), tok_(bytes) {}

  Mesh run() {
    // Header: three lines.
    std::string_view l1 = tok_.rest_of_line();
    if (l1.rfind("# vtk DataFile Version", 0) != 0)
      throw Error("line 1 is not '# vtk DataFile Version x.x'");
    {
      std::string_view v = l1.substr(22);
      double ver = 0;
      while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
      while (!v.empty() && (v.back() == ' ' || v.back() == '\r')) v.remove_suffix(1);
      if (parse_double(v, ver)) version_ = ver;
    }
    tok_.rest_of_line();  // title
    std::string fmt = upper(trim(tok_.rest_of_line()));
    if (fmt == "BINARY")
      binary_ = true;
    else if (fmt != "ASCII")
      throw Error("line 3: expected ASCII or BINARY, found '" + fmt + "'");

    Mesh m;
    std::string dataset;
    std::vector<double> cell_types;
    std::vector<std::vector<double>> cells;  // per cell vertex list
    bool have_cells = false, have_points = false;
    enum { kNone, kPoint, kCell } attr = kNone;
    std::size_t attr_count = 0;
    long long npts = 0;
    for (std::string_view t = tok_.next(); !t.empty(); t = tok_.next()) {
      const std::string key = upper(t);
      const std::size_t line = tok_.line();
      auto where = [&] { return "line " + std::to_string(line) + ": "; };
      if (key == "DATASET") {
        dataset = upper(tok_.expect("dataset type"));
        if (dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA")
          throw Error(where() + "DATASET " + dataset +
                      " is not supported (only UNSTRUCTURED_GRID and POLYDATA)");
      } else if (key == "POINTS") {
        npts = count("point count");
        std::string type(tok_.expect("point data type"));
        std::vector<double> v = values(static_cast<std::size_t>(npts) * 3, type, "POINTS");
        m.points.resize(npts, 3);
        std::copy(v.begin(), v.end(), m.points.data());
        have_points = true;
      } else if (key == "CELLS" || key == "POLYGONS") {
        if (key == "CELLS" && dataset != "UNSTRUCTURED_GRID")
          throw Error(where() + "CELLS outside an UNSTRUCTURED_GRID");
        if (key == "POLYGONS" && dataset != "POLYDATA")
          throw Error(where() + "POLYGONS outside POLYDATA");
        cells = cell_lists(key);
        have_cells = true;
      } else if (key == "VERTICES" || key == "LINES" || key == "TRIANGLE_STRIPS") {
        auto c = cell_lists(key);
        if (!c.empty())
          throw Error(where() + "POLYDATA " + key + " are not supported (only triangle POLYGONS)");
      } else if (key == "CELL_TYPES") {
        long long n = count("cell type count");
        cell_types = values(static_cast<std::size_t>(n), "int", "CELL_TYPES");
      } else if (key == "POINT_DATA" || key == "CELL_DATA") {
        attr = key == "POINT_DATA" ? kPoint : kCell;
        attr_count = static_cast<std::size_t>(count("tuple count"));
      } else if (key == "FIELD") {
        tok_.expect("field name");
        long long n = count("array count");
        DataMap& target =
            attr == kNone ? m.field_data : (attr == kPoint ? m.point_data : m.cell_data);
        for (long long i = 0; i < n; ++i) {
          std::string_view nm = tok_.expect("array name");
          if (upper(nm) == "METADATA") {
            skip_metadata();
            nm = tok_.expect("array name");
          }
          std::string name = decode_name(nm);
          long long comps = count("component count");
          long long tuples = count("tuple count");
          std::string type(tok_.expect("data type"));
          if (comps < 1) throw Error(where() + "array '" + name + "' has no components");
          if (attr != kNone && static_cast<std::size_t>(tuples) != attr_count)
            throw Error("array '" + name + "' has " + std::to_string(tuples) +
                        " tuples, expected " + std::to_string(attr_count));
          auto v = values(static_cast<std::size_t>(comps * tuples), type, name);
          target[name] = DataArray{static_cast<int>(comps), std::move(v), scalar_type(type)};
        }
      } else if (key == "SCALARS" || key == "VECTORS" || key == "NORMALS" || key == "TENSORS" ||
                 key == "TEXTURE_COORDINATES" || key == "COLOR_SCALARS") {
        if (attr == kNone) throw Error(where() + key + " before POINT_DATA or CELL_DATA");
        std::string name = decode_name(tok_.expect("array name"));
        int comps = key == "VECTORS" || key == "NORMALS" ? 3 : (key == "TENSORS" ? 9 : 1);
        std::string type = "float";
        if (key == "COLOR_SCALARS") {
          comps = static_cast<int>(count("component count"));
          type = binary_ ? "unsigned_char" : "float";
        } else if (key == "TEXTURE_COORDINATES") {
          comps = static_cast<int>(count("dimension"));
          type = std::string(tok_.expect("data type"));
        } else {
          type = std::string(tok_.expect("data type"));
        }
        if (key == "SCALARS") {
          // Optional component count, then LOOKUP_TABLE (required by the
          // spec, missing in some writers' files).
          std::size_t save = tok_.offset();
          std::string_view nx = tok_.next();
          long long c;
          if (parse_integer(nx, c)) {
            comps = static_cast<int>(c);
            save = tok_.offset();
            nx = tok_.next();
          }
          if (upper(nx) == "LOOKUP_TABLE")
            tok_.expect("lookup table name");
          else
            tok_.set_offset(save);
        }
        if (comps < 1) throw Error(where() + "array '" + name + "' has no components");
        auto v = values(attr_count * comps, type, name);
        if (key == "COLOR_SCALARS" && binary_)
          for (double& x : v) x /= 255.0;
        DataMap& target = attr == kPoint ? m.point_data : m.cell_data;
        target[name] = DataArray{comps, std::move(v), scalar_type(type)};
      } else if (key == "LOOKUP_TABLE") {
        tok_.expect("lookup table name");
        long long n = count("table size");
        values(static_cast<std::size_t>(n) * 4, binary_ ? "unsigned_char" : "float",
               "LOOKUP_TABLE");
      } else if (key == "METADATA") {
        skip_metadata();
      } else {
        throw Error(where() + "unknown keyword '" + std::string(t.substr(0, 40)) + "'");
      }
    }
    if (dataset.empty()) throw Error("no DATASET line");
    if (!have_points) throw Error("no POINTS section");
    int k = 3;
    if (dataset == "UNSTRUCTURED_GRID") {
      if (have_cells && cell_types.size() != cells.size())
        throw Error("CELL_TYPES lists " + std::to_string(cell_types.size()) + " cells, CELLS " +
                    std::to_string(cells.size()));
      for (std::size_t c = 0; c < cell_types.size(); ++c) {
        int t = cell_types[c] >= 0 && cell_types[c] < 256 ? static_cast<int>(cell_types[c]) : -1;
        if (t != kVtkTetra && t != kVtkTriangle)
          throw Error("cell " + std::to_string(c) + " has VTK cell type " + std::to_string(t) +
                      "; only triangles (5) and tetrahedra (10) are supported");
        if (t != static_cast<int>(cell_types[0]))
          throw Error("mixed cell types: cell 0 has VTK type " +
                      std::to_string(static_cast<int>(cell_types[0])) + ", cell " +
                      std::to_string(c) + " has type " + std::to_string(t));
      }
      if (!cell_types.empty()) k = static_cast<int>(cell_types[0]) == kVtkTetra ? 4 : 3;
    }
    m.cells.resize(static_cast<Eigen::Index>(cells.size()), k);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (static_cast<int>(cells[c].size()) != k)
        throw Error("cell " + std::to_string(c) + " has " + std::to_string(cells[c].size()) +
                    " vertices, expected " + std::to_string(k) +
                    (dataset == "POLYDATA" ? " (only triangle polygons are supported)" : ""));
      for (int j = 0; j < k; ++j) {
        const double v = cells[c][j];
        if (!(v >= 0 && v < static_cast<double>(npts)))
          throw Error("cell " + std::to_string(c) + " refers to vertex " + format_number(v) +
                      ", out of range [0, " + std::to_string(npts) + ")");
        m.cells(static_cast<Eigen::Index>(c), j) = static_cast<int>(v);
      }
    }
    return m;
  }

 private:
  static std::string trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return std::string(s);
  }
  static ScalarType scalar_type(const std::string& type) {
    VtkType t;
    if (vtk_type(type, t) && !t.is_float && t.size <= 4) return ScalarType::Int32;
    return ScalarType::Float64;
  }
  long long count(const char* what) {
    long long n = tok_.next_integer(what);
    if (n < 0 || n > (1ll << 34))
      throw Error("line " + std::to_string(tok_.line()) + ": bad " + what + " " +
                  std::to_string(n));
    return n;
  }
  void skip_metadata() {
    // Ends at the first blank line.
    tok_.rest_of_line();
    for (;;) {
      if (tok_.offset() >= bytes_.size()) return;
      std::string l = trim(tok_.rest_of_line());
      if (l.empty()) return;
    }
  }
  std::vector<double> values(std::size_t n, const std::string& type, const std::string& what) {
    VtkType t;
    if (!vtk_type(type, t) || t.size == 0)
      throw Error("line " + std::to_string(tok_.line()) + ": unsupported data type '" + type +
                  "' of " + what);
    if (!binary_) {
      if (n > bytes_.size() / 2 + 1)
        throw Error("file truncated: " + what + " needs " + std::to_string(n) +
                    " values, the file has " + std::to_string(bytes_.size()) + " bytes");
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) {
        std::string_view s = tok_.next();
        if (s.empty())
          throw Error("file truncated: " + what + " has " + std::to_string(i) + " of " +
                      std::to_string(n) + " values");
        if (!parse_double(s, v[i]))
          throw Error("line " + std::to_string(tok_.line()) + ": bad number '" +
                      std::string(s.substr(0, 40)) + "' in " + what);
      }
      return v;
    }
    tok_.skip_line();  // binary data starts after the keyword line
    const std::size_t start = tok_.offset();
    const std::size_t nbytes = n * static_cast<std::size_t>(t.size);
    if (n > bytes_.size() || start + nbytes > bytes_.size())
      throw Error("file truncated: binary " + what + " needs " + std::to_string(nbytes) +
                  " bytes, " + std::to_string(bytes_.size() - std::min(start, bytes_.size())) +
                  " left");
    const auto* p = reinterpret_cast<const std::uint8_t*>(bytes_.data()) + start;
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = big_endian_value(p + i * t.size, t);
    skip_binary(start + nbytes);
    return v;
  }
  // Line numbers after binary blocks count the newline bytes inside them;
  // messages about binary files rarely need lines.
  void skip_binary(std::size_t end) { tok_.set_offset(end); }
  std::vector<std::vector<double>> cell_lists(const std::string& key) {
    long long a = count("cell count");
    long long b = count("index count");
    std::vector<std::vector<double>> out;
    if (version_ >= 5.0) {
      // OFFSETS a values, CONNECTIVITY b values; a = #cells + 1.
      std::string kw = upper(tok_.expect("OFFSETS"));
      if (kw != "OFFSETS") throw Error(key + ": expected OFFSETS, found '" + kw + "'");
      auto off = values(static_cast<std::size_t>(a), std::string(tok_.expect("type")), "OFFSETS");
      kw = upper(tok_.expect("CONNECTIVITY"));
      if (kw != "CONNECTIVITY") throw Error(key + ": expected CONNECTIVITY, found '" + kw + "'");
      auto conn =
          values(static_cast<std::size_t>(b), std::string(tok_.expect("type")), "CONNECTIVITY");
      for (long long c = 0; c + 1 < a; ++c) {
        if (!(off[c] >= 0 && off[c + 1] >= off[c] && off[c + 1] <= double(conn.size())))
          throw Error(key + ": offsets of cell " + std::to_string(c) + " are out of range");
        auto s = static_cast<std::size_t>(off[c]), e = static_cast<std::size_t>(off[c + 1]);
        if (e < s || e > conn.size())
          throw Error(key + ": offsets of cell " + std::to_string(c) + " are out of range");
        out.emplace_back(conn.begin() + static_cast<long>(s), conn.begin() + static_cast<long>(e));
      }
      return out;
    }
    auto flat = values(static_cast<std::size_t>(b), "int", key);
    std::size_t i = 0;
    for (long long c = 0; c < a; ++c) {
      if (i >= flat.size())
        throw Error(key + ": list ends after " + std::to_string(c) + " of " + std::to_string(a) +
                    " cells");
      const double nd = flat[i++];
      if (!(nd >= 0 && nd <= double(flat.size())))
        throw Error(key + ": cell " + std::to_string(c) + " has a bad vertex count");
      auto n = static_cast<std::size_t>(nd);
      if (i + n > flat.size())
        throw Error(key + ": cell " + std::to_string(c) + " runs past the index list");
      out.emplace_back(flat.begin() + static_cast<long>(i),
                       flat.begin() + static_cast<long>(i + n));
      i += n;
    }
    if (i != flat.size())
      throw Error(key + ": " + std::to_string(flat.size() - i) + " indices left over");
    return out;
  }

  const std::string& bytes_;
  TextTokens tok_;
  bool binary_ = false;
  double version_ = 4.2;
};

// A reader hands out valid meshes only: BINARY data can hold NaN or
// infinite coordinates and values, which parsing alone lets through (found
// by tests/fuzz/fuzz_vtk.cpp, docs/design.md section 6).
Mesh read(const std::string& bytes, const std::string&) {
  Mesh m = Reader(bytes).run();
  validate(m);
  return m;
}

// ---------------------------------------------------------------- writing

void put_be(std::string& out, const void* src, int size) {
  const auto* p = static_cast<const char*>(src);
  for (int i = size - 1; i >= 0; --i) out += p[i];
}

void append_field(std::string& out, const std::string& name, const DataArray& a) {
  const bool is_int = a.type == ScalarType::Int32;
  out += encode_name(name) + " " + std::to_string(a.components) + " " + std::to_string(a.tuples()) +
         (is_int ? " int\n" : " double\n");
  for (double x : a.values) {
    if (is_int) {
      if (!(x >= std::numeric_limits<std::int32_t>::min() &&
            x <= std::numeric_limits<std::int32_t>::max()))
        throw Error("array '" + name + "' is Int32 but holds " + format_number(x));
      std::int32_t v = static_cast<std::int32_t>(x);
      put_be(out, &v, 4);
    } else {
      put_be(out, &x, 8);
    }
  }
  out += '\n';
}

void append_fields(std::string& out, const DataMap& map) {
  out += "FIELD FieldData " + std::to_string(map.size()) + "\n";
  for (const auto& [name, a] : map) append_field(out, name, a);
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (m.num_cells() > 0 && !m.is_tet() && !m.is_surface())
    throw Error("vtk: cells must be triangles or tetrahedra");
  // The title line holds the provenance (docs/design.md section 3.1), cut to
  // the format's 255 characters, line breaks as spaces.
  std::string title = "foldkit " + foldkit_version() + "; command: " + command_line();
  if (title.size() > 255) title.resize(255);
  std::replace(title.begin(), title.end(), '\n', ' ');
  std::replace(title.begin(), title.end(), '\r', ' ');
  std::string out =
      "# vtk DataFile Version 4.2\n" + title + "\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  if (!m.field_data.empty()) append_fields(out, m.field_data);
  out += "POINTS " + std::to_string(m.num_points()) + " double\n";
  for (Eigen::Index i = 0; i < m.points.size(); ++i) put_be(out, m.points.data() + i, 8);
  out += "\n";
  const int k = static_cast<int>(m.cells.cols());
  out += "CELLS " + std::to_string(m.num_cells()) + " " + std::to_string(m.num_cells() * (k + 1)) +
         "\n";
  for (Eigen::Index c = 0; c < m.num_cells(); ++c) {
    std::int32_t n = k;
    put_be(out, &n, 4);
    for (int j = 0; j < k; ++j) {
      std::int32_t v = m.cells(c, j);
      put_be(out, &v, 4);
    }
  }
  out += "\nCELL_TYPES " + std::to_string(m.num_cells()) + "\n";
  for (Eigen::Index c = 0; c < m.num_cells(); ++c) {
    std::int32_t t = k == 4 ? kVtkTetra : kVtkTriangle;
    put_be(out, &t, 4);
  }
  out += "\n";
  if (!m.point_data.empty()) {
    out += "POINT_DATA " + std::to_string(m.num_points()) + "\n";
    append_fields(out, m.point_data);
  }
  if (!m.cell_data.empty()) {
    out += "CELL_DATA " + std::to_string(m.num_cells()) + "\n";
    append_fields(out, m.cell_data);
  }
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

bool sniff(std::string_view head) {
  return head.rfind("# vtk DataFile Version", 0) == 0;
}

}  // namespace

const MeshFormat& vtk_format() {
  static const MeshFormat f{"vtk", {".vtk"}, true, true, sniff, read, write};
  return f;
}

}  // namespace foldkit

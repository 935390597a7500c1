// VTK XML UnstructuredGrid (.vtu).
//
// Writer: every DataArray inline, format="binary", zlib-compressed in blocks
// of 32768 bytes at level 1, UInt64 headers, little-endian; the header
// [#blocks, block size, last block size, compressed sizes...] and the
// concatenated compressed blocks are two base64 streams, as VTK writes them.
// Points Float64; connectivity and offsets Int64; types UInt8 (10 tetra, 5
// triangle). Point/cell/field arrays Float64, or Int32 when DataArray::type
// says so. No timestamps, so the bytes depend on the mesh only. A mesh with a
// scalar GA field gets a Float64 field array TimeValue = GA as well, the
// array ParaView takes as the time of a data set (so a series of surfaces
// plays over gestational age); the reader drops a TimeValue equal to GA, so
// it never reaches other formats or comparisons.
//
// Reader: inline binary (compressed or not, UInt32 or UInt64 headers, either
// byte order), ascii, and appended data (raw or base64). One Piece; cells all
// tetrahedra or all triangles.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>

#include "core/error.hpp"
#include "core/provenance.hpp"
#include "core/text_tokens.hpp"
#include "io/base64.hpp"
#include "io/formats.hpp"
#include "io/xml_scan.hpp"
#include "io/zlib_codec.hpp"

static_assert(std::endian::native == std::endian::little, "foldkit assumes a little-endian host");

namespace foldkit {
namespace {

constexpr std::size_t kBlockSize = 32768;
// Level 1: Float64 arrays barely compress (grow's state of the default brain
// is 0.8% larger than at level 6), and level 6 took 15% of a short grow
// segment's process time (docs/design.md section 3.3).
constexpr int kZlibLevel = 1;
constexpr int kVtkTriangle = 5, kVtkTetra = 10;

// ---------------------------------------------------------------- writing

// Appends the compressed base64 payload of `n` bytes.
void append_compressed(std::string& out, const std::uint8_t* data, std::size_t n) {
  const std::size_t nblocks = (n + kBlockSize - 1) / kBlockSize;
  std::vector<std::uint64_t> header(3 + nblocks);
  header[0] = nblocks;
  header[1] = kBlockSize;
  header[2] = nblocks == 0 ? 0 : n - (nblocks - 1) * kBlockSize;
  // The blocks are independent zlib streams: compressed side by side by the
  // tool's threads and joined in order, so the bytes do not depend on the
  // thread count (compression was a quarter of a short grow segment).
  // An exception must not leave the parallel loop: the first block's is
  // kept and thrown after it.
  std::vector<std::vector<std::uint8_t>> blocks(nblocks);
  std::vector<std::exception_ptr> failed(nblocks);
  const long nb = static_cast<long>(nblocks);
#pragma omp parallel for schedule(dynamic, 1) if (nb > 1)
  for (long b = 0; b < nb; ++b) {
    const std::size_t off = static_cast<std::size_t>(b) * kBlockSize;
    try {
      blocks[static_cast<std::size_t>(b)] =
          zlib_compress(data + off, std::min(kBlockSize, n - off), kZlibLevel);
    } catch (...) {
      failed[static_cast<std::size_t>(b)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  std::vector<std::uint8_t> joined;
  for (std::size_t b = 0; b < nblocks; ++b) {
    header[3 + b] = blocks[b].size();
    joined.insert(joined.end(), blocks[b].begin(), blocks[b].end());
  }
  out += base64_encode(header.data(), header.size() * sizeof(std::uint64_t));
  out += base64_encode(joined.data(), joined.size());
}

template <class T>
void append_data_array(std::string& out, const std::string& indent, const char* type,
                       const std::string& name, int components, long long field_tuples,
                       const std::vector<T>& values) {
  out += indent + "<DataArray type=\"" + type + "\" Name=\"" + xml_escape(name) + "\"";
  if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  if (field_tuples >= 0) out += " NumberOfTuples=\"" + std::to_string(field_tuples) + "\"";
  out += " format=\"binary\">\n" + indent + "  ";
  append_compressed(out, reinterpret_cast<const std::uint8_t*>(values.data()),
                    values.size() * sizeof(T));
  out += "\n" + indent + "</DataArray>\n";
}

void append_mesh_array(std::string& out, const std::string& indent, const std::string& name,
                       const DataArray& a, bool field) {
  const long long tuples = field ? static_cast<long long>(a.tuples()) : -1;
  if (a.type == ScalarType::Int32) {
    std::vector<std::int32_t> v(a.values.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      double x = a.values[i];
      if (!(x >= std::numeric_limits<std::int32_t>::min() &&
            x <= std::numeric_limits<std::int32_t>::max()) ||
          x != std::floor(x))
        throw Error("array '" + name + "' is Int32 but value " + format_number(x) + " at index " +
                    std::to_string(i) + " is not a 32-bit integer");
      v[i] = static_cast<std::int32_t>(x);
    }
    append_data_array(out, indent, "Int32", name, a.components, tuples, v);
  } else {
    append_data_array(out, indent, "Float64", name, a.components, tuples, a.values);
  }
}

// An attribute value: xml_escape, and line breaks and tabs as character
// references (a parser would turn them into spaces).
std::string xml_attribute(const std::string& v) {
  std::string o;
  for (char c : xml_escape(v)) {
    if (c == '\n')
      o += "&#10;";
    else if (c == '\r')
      o += "&#13;";
    else if (c == '\t')
      o += "&#9;";
    else
      o += c;
  }
  return o;
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (m.num_cells() > 0 && !m.is_tet() && !m.is_surface())
    throw Error("vtu: cells must be triangles or tetrahedra");
  std::string out;
  out.reserve(static_cast<std::size_t>(m.num_points()) * 40 + m.num_cells() * 20 + 4096);
  out +=
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"\n";
  // Provenance (docs/design.md section 3.1) as attributes of the root on a
  // line of their own: readers (VTK, meshio, ours) ignore attributes they do
  // not know, and an XML comment could not hold the "--" of a command line.
  out += "  foldkit_version=\"" + xml_attribute(foldkit_version()) + "\" foldkit_command_line=\"" +
         xml_attribute(command_line()) + "\">\n";
  out += "  <UnstructuredGrid>\n";
  if (!m.field_data.empty()) {
    DataMap fields = m.field_data;
    auto ga = fields.find("GA");
    if (ga != fields.end() && ga->second.values.size() == 1 && !fields.count("TimeValue"))
      fields["TimeValue"] = DataArray::scalar(ga->second.values[0]);
    out += "    <FieldData>\n";
    for (const auto& [name, a] : fields) append_mesh_array(out, "      ", name, a, true);
    out += "    </FieldData>\n";
  }
  out += "    <Piece NumberOfPoints=\"" + std::to_string(m.num_points()) + "\" NumberOfCells=\"" +
         std::to_string(m.num_cells()) + "\">\n";
  auto section = [&](const char* tag, const DataMap& map) {
    if (map.empty()) return;
    out += std::string("      <") + tag + ">\n";
    for (const auto& [name, a] : map) append_mesh_array(out, "        ", name, a, false);
    out += std::string("      </") + tag + ">\n";
  };
  section("PointData", m.point_data);
  section("CellData", m.cell_data);
  out += "      <Points>\n";
  std::vector<double> pts(m.points.data(), m.points.data() + m.points.size());
  append_data_array(out, "        ", "Float64", "Points", 3, -1, pts);
  out += "      </Points>\n      <Cells>\n";
  const Eigen::Index k = m.cells.cols();
  std::vector<std::int64_t> conn(m.cells.data(), m.cells.data() + m.cells.size());
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(m.num_cells()));
  for (std::size_t c = 0; c < offsets.size(); ++c)
    offsets[c] = static_cast<std::int64_t>((c + 1) * k);
  std::vector<std::uint8_t> types(offsets.size(),
                                  static_cast<std::uint8_t>(k == 4 ? kVtkTetra : kVtkTriangle));
  append_data_array(out, "        ", "Int64", "connectivity", 1, -1, conn);
  append_data_array(out, "        ", "Int64", "offsets", 1, -1, offsets);
  append_data_array(out, "        ", "UInt8", "types", 1, -1, types);
  out +=
      "      </Cells>\n"
      "    </Piece>\n"
      "  </UnstructuredGrid>\n"
      "</VTKFile>\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

// ---------------------------------------------------------------- reading

struct TypeInfo {
  int size;
  bool is_float, is_signed;
};

bool type_info(const std::string& t, TypeInfo& ti) {
  static const std::pair<const char*, TypeInfo> table[] = {
      {"Int8", {1, false, true}},    {"UInt8", {1, false, false}},  {"Int16", {2, false, true}},
      {"UInt16", {2, false, false}}, {"Int32", {4, false, true}},   {"UInt32", {4, false, false}},
      {"Int64", {8, false, true}},   {"UInt64", {8, false, false}}, {"Float32", {4, true, true}},
      {"Float64", {8, true, true}},  {"Char", {1, false, true}},    {"UChar", {1, false, false}},
      {"Short", {2, false, true}},   {"Int", {4, false, true}},     {"Long", {8, false, true}},
      {"Float", {4, true, true}},    {"Double", {8, true, true}},   {"vtkIdType", {8, false, true}},
  };
  for (const auto& [n, info] : table)
    if (t == n) {
      ti = info;
      return true;
    }
  return false;
}

// Decodes one little- or big-endian scalar of the given type.
double scalar_at(const std::uint8_t* p, const TypeInfo& ti, bool swap) {
  std::uint8_t b[8];
  if (swap)
    for (int i = 0; i < ti.size; ++i) b[i] = p[ti.size - 1 - i];
  else
    std::memcpy(b, p, static_cast<std::size_t>(ti.size));
  switch (ti.size) {
    case 1:
      return ti.is_signed ? double(std::int8_t(b[0])) : double(b[0]);
    case 2: {
      std::uint16_t u;
      std::memcpy(&u, b, 2);
      return ti.is_signed ? double(std::int16_t(u)) : double(u);
    }
    case 4: {
      if (ti.is_float) {
        float f;
        std::memcpy(&f, b, 4);
        return f;
      }
      std::uint32_t u;
      std::memcpy(&u, b, 4);
      return ti.is_signed ? double(std::int32_t(u)) : double(u);
    }
    default: {
      if (ti.is_float) {
        double d;
        std::memcpy(&d, b, 8);
        return d;
      }
      std::uint64_t u;
      std::memcpy(&u, b, 8);
      return ti.is_signed ? double(std::int64_t(u)) : double(u);
    }
  }
}

// Sequential byte source over base64 text or raw appended bytes.
class ByteSource {
 public:
  explicit ByteSource(std::string_view b64) : b64_(b64), base64_(true) {}
  ByteSource(const std::string& raw, std::size_t pos) : b64_(""), raw_(&raw), pos_(pos) {}
  void read(void* out, std::size_t n) {
    if (base64_) return b64_.read(out, n);
    if (pos_ + n > raw_->size())
      throw Error("appended data truncated: needed " + std::to_string(n) + " bytes at offset " +
                  std::to_string(pos_) + ", file has " + std::to_string(raw_->size()));
    if (n) std::memcpy(out, raw_->data() + pos_, n);
    pos_ += n;
  }

 private:
  Base64Reader b64_;
  bool base64_ = false;
  const std::string* raw_ = nullptr;
  std::size_t pos_ = 0;
};

struct Context {
  const std::string* bytes = nullptr;
  bool swap = false;    // file byte order differs from the host
  int header_size = 4;  // UInt32 or UInt64
  bool compressed = false;
  bool appended_raw = false;
  std::size_t appended_base = 0;  // offset of the byte after '_'
  std::string_view appended_b64;  // base64 appended section (after '_')
};

struct Decoded {
  std::vector<double> values;
  int components = 1;
  ScalarType type = ScalarType::Float64;
};

std::uint64_t read_header_int(ByteSource& src, const Context& ctx) {
  // Assembled as an integer, not through scalar_at's double: a UInt64 header
  // near 2^64 rounds to 2^64 as a double, and converting that back to an
  // integer is undefined behaviour (a fuzz finding).
  const std::size_t n = static_cast<std::size_t>(ctx.header_size);
  std::uint8_t raw[8], b[8];
  src.read(raw, n);
  for (std::size_t i = 0; i < n; ++i) b[i] = ctx.swap ? raw[n - 1 - i] : raw[i];
  if (n == 4) {
    std::uint32_t u;
    std::memcpy(&u, b, 4);
    return u;
  }
  std::uint64_t u;
  std::memcpy(&u, b, 8);
  return u;
}

std::vector<std::uint8_t> read_binary_payload(ByteSource& src, const Context& ctx) {
  // A corrupt header must not make us allocate absurd amounts.
  const std::uint64_t limit = ctx.bytes->size() * 1100ull + (1ull << 20);
  if (!ctx.compressed) {
    std::uint64_t n = read_header_int(src, ctx);
    if (n > ctx.bytes->size())
      throw Error("header claims " + std::to_string(n) + " bytes, more than the file holds");
    std::vector<std::uint8_t> out(n);
    src.read(out.data(), n);
    return out;
  }
  std::uint64_t nblocks = read_header_int(src, ctx);
  std::uint64_t block = read_header_int(src, ctx);
  std::uint64_t last = read_header_int(src, ctx);
  if (nblocks > ctx.bytes->size())
    throw Error("compression header claims " + std::to_string(nblocks) + " blocks");
  if (last == 0) last = block;
  std::vector<std::uint64_t> sizes(nblocks);
  std::uint64_t total_c = 0;
  for (auto& s : sizes) {
    s = read_header_int(src, ctx);
    total_c += s;
  }
  if (total_c > ctx.bytes->size())
    throw Error("compression header claims " + std::to_string(total_c) +
                " compressed bytes, more than the file holds");
  std::uint64_t total = nblocks == 0 ? 0 : (nblocks - 1) * block + last;
  if (total > limit) throw Error("compression header claims an implausible size");
  std::vector<std::uint8_t> out;
  out.reserve(std::min<std::uint64_t>(total, 1u << 26));
  std::vector<std::uint8_t> cbuf;
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    cbuf.resize(sizes[b]);
    src.read(cbuf.data(), cbuf.size());
    std::uint64_t expect = (b + 1 == nblocks) ? last : block;
    // zlib cannot expand data more than about 1032 times.
    if (expect > sizes[b] * 1100 + 1024)
      throw Error("compression header: block " + std::to_string(b) + " of " +
                  std::to_string(sizes[b]) + " bytes cannot inflate to " + std::to_string(expect));
    auto d = with_context("block " + std::to_string(b),
                          [&] { return zlib_uncompress(cbuf.data(), cbuf.size(), expect); });
    out.insert(out.end(), d.begin(), d.end());
  }
  return out;
}

Decoded decode_array(const XmlNode& da, const Context& ctx, const std::string& label) {
  return with_context(label, [&] {
    Decoded r;
    const std::string& type = da.required("type");
    TypeInfo ti;
    if (!type_info(type, ti)) throw Error("unknown data type '" + type + "'");
    if (const std::string* nc = da.attribute("NumberOfComponents")) {
      long long c;
      if (!parse_integer(*nc, c) || c < 1 || c > 1000000)
        throw Error("bad NumberOfComponents '" + *nc + "'");
      r.components = static_cast<int>(c);
    }
    r.type = (ti.is_float || ti.size == 8) ? ScalarType::Float64 : ScalarType::Int32;
    const std::string* fmt = da.attribute("format");
    std::string format = fmt ? *fmt : "ascii";
    if (format == "ascii") {
      TextTokens tok(da.text);
      for (std::string_view t = tok.next(); !t.empty(); t = tok.next()) {
        double v;
        if (!parse_double(t, v))
          throw Error("bad number '" + std::string(t.substr(0, 40)) + "' in ascii data");
        r.values.push_back(v);
      }
    } else if (format == "binary" || format == "appended") {
      std::vector<std::uint8_t> bytes;
      if (format == "binary") {
        ByteSource src(da.text);
        bytes = read_binary_payload(src, ctx);
      } else {
        long long off;
        const std::string& o = da.required("offset");
        if (!parse_integer(o, off) || off < 0) throw Error("bad offset '" + o + "'");
        if (ctx.appended_raw) {
          if (ctx.appended_base == 0) throw Error("format=\"appended\" but no <AppendedData>");
          ByteSource src(*ctx.bytes, ctx.appended_base + static_cast<std::size_t>(off));
          bytes = read_binary_payload(src, ctx);
        } else {
          if (ctx.appended_b64.empty()) throw Error("format=\"appended\" but no <AppendedData>");
          if (static_cast<std::size_t>(off) > ctx.appended_b64.size())
            throw Error("offset " + o + " is beyond the appended data");
          ByteSource src(ctx.appended_b64.substr(static_cast<std::size_t>(off)));
          bytes = read_binary_payload(src, ctx);
        }
      }
      if (bytes.size() % static_cast<std::size_t>(ti.size) != 0)
        throw Error(std::to_string(bytes.size()) + " bytes is not a whole number of " + type +
                    " values");
      std::size_t n = bytes.size() / static_cast<std::size_t>(ti.size);
      r.values.resize(n);
      if (type == "Float64" && !ctx.swap) {
        if (!bytes.empty()) std::memcpy(r.values.data(), bytes.data(), bytes.size());
      } else {
        for (std::size_t i = 0; i < n; ++i)
          r.values[i] = scalar_at(bytes.data() + i * ti.size, ti, ctx.swap);
      }
    } else {
      throw Error("unknown format '" + format + "'");
    }
    if (r.values.size() % static_cast<std::size_t>(r.components) != 0)
      throw Error(std::to_string(r.values.size()) + " values do not make whole tuples of " +
                  std::to_string(r.components) + " components");
    return r;
  });
}

std::string array_name(const XmlNode& da) {
  const std::string* n = da.attribute("Name");
  return n ? *n : std::string();
}

void check_tuples(const Decoded& d, std::size_t expected, const std::string& name) {
  std::size_t t = d.values.size() / static_cast<std::size_t>(d.components);
  if (t != expected)
    throw Error("array '" + name + "' has " + std::to_string(t) + " tuples, expected " +
                std::to_string(expected));
}

long long count_attr(const XmlNode& n, const char* key) {
  const std::string& v = n.required(key);
  long long c;
  if (!parse_integer(v, c) || c < 0 || c > (1ll << 40))
    throw Error("bad " + std::string(key) + " '" + v + "'");
  return c;
}

// `source` is not repeated in messages: read_mesh() already names the file.
Mesh parse(const std::string& bytes) {
  {
    XmlDocument doc = xml_parse(bytes, "AppendedData");
    const XmlNode& root = *doc.root;
    if (root.name != "VTKFile")
      throw Error("root element is <" + root.name + ">, expected <VTKFile>");
    const std::string* type = root.attribute("type");
    if (!type || *type != "UnstructuredGrid")
      throw Error("VTKFile type '" + (type ? *type : std::string()) +
                  "' is not supported (only UnstructuredGrid)");
    Context ctx;
    ctx.bytes = &bytes;
    if (const std::string* bo = root.attribute("byte_order")) {
      if (*bo == "BigEndian")
        ctx.swap = true;
      else if (*bo != "LittleEndian")
        throw Error("unknown byte_order '" + *bo + "'");
    }
    if (const std::string* ht = root.attribute("header_type")) {
      if (*ht == "UInt64")
        ctx.header_size = 8;
      else if (*ht != "UInt32")
        throw Error("unsupported header_type '" + *ht + "'");
    }
    if (const std::string* c = root.attribute("compressor")) {
      if (*c == "vtkZLibDataCompressor")
        ctx.compressed = true;
      else if (!c->empty())
        throw Error("unsupported compressor '" + *c + "' (only vtkZLibDataCompressor)");
    }
    if (doc.stopped) {
      const std::string* enc = doc.stopped->attribute("encoding");
      std::size_t p = *doc.stop_offset;
      while (p < bytes.size() && bytes[p] != '_') {
        if (!std::isspace(static_cast<unsigned char>(bytes[p])))
          throw Error("<AppendedData> does not start with '_'");
        ++p;
      }
      if (p >= bytes.size()) throw Error("<AppendedData> is empty");
      if (enc && *enc == "raw") {
        ctx.appended_raw = true;
        ctx.appended_base = p + 1;
      } else if (!enc || *enc == "base64") {
        std::size_t e = bytes.find("</AppendedData>", p + 1);
        if (e == std::string::npos) e = bytes.size();
        ctx.appended_b64 = std::string_view(bytes).substr(p + 1, e - p - 1);
        if (ctx.appended_b64.empty()) ctx.appended_b64 = std::string_view(" ", 1);
      } else {
        throw Error("unknown AppendedData encoding '" + *enc + "'");
      }
    }
    const XmlNode* grid = root.child("UnstructuredGrid");
    if (!grid) throw Error("no <UnstructuredGrid> element");
    Mesh m;
    if (const XmlNode* fd = grid->child("FieldData")) {
      for (const XmlNode* da : fd->children_named("DataArray")) {
        std::string name = array_name(*da);
        Decoded d = decode_array(*da, ctx, "field array '" + name + "'");
        if (const std::string* nt = da->attribute("NumberOfTuples")) {
          long long t;
          if (parse_integer(*nt, t)) check_tuples(d, static_cast<std::size_t>(t), name);
        }
        m.field_data[name] = DataArray{d.components, std::move(d.values), d.type};
      }
      // TimeValue written from GA is derived (see the writer).
      auto tv = m.field_data.find("TimeValue"), ga = m.field_data.find("GA");
      if (tv != m.field_data.end() && ga != m.field_data.end() && tv->second.values.size() == 1 &&
          tv->second.values == ga->second.values)
        m.field_data.erase(tv);
    }
    auto pieces = grid->children_named("Piece");
    if (pieces.empty()) throw Error("no <Piece> element");
    if (pieces.size() > 1)
      throw Error(std::to_string(pieces.size()) + " pieces; only single-piece files are supported");
    const XmlNode& piece = *pieces[0];
    const long long npts = count_attr(piece, "NumberOfPoints");
    const long long ncells = count_attr(piece, "NumberOfCells");

    const XmlNode* points = piece.child("Points");
    if (!points) throw Error("no <Points> element");
    const XmlNode* pda = points->child("DataArray");
    if (!pda) throw Error("<Points> has no DataArray");
    Decoded p = decode_array(*pda, ctx, "Points");
    // Some writers omit NumberOfComponents on Points.
    if (p.components == 1 && !pda->attribute("NumberOfComponents") &&
        p.values.size() == static_cast<std::size_t>(npts) * 3)
      p.components = 3;
    if (p.components != 3)
      throw Error("Points have " + std::to_string(p.components) + " components, expected 3");
    check_tuples(p, static_cast<std::size_t>(npts), "Points");
    m.points.resize(npts, 3);
    std::copy(p.values.begin(), p.values.end(), m.points.data());

    const XmlNode* cells = piece.child("Cells");
    if (!cells && ncells > 0) throw Error("no <Cells> element");
    Decoded conn, offs, types;
    bool have[3] = {false, false, false};
    if (cells)
      for (const XmlNode* da : cells->children_named("DataArray")) {
        std::string name = array_name(*da);
        if (name == "connectivity")
          conn = decode_array(*da, ctx, name), have[0] = true;
        else if (name == "offsets")
          offs = decode_array(*da, ctx, name), have[1] = true;
        else if (name == "types")
          types = decode_array(*da, ctx, name), have[2] = true;
      }
    if (ncells > 0) {
      const char* names[3] = {"connectivity", "offsets", "types"};
      for (int i = 0; i < 3; ++i)
        if (!have[i]) throw Error(std::string("<Cells> lacks the '") + names[i] + "' array");
    }
    check_tuples(offs, static_cast<std::size_t>(ncells), "offsets");
    check_tuples(types, static_cast<std::size_t>(ncells), "types");
    int k = 3;
    if (ncells > 0) {
      const int t0 = types.values[0] == kVtkTetra ? kVtkTetra : kVtkTriangle;
      for (long long c = 0; c < ncells; ++c) {
        const double tv = types.values[c];
        const int t = tv >= 0 && tv < 256 ? static_cast<int>(tv) : -1;
        if (t != kVtkTetra && t != kVtkTriangle)
          throw Error("cell " + std::to_string(c) + " has VTK cell type " + std::to_string(t) +
                      "; only triangles (5) and tetrahedra (10) are supported");
        if (t != t0)
          throw Error("mixed cell types: cell 0 has VTK type " + std::to_string(t0) + ", cell " +
                      std::to_string(c) + " has type " + std::to_string(t) +
                      " (a mesh holds only triangles or only tetrahedra)");
      }
      k = t0 == kVtkTetra ? 4 : 3;
    }
    if (conn.values.size() != static_cast<std::size_t>(ncells * k))
      throw Error("array 'connectivity' has " + std::to_string(conn.values.size()) +
                  " values, expected " + std::to_string(ncells * k));
    for (long long c = 0; c < ncells; ++c)
      if (offs.values[c] != static_cast<double>((c + 1) * k))
        throw Error("array 'offsets': cell " + std::to_string(c) + " ends at " +
                    format_number(offs.values[c]) + ", expected " + std::to_string((c + 1) * k));
    m.cells.resize(ncells, k);
    for (std::size_t i = 0; i < conn.values.size(); ++i) {
      double v = conn.values[i];
      if (!(v >= 0 && v < static_cast<double>(npts)))
        throw Error("cell " + std::to_string(i / k) + " refers to vertex " + format_number(v) +
                    ", out of range [0, " + std::to_string(npts) + ")");
      m.cells.data()[i] = static_cast<int>(v);
    }

    auto data_section = [&](const char* tag, DataMap& map, std::size_t expected) {
      const XmlNode* s = piece.child(tag);
      if (!s) return;
      for (const XmlNode* da : s->children_named("DataArray")) {
        std::string name = array_name(*da);
        Decoded d = decode_array(*da, ctx, "array '" + name + "'");
        check_tuples(d, expected, name);
        map[name] = DataArray{d.components, std::move(d.values), d.type};
      }
    };
    data_section("PointData", m.point_data, static_cast<std::size_t>(npts));
    data_section("CellData", m.cell_data, static_cast<std::size_t>(ncells));
    return m;
  }
}

// A reader hands out valid meshes only: binary data can hold NaN or infinite
// coordinates and values, which parsing alone lets through (found by
// tests/fuzz/fuzz_vtu.cpp).
Mesh read(const std::string& bytes, const std::string& /*source*/) {
  Mesh m = parse(bytes);
  validate(m);
  return m;
}

bool sniff(std::string_view head) {
  return head.find("<VTKFile") != std::string_view::npos &&
         head.find("UnstructuredGrid") != std::string_view::npos;
}

}  // namespace

const MeshFormat& vtu_format() {
  static const MeshFormat f{"vtu", {".vtu"}, true, true, sniff, read, write};
  return f;
}

}  // namespace foldkit

// GIFTI surfaces (.gii).
//
// Reader: the first NIFTI_INTENT_POINTSET array (#V x 3) and the first
// NIFTI_INTENT_TRIANGLE array (#F x 3, 0-based); Encoding ASCII, Base64Binary
// or GZipBase64Binary (zlib or gzip streams); DataType UINT8, INT8, INT16,
// UINT16, INT32, UINT32, INT64, UINT64, FLOAT32, FLOAT64; both byte orders;
// RowMajorOrder and ColumnMajorOrder (FreeSurfer/BrainGrowth files are
// column-major). Every other array with Dim0 == #V becomes point data, named
// by its MetaData "Name" entry, else by its intent ("shape", ...). File-level
// MetaData entries whose value is a list of numbers become field data.
// The coordinate transform matrix is not applied (as nibabel and Workbench).
//
// Writer: Base64Binary, row-major, little-endian; coordinates and Float64
// point data as FLOAT32 (the type GIFTI tools expect), Int32 point data as
// INT32, triangles INT32; field data as file MetaData. Cell data has no
// place in GIFTI and is not written. Surfaces only.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "core/text_tokens.hpp"
#include "io/base64.hpp"
#include "io/formats.hpp"
#include "io/xml_scan.hpp"
#include "io/zlib_codec.hpp"

static_assert(std::endian::native == std::endian::little, "foldkit assumes a little-endian host");

namespace foldkit {
namespace {

struct NiftiType {
  const char* name;
  int size;
  bool is_float, is_signed;
};
constexpr NiftiType kTypes[] = {
    {"NIFTI_TYPE_UINT8", 1, false, false}, {"NIFTI_TYPE_INT8", 1, false, true},
    {"NIFTI_TYPE_INT16", 2, false, true},  {"NIFTI_TYPE_UINT16", 2, false, false},
    {"NIFTI_TYPE_INT32", 4, false, true},  {"NIFTI_TYPE_UINT32", 4, false, false},
    {"NIFTI_TYPE_INT64", 8, false, true},  {"NIFTI_TYPE_UINT64", 8, false, false},
    {"NIFTI_TYPE_FLOAT32", 4, true, true}, {"NIFTI_TYPE_FLOAT64", 8, true, true},
};

double value_at(const std::uint8_t* p, const NiftiType& t, bool swap) {
  std::uint8_t b[8];
  if (swap)
    for (int i = 0; i < t.size; ++i) b[i] = p[t.size - 1 - i];
  else
    std::memcpy(b, p, static_cast<std::size_t>(t.size));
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
  std::memcpy(&u, b, static_cast<std::size_t>(t.size));
  if (t.is_signed && t.size < 8 && (u >> (8 * t.size - 1)) & 1) u |= ~0ull << (8 * t.size);
  return t.is_signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
}

struct GiftiArray {
  std::string intent, name;
  std::vector<long long> dims;
  std::vector<double> values;  // row-major
  bool is_integer = false;
};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// Name/Value pairs of a <MetaData> element.
std::vector<std::pair<std::string, std::string>> metadata(const XmlNode* md) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!md) return out;
  for (const XmlNode* e : md->children_named("MD")) {
    const XmlNode* n = e->child("Name");
    const XmlNode* v = e->child("Value");
    if (n) out.emplace_back(trim(n->text), v ? trim(v->text) : std::string());
  }
  return out;
}

GiftiArray decode(const XmlNode& da) {
  GiftiArray a;
  const std::string* intent = da.attribute("Intent");
  a.intent = intent ? *intent : "NIFTI_INTENT_NONE";
  for (const auto& [k, v] : metadata(da.child("MetaData")))
    if (k == "Name") a.name = v;
  const std::string& dtype = da.required("DataType");
  const NiftiType* t = nullptr;
  for (const auto& c : kTypes)
    if (dtype == c.name) t = &c;
  if (!t) throw Error("unsupported DataType '" + dtype + "'");
  a.is_integer = !t->is_float;
  long long dimensionality = 1;
  if (const std::string* d = da.attribute("Dimensionality"))
    if (!parse_integer(*d, dimensionality) || dimensionality < 1 || dimensionality > 6)
      throw Error("bad Dimensionality '" + *d + "'");
  long long count = 1;
  for (long long i = 0; i < dimensionality; ++i) {
    const std::string& d = da.required("Dim" + std::to_string(i));
    long long n;
    if (!parse_integer(d, n) || n < 0 || n > (1ll << 34))
      throw Error("bad Dim" + std::to_string(i) + " '" + d + "'");
    a.dims.push_back(n);
    count *= n;
    if (count > (1ll << 34)) throw Error("array dimensions are implausibly large");
  }
  bool swap = false;
  if (const std::string* e = da.attribute("Endian")) {
    if (*e == "BigEndian")
      swap = true;
    else if (*e != "LittleEndian")
      throw Error("unknown Endian '" + *e + "'");
  }
  bool column_major = false;
  if (const std::string* o = da.attribute("ArrayIndexingOrder")) {
    if (*o == "ColumnMajorOrder")
      column_major = true;
    else if (*o != "RowMajorOrder")
      throw Error("unknown ArrayIndexingOrder '" + *o + "'");
  }
  const XmlNode* data = da.child("Data");
  std::string_view text = data ? data->text : std::string_view();
  const std::string* enc_attr = da.attribute("Encoding");
  const std::string enc = enc_attr ? *enc_attr : "ASCII";
  // Refuse sizes the data cannot hold before allocating for them.
  const double room = enc == "ASCII"              ? text.size() / 2.0 + 1
                      : enc == "Base64Binary"     ? text.size() * 0.75 / t->size + 1
                      : enc == "GZipBase64Binary" ? text.size() * 0.75 * 1100 / t->size + 1024
                                                  : 0;
  if (enc != "ExternalFileBinary" && count > 1000000 && static_cast<double>(count) > room)
    throw Error("dimensions claim " + std::to_string(count) + " values, more than the " +
                std::to_string(text.size()) + " characters of data can hold");
  std::vector<double> raw;
  raw.reserve(static_cast<std::size_t>(count));
  if (enc == "ASCII") {
    TextTokens tok(text);
    for (std::string_view s = tok.next(); !s.empty(); s = tok.next()) {
      double v;
      if (!parse_double(s, v))
        throw Error("bad number '" + std::string(s.substr(0, 40)) + "' in ASCII data");
      raw.push_back(v);
    }
    if (static_cast<long long>(raw.size()) != count)
      throw Error("ASCII data holds " + std::to_string(raw.size()) + " values, expected " +
                  std::to_string(count));
  } else if (enc == "Base64Binary" || enc == "GZipBase64Binary") {
    std::vector<std::uint8_t> bytes =
        with_context("base64 data", [&] { return base64_decode(text); });
    const std::size_t expected = static_cast<std::size_t>(count) * t->size;
    if (enc == "GZipBase64Binary")
      bytes = with_context("compressed data",
                           [&] { return zlib_uncompress(bytes.data(), bytes.size(), expected); });
    if (bytes.size() != expected)
      throw Error("data holds " + std::to_string(bytes.size()) + " bytes, expected " +
                  std::to_string(expected) + " for " + std::to_string(count) + " " + dtype +
                  " values");
    for (long long i = 0; i < count; ++i)
      raw.push_back(value_at(bytes.data() + i * t->size, *t, swap));
  } else if (enc == "ExternalFileBinary") {
    throw Error("external data files (Encoding ExternalFileBinary) are not supported");
  } else {
    throw Error("unknown Encoding '" + enc + "'");
  }
  if (column_major && a.dims.size() == 2 && a.dims[1] > 1) {
    const long long d0 = a.dims[0], d1 = a.dims[1];
    a.values.resize(raw.size());
    for (long long i = 0; i < d0; ++i)
      for (long long j = 0; j < d1; ++j) a.values[i * d1 + j] = raw[j * d0 + i];
  } else if (column_major && a.dims.size() > 2) {
    throw Error("column-major arrays of more than 2 dimensions are not supported");
  } else {
    a.values = std::move(raw);
  }
  return a;
}

long long cols(const GiftiArray& a) {
  return a.dims.size() >= 2 ? a.dims[1] : 1;
}

Mesh read(const std::string& bytes, const std::string&) {
  XmlDocument doc = xml_parse(bytes);
  const XmlNode& root = *doc.root;
  if (root.name != "GIFTI") throw Error("root element is <" + root.name + ">, expected <GIFTI>");
  std::vector<GiftiArray> arrays;
  auto das = root.children_named("DataArray");
  for (std::size_t i = 0; i < das.size(); ++i) {
    const std::string* intent = das[i]->attribute("Intent");
    arrays.push_back(with_context("DataArray " + std::to_string(i) + " (" +
                                      (intent ? *intent : std::string("no intent")) + ")",
                                  [&] { return decode(*das[i]); }));
  }
  const GiftiArray *pts = nullptr, *tri = nullptr;
  for (const auto& a : arrays) {
    if (!pts && a.intent == "NIFTI_INTENT_POINTSET") pts = &a;
    if (!tri && a.intent == "NIFTI_INTENT_TRIANGLE") tri = &a;
  }
  if (!pts) throw Error("no DataArray with Intent NIFTI_INTENT_POINTSET");
  if (!tri) throw Error("no DataArray with Intent NIFTI_INTENT_TRIANGLE (not a surface?)");
  if (pts->dims.size() != 2 || pts->dims[1] != 3)
    throw Error("NIFTI_INTENT_POINTSET array is not #V x 3");
  if (tri->dims.size() != 2 || tri->dims[1] != 3)
    throw Error("NIFTI_INTENT_TRIANGLE array is not #F x 3");
  Mesh m;
  const long long nv = pts->dims[0], nf = tri->dims[0];
  m.points.resize(nv, 3);
  std::copy(pts->values.begin(), pts->values.end(), m.points.data());
  m.cells.resize(nf, 3);
  for (std::size_t i = 0; i < tri->values.size(); ++i) {
    double v = tri->values[i];
    if (!(v >= 0 && v < static_cast<double>(nv)) || v != std::floor(v))
      throw Error("triangle " + std::to_string(i / 3) + " refers to vertex " + format_number(v) +
                  ", out of range [0, " + std::to_string(nv) + ")");
    m.cells.data()[i] = static_cast<int>(v);
  }
  for (const auto& a : arrays) {
    if (&a == pts || &a == tri || a.dims.empty() || a.dims[0] != nv || a.dims.size() > 2) continue;
    std::string name = a.name;
    if (name.empty()) {
      name = a.intent.rfind("NIFTI_INTENT_", 0) == 0 ? a.intent.substr(13) : a.intent;
      std::transform(name.begin(), name.end(), name.begin(),
                     [](unsigned char c) { return std::tolower(c); });
    }
    std::string unique = name;
    for (int k = 2; m.point_data.count(unique); ++k) unique = name + "_" + std::to_string(k);
    m.point_data[unique] = DataArray{static_cast<int>(cols(a)), a.values,
                                     a.is_integer ? ScalarType::Int32 : ScalarType::Float64};
  }
  for (const auto& [k, v] : metadata(root.child("MetaData"))) {
    TextTokens tok(v);
    std::vector<double> vals;
    bool numeric = true;
    for (std::string_view s = tok.next(); !s.empty(); s = tok.next()) {
      double x;
      if (!parse_double(s, x) || !std::isfinite(x)) {
        numeric = false;
        break;
      }
      vals.push_back(x);
    }
    if (numeric && !vals.empty() && !k.empty())
      m.field_data[k] = DataArray{1, std::move(vals), ScalarType::Float64};
  }
  return m;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

void append_array(std::string& out, const char* intent, const char* dtype, long long d0,
                  long long d1, const std::string& name, const void* data, std::size_t nbytes) {
  out += "  <DataArray Intent=\"";
  out += intent;
  out += "\" DataType=\"";
  out += dtype;
  out += "\" ArrayIndexingOrder=\"RowMajorOrder\" Dimensionality=\"";
  out += d1 > 1 ? "2" : "1";
  out += "\" Dim0=\"" + std::to_string(d0) + "\"";
  if (d1 > 1) out += " Dim1=\"" + std::to_string(d1) + "\"";
  out +=
      " Encoding=\"Base64Binary\" Endian=\"LittleEndian\" ExternalFileName=\"\" "
      "ExternalFileOffset=\"\">\n";
  if (name.empty()) {
    out += "    <MetaData/>\n";
  } else {
    out += "    <MetaData>\n      <MD>\n        <Name>Name</Name>\n        <Value>" +
           xml_escape(name) + "</Value>\n      </MD>\n    </MetaData>\n";
  }
  if (std::strcmp(intent, "NIFTI_INTENT_POINTSET") == 0)
    out +=
        "    <CoordinateSystemTransformMatrix>\n"
        "      <DataSpace>NIFTI_XFORM_UNKNOWN</DataSpace>\n"
        "      <TransformedSpace>NIFTI_XFORM_UNKNOWN</TransformedSpace>\n"
        "      <MatrixData>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</MatrixData>\n"
        "    </CoordinateSystemTransformMatrix>\n";
  out += "    <Data>" + base64_encode(data, nbytes) + "</Data>\n  </DataArray>\n";
}

std::vector<float> to_float32(const double* v, std::size_t n, const std::string& what) {
  std::vector<float> f(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::fabs(v[i]) > std::numeric_limits<float>::max())
      throw Error(what + ": value " + format_number(v[i]) + " does not fit in FLOAT32");
    f[i] = static_cast<float>(v[i]);
  }
  return f;
}

void write(const Mesh& m, std::ostream& os) {
  validate(m);
  if (!m.is_surface() && m.num_cells() > 0) throw Error("GIFTI holds triangle surfaces only");
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!DOCTYPE GIFTI SYSTEM \"http://www.nitrc.org/frs/download.php/115/gifti.dtd\">\n";
  out += "<GIFTI Version=\"1.0\" NumberOfDataArrays=\"" + std::to_string(2 + m.point_data.size()) +
         "\">\n";
  if (m.field_data.empty()) {
    out += "  <MetaData/>\n";
  } else {
    out += "  <MetaData>\n";
    for (const auto& [k, a] : m.field_data) {
      std::string v;
      for (std::size_t i = 0; i < a.values.size(); ++i) {
        if (i) v += ' ';
        append_number(v, a.values[i]);
      }
      out += "    <MD>\n      <Name>" + xml_escape(k) + "</Name>\n      <Value>" + v +
             "</Value>\n    </MD>\n";
    }
    out += "  </MetaData>\n";
  }
  out += "  <LabelTable/>\n";
  auto p = to_float32(m.points.data(), static_cast<std::size_t>(m.points.size()), "points");
  append_array(out, "NIFTI_INTENT_POINTSET", "NIFTI_TYPE_FLOAT32", m.num_points(), 3, "", p.data(),
               p.size() * 4);
  std::vector<std::int32_t> t(m.cells.data(), m.cells.data() + m.cells.size());
  append_array(out, "NIFTI_INTENT_TRIANGLE", "NIFTI_TYPE_INT32", m.num_cells(), 3, "", t.data(),
               t.size() * 4);
  for (const auto& [name, a] : m.point_data) {
    const char* intent = a.components == 1 ? "NIFTI_INTENT_SHAPE" : "NIFTI_INTENT_VECTOR";
    if (a.type == ScalarType::Int32) {
      std::vector<std::int32_t> v(a.values.size());
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!(a.values[i] >= std::numeric_limits<std::int32_t>::min() &&
              a.values[i] <= std::numeric_limits<std::int32_t>::max()))
          throw Error("point array '" + name + "' is Int32 but holds " +
                      format_number(a.values[i]));
        v[i] = static_cast<std::int32_t>(a.values[i]);
      }
      append_array(out, a.components == 1 ? "NIFTI_INTENT_NONE" : intent, "NIFTI_TYPE_INT32",
                   static_cast<long long>(a.tuples()), a.components, name, v.data(), v.size() * 4);
    } else {
      auto v = to_float32(a.values.data(), a.values.size(), "point array '" + name + "'");
      append_array(out, intent, "NIFTI_TYPE_FLOAT32", static_cast<long long>(a.tuples()),
                   a.components, name, v.data(), v.size() * 4);
    }
  }
  out += "</GIFTI>\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

bool sniff(std::string_view head) {
  return head.find("<GIFTI") != std::string_view::npos;
}

}  // namespace

const MeshFormat& gifti_format() {
  static const MeshFormat f{"gii", {".gii"}, false, false, sniff, read, write};
  return f;
}

}  // namespace foldkit

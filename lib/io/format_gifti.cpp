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
  MetaMap meta;               // MetaData other than Name
  MetaMap coordinate_system;  // gifti:DataSpace, gifti:TransformedSpace, gifti:MatrixData
};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// Character data with the XML entities decoded (the scanner keeps them; a
// literal "&amp;" inside a CDATA section would be decoded too, which no
// GIFTI writer we know produces).
std::string decode_text(std::string_view v) {
  std::string out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t semi = v[i] == '&' ? v.find(';', i) : std::string_view::npos;
    if (semi == std::string_view::npos || semi - i > 10) {
      out += v[i];
      continue;
    }
    const std::string_view ent = v.substr(i + 1, semi - i - 1);
    unsigned long code = 0;
    if (ent == "amp")
      code = '&';
    else if (ent == "lt")
      code = '<';
    else if (ent == "gt")
      code = '>';
    else if (ent == "quot")
      code = '"';
    else if (ent == "apos")
      code = '\'';
    else if (ent.size() > 1 && ent[0] == '#') {
      const bool hex = ent[1] == 'x' || ent[1] == 'X';
      const std::string digits(ent.substr(hex ? 2 : 1));
      char* stop = nullptr;
      code = digits.empty() ? 0 : std::strtoul(digits.c_str(), &stop, hex ? 16 : 10);
      if (!stop || *stop || code > 0x10FFFF) code = 0;
    }
    if (code == 0) {
      out += v[i];
      continue;
    }
    // UTF-8 encoding of the code point.
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
    i = semi;
  }
  return out;
}

// Name/Value pairs of a <MetaData> element.
std::vector<std::pair<std::string, std::string>> metadata(const XmlNode* md) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!md) return out;
  for (const XmlNode* e : md->children_named("MD")) {
    const XmlNode* n = e->child("Name");
    const XmlNode* v = e->child("Value");
    if (n) out.emplace_back(decode_text(trim(n->text)), v ? decode_text(trim(v->text)) : "");
  }
  return out;
}

// The numbers of a whitespace-separated list; false if any token is not a
// finite number or the list is empty.
bool numbers(std::string_view text, std::vector<double>& out) {
  TextTokens tok(text);
  out.clear();
  for (std::string_view s = tok.next(); !s.empty(); s = tok.next()) {
    double x;
    if (!parse_double(s, x) || !std::isfinite(x)) return false;
    out.push_back(x);
  }
  return !out.empty();
}

GiftiArray decode(const XmlNode& da) {
  GiftiArray a;
  const std::string* intent = da.attribute("Intent");
  a.intent = intent ? *intent : "NIFTI_INTENT_NONE";
  for (const auto& [k, v] : metadata(da.child("MetaData"))) {
    if (k == "Name")
      a.name = v;
    else if (!k.empty())
      a.meta[k] = v;
  }
  if (const XmlNode* cs = da.child("CoordinateSystemTransformMatrix")) {
    const XmlNode* ds = cs->child("DataSpace");
    const XmlNode* ts = cs->child("TransformedSpace");
    const XmlNode* md = cs->child("MatrixData");
    if (ds) a.coordinate_system["gifti:DataSpace"] = decode_text(trim(ds->text));
    if (ts) a.coordinate_system["gifti:TransformedSpace"] = decode_text(trim(ts->text));
    std::vector<double> mat;
    if (md) {
      if (!numbers(md->text, mat) || mat.size() != 16)
        throw Error("CoordinateSystemTransformMatrix: MatrixData is not 16 numbers");
      std::string text;
      for (std::size_t i = 0; i < mat.size(); ++i) {
        if (i) text += ' ';
        append_number(text, mat[i]);
      }
      a.coordinate_system["gifti:MatrixData"] = text;
    }
  }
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
  // A file must never make us open another path (a GIFTI from elsewhere
  // could name /etc/shadow or a device): any named external file is refused,
  // whatever the encoding says.
  if (const std::string* ext = da.attribute("ExternalFileName"); ext && !ext->empty())
    throw Error("the array names an external data file '" + *ext +
                "'; external data files are not read (docs/design.md section 6.3)");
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
  for (std::size_t i = 0; i < pts->values.size(); ++i)
    if (!std::isfinite(pts->values[i]))
      throw Error("vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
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
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (!std::isfinite(a.values[i]))
        throw Error("point array '" + name + "' has a non-finite value at vertex " +
                    std::to_string(i / static_cast<std::size_t>(cols(a))));
    std::string unique = name;
    for (int k = 2; m.point_data.count(unique); ++k) unique = name + "_" + std::to_string(k);
    m.point_data[unique] = DataArray{static_cast<int>(cols(a)), a.values,
                                     a.is_integer ? ScalarType::Int32 : ScalarType::Float64};
    if (!a.meta.empty()) m.point_metadata[unique] = a.meta;
  }
  for (const auto& [k, v] : metadata(root.child("MetaData"))) {
    if (k.empty()) continue;
    std::vector<double> vals;
    if (numbers(v, vals))
      m.field_data[k] = DataArray{1, std::move(vals), ScalarType::Float64};
    else
      m.metadata[k] = v;
  }
  // Workbench and FreeSurfer keep the structure on the POINTSET array: it
  // joins the file-level entries (which win when both are present).
  for (const auto& [k, v] : pts->meta)
    if (!m.metadata.count(k) && !m.field_data.count(k)) m.metadata[k] = v;
  for (const auto& [k, v] : pts->coordinate_system) m.metadata[k] = v;
  if (const XmlNode* table = root.child("LabelTable")) {
    for (const XmlNode* l : table->children_named("Label")) {
      const std::string* key = l->attribute("Key");
      if (!key) key = l->attribute("Index");  // GIFTI 1.0 drafts
      long long k;
      if (!key || !parse_integer(*key, k) || k < std::numeric_limits<int>::min() ||
          k > std::numeric_limits<int>::max())
        throw Error("LabelTable: <Label> (line " + std::to_string(l->line) +
                    ") lacks an integer Key");
      Label lab;
      lab.name = decode_text(trim(l->text));
      double* channels[4] = {&lab.red, &lab.green, &lab.blue, &lab.alpha};
      const char* names[4] = {"Red", "Green", "Blue", "Alpha"};
      for (int c = 0; c < 4; ++c)
        if (const std::string* a = l->attribute(names[c]))
          if (!parse_double(*a, *channels[c]) || !(*channels[c] >= 0 && *channels[c] <= 1))
            throw Error("LabelTable: label " + std::to_string(k) + " has " + names[c] + " '" + *a +
                        "', expected a number in [0, 1]");
      m.labels[static_cast<int>(k)] = lab;
    }
  }
  return m;
}

// What one file holds (docs/design.md section 3.2): everything (.gii), the
// geometry (.surf.gii), scalar measures (.shape.gii) or labels (.label.gii).
enum class Part { All, Geometry, Shape, Label };

// The structure entries Workbench looks for on the POINTSET array and on
// metric and label files: the mesh's own metadata, else the primary
// structure from the hemisphere field (surface-extract: 0 both, 1 left,
// 2 right), else "Other": a mesh that does not say it is a cortex (a
// sphere, an imported surface) gets Workbench's structure for anything
// else, rather than none, which Workbench shows as "Invalid"
// (docs/design.md section 3.2).
MetaMap structure_of(const Mesh& m) {
  MetaMap s;
  for (const char* k :
       {"AnatomicalStructurePrimary", "AnatomicalStructureSecondary", "GeometricType"}) {
    auto it = m.metadata.find(k);
    if (it != m.metadata.end()) s[k] = it->second;
  }
  if (!s.count("AnatomicalStructurePrimary")) {
    const double h = m.field_or("hemisphere", -1);
    if (h == 0) s["AnatomicalStructurePrimary"] = "Cortex";
    if (h == 1) s["AnatomicalStructurePrimary"] = "CortexLeft";
    if (h == 2) s["AnatomicalStructurePrimary"] = "CortexRight";
    if (!s.count("AnatomicalStructurePrimary")) s["AnatomicalStructurePrimary"] = "Other";
  }
  return s;
}

void append_metadata(std::string& out, const MetaMap& md, const char* indent,
                     const std::string& name = "") {
  const std::string in = indent;
  if (md.empty() && name.empty()) {
    out += in + "<MetaData/>\n";
    return;
  }
  out += in + "<MetaData>\n";
  auto entry = [&](const std::string& k, const std::string& v) {
    out += in + "  <MD>\n" + in + "    <Name>" + xml_escape(k) + "</Name>\n" + in + "    <Value>" +
           xml_escape(v) + "</Value>\n" + in + "  </MD>\n";
  };
  if (!name.empty()) entry("Name", name);
  for (const auto& [k, v] : md)
    if (name.empty() || k != "Name") entry(k, v);
  out += in + "</MetaData>\n";
}

// File-level entries: field data as numbers, then the text metadata (the
// coordinate system excluded: it has its own element), the structure added
// when derived from the hemisphere. A key held both as a number and as text
// is written once, as the number.
MetaMap file_metadata(const Mesh& m) {
  MetaMap md;
  for (const auto& [k, a] : m.field_data) {
    std::string v;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      if (i) v += ' ';
      append_number(v, a.values[i]);
    }
    md[k] = v;
  }
  for (const auto& [k, v] : m.metadata)
    if (k.rfind("gifti:", 0) != 0 && !md.count(k)) md[k] = v;
  for (const auto& [k, v] : structure_of(m))
    if (!md.count(k)) md[k] = v;
  return md;
}

const char* const kXforms[] = {"NIFTI_XFORM_UNKNOWN", "NIFTI_XFORM_SCANNER_ANAT",
                               "NIFTI_XFORM_ALIGNED_ANAT", "NIFTI_XFORM_TALAIRACH",
                               "NIFTI_XFORM_MNI_152"};

std::string coordinate_system(const Mesh& m) {
  auto get = [&](const char* key, const char* fallback) {
    auto it = m.metadata.find(key);
    return it == m.metadata.end() ? std::string(fallback) : it->second;
  };
  const std::string ds = get("gifti:DataSpace", "NIFTI_XFORM_UNKNOWN");
  const std::string ts = get("gifti:TransformedSpace", "NIFTI_XFORM_UNKNOWN");
  for (const std::string* space : {&ds, &ts})
    if (std::find_if(std::begin(kXforms), std::end(kXforms),
                     [&](const char* x) { return *space == x; }) == std::end(kXforms))
      throw Error("coordinate space '" + *space + "' is not a NIFTI_XFORM_* code");
  const std::string mat = get("gifti:MatrixData", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1");
  std::vector<double> v;
  if (!numbers(mat, v) || v.size() != 16)
    throw Error("gifti:MatrixData '" + mat.substr(0, 60) + "' is not 16 finite numbers");
  // Four rows of four, as Workbench and nibabel write it: nibabel reads the
  // text with numpy.loadtxt, which makes one line a flat 16-vector, not 4x4.
  std::string rows;
  for (int r = 0; r < 4; ++r) {
    rows += "\n        ";
    for (int c = 0; c < 4; ++c) {
      if (c) rows += ' ';
      append_number(rows, v[static_cast<std::size_t>(r * 4 + c)]);
    }
  }
  return "    <CoordinateSystemTransformMatrix>\n      <DataSpace>" + ds +
         "</DataSpace>\n      <TransformedSpace>" + ts + "</TransformedSpace>\n      <MatrixData>" +
         rows + "\n      </MatrixData>\n    </CoordinateSystemTransformMatrix>\n";
}

void append_array(std::string& out, const char* intent, const char* dtype, long long d0,
                  long long d1, const std::string& name, const MetaMap& meta,
                  const std::string& transform, const void* data, std::size_t nbytes) {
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
  append_metadata(out, meta, "    ", name);
  out += transform;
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

std::vector<std::int32_t> to_int32(const DataArray& a, const std::string& name) {
  std::vector<std::int32_t> v(a.values.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(a.values[i] >= std::numeric_limits<std::int32_t>::min() &&
          a.values[i] <= std::numeric_limits<std::int32_t>::max()))
      throw Error("point array '" + name + "' is Int32 but holds " + format_number(a.values[i]));
    v[i] = static_cast<std::int32_t>(a.values[i]);
  }
  return v;
}

// A colour per label value that does not depend on which other values
// occur: hue stepped by the golden ratio, channels to 3 decimals.
Label default_label(const std::string& prefix, int key) {
  double h = std::fmod(0.5 + key * 0.6180339887498949, 1.0);
  if (h < 0) h += 1;
  const double s = 0.7, v = 0.9;
  const int sector = static_cast<int>(h * 6) % 6;
  const double f = h * 6 - std::floor(h * 6);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  auto r3 = [](double x) { return std::round(x * 1000) / 1000; };
  return Label{prefix + "_" + std::to_string(key), r3(rgb[sector][0]), r3(rgb[sector][1]),
               r3(rgb[sector][2]), 1.0};
}

// The table of a .label.gii: the mesh's labels, plus a default entry for
// every value of a label array that has none (named <array>_<value> when
// there is one label array, label_<value> otherwise).
std::map<int, Label> label_table(const Mesh& m, const std::vector<std::string>& arrays) {
  std::map<int, Label> table = m.labels;
  const std::string prefix = arrays.size() == 1 ? arrays[0] : "label";
  for (const auto& name : arrays)
    for (double v : m.point_data.at(name).values) {
      const int k = static_cast<int>(v);
      if (!table.count(k)) table[k] = default_label(prefix, k);
    }
  return table;
}

void append_label_table(std::string& out, const std::map<int, Label>& table) {
  if (table.empty()) {
    out += "  <LabelTable/>\n";
    return;
  }
  out += "  <LabelTable>\n";
  for (const auto& [k, l] : table) {
    for (double c : {l.red, l.green, l.blue, l.alpha})
      if (!(c >= 0 && c <= 1))
        throw Error("label " + std::to_string(k) + " ('" + l.name + "') has a colour channel " +
                    format_number(c) + " outside [0, 1]");
    out += "    <Label Key=\"" + std::to_string(k) + "\" Red=\"" + format_number(l.red) +
           "\" Green=\"" + format_number(l.green) + "\" Blue=\"" + format_number(l.blue) +
           "\" Alpha=\"" + format_number(l.alpha) + "\">" + xml_escape(l.name) + "</Label>\n";
  }
  out += "  </LabelTable>\n";
}

const MetaMap& meta_of(const Mesh& m, const std::string& name) {
  static const MetaMap none;
  auto it = m.point_metadata.find(name);
  return it == m.point_metadata.end() ? none : it->second;
}

std::string document(const Mesh& m, Part part) {
  validate(m);
  if (!m.is_surface() && m.num_cells() > 0) throw Error("GIFTI holds triangle surfaces only");
  // Which point arrays go into this file, in name order.
  std::vector<std::string> arrays;
  const char* what = part == Part::Shape ? ".shape.gii" : ".label.gii";
  for (const auto& [name, a] : m.point_data) {
    if (part == Part::Geometry) break;
    if (part == Part::Label && a.type != ScalarType::Int32) continue;
    if (part != Part::All && a.components != 1)
      throw Error(std::string(what) + " holds one value per vertex; point array '" + name +
                  "' has " + std::to_string(a.components) + " components");
    arrays.push_back(name);
  }
  if ((part == Part::Shape || part == Part::Label) && arrays.empty())
    throw Error(std::string(what) + " needs " +
                (part == Part::Label ? "an Int32 point array (labels)" : "a point array") +
                "; this mesh has none");
  const bool geometry = part == Part::All || part == Part::Geometry;
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!DOCTYPE GIFTI SYSTEM \"http://www.nitrc.org/frs/download.php/115/gifti.dtd\">\n";
  out += "<GIFTI Version=\"1.0\" NumberOfDataArrays=\"" +
         std::to_string((geometry ? 2 : 0) + arrays.size()) + "\">\n";
  const MetaMap file_md = file_metadata(m);
  if (file_md.empty())
    out += "  <MetaData/>\n";
  else
    append_metadata(out, file_md, "  ");
  append_label_table(out, part == Part::Label ? label_table(m, arrays)
                          : part == Part::All ? m.labels
                                              : std::map<int, Label>{});
  if (geometry) {
    auto p = to_float32(m.points.data(), static_cast<std::size_t>(m.points.size()), "points");
    append_array(out, "NIFTI_INTENT_POINTSET", "NIFTI_TYPE_FLOAT32", m.num_points(), 3, "",
                 structure_of(m), coordinate_system(m), p.data(), p.size() * 4);
    std::vector<std::int32_t> t(m.cells.data(), m.cells.data() + m.cells.size());
    append_array(out, "NIFTI_INTENT_TRIANGLE", "NIFTI_TYPE_INT32", m.num_cells(), 3, "", {}, "",
                 t.data(), t.size() * 4);
  }
  for (const auto& name : arrays) {
    const DataArray& a = m.point_data.at(name);
    const long long n = static_cast<long long>(a.tuples());
    // In a plain .gii, Int32 arrays are labels when the mesh has a label
    // table (as read from a label file), else plain integers.
    const char* intent = part == Part::Label           ? "NIFTI_INTENT_LABEL"
                         : part == Part::Shape         ? "NIFTI_INTENT_SHAPE"
                         : a.components != 1           ? "NIFTI_INTENT_VECTOR"
                         : a.type != ScalarType::Int32 ? "NIFTI_INTENT_SHAPE"
                         : m.labels.empty()            ? "NIFTI_INTENT_NONE"
                                                       : "NIFTI_INTENT_LABEL";
    if (a.type == ScalarType::Int32) {
      auto v = to_int32(a, name);
      append_array(out, intent, "NIFTI_TYPE_INT32", n, a.components, name, meta_of(m, name), "",
                   v.data(), v.size() * 4);
    } else {
      auto v = to_float32(a.values.data(), a.values.size(), "point array '" + name + "'");
      append_array(out, intent, "NIFTI_TYPE_FLOAT32", n, a.components, name, meta_of(m, name), "",
                   v.data(), v.size() * 4);
    }
  }
  out += "</GIFTI>\n";
  return out;
}

template <Part P>
void write(const Mesh& m, std::ostream& os) {
  const std::string out = document(m, P);
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

bool sniff(std::string_view head) {
  return head.find("<GIFTI") != std::string_view::npos;
}

}  // namespace

const MeshFormat& gifti_format() {
  static const MeshFormat f{"gii", {".gii"}, false, false, sniff, read, write<Part::All>};
  return f;
}
const MeshFormat& gifti_surface_format() {
  static const MeshFormat f{"surf.gii", {".surf.gii"},        false, false, sniff,
                            read,       write<Part::Geometry>};
  return f;
}
const MeshFormat& gifti_shape_format() {
  static const MeshFormat f{"shape.gii", {".shape.gii"},    false, false, sniff,
                            read,        write<Part::Shape>};
  return f;
}
const MeshFormat& gifti_label_format() {
  static const MeshFormat f{"label.gii", {".label.gii"},    false, false, sniff,
                            read,        write<Part::Label>};
  return f;
}

}  // namespace foldkit

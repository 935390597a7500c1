// Writes the seed corpora of the fuzz targets (make fuzz; docs/design.md
// section 6) with our own writers: fuzz_seeds DIR creates DIR/<target>/ for
// every target and small valid files in it (GIFTI's ASCII and gzip variants
// are our writer's files re-encoded; ASCII STL, ASCII VTU/VTK, grey and
// palette PNGs, which no foldkit writer produces, are built here by hand).
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "core/atomic_file.hpp"
#include "core/format_number.hpp"
#include "io/base64.hpp"
#include "io/eigenpairs_file.hpp"
#include "io/formats.hpp"
#include "io/zlib_codec.hpp"
#include "mesh/icosphere.hpp"
#include "render/png_write.hpp"

using namespace foldkit;
namespace fs = std::filesystem;

namespace {

std::string root;

void put(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(root + "/" + target);
  write_file_atomic(root + "/" + target + "/" + name, bytes);
}

std::string written(const MeshFormat& f, const Mesh& m) {
  std::ostringstream os;
  f.write(m, os);
  return os.str();
}

// The seeds of a volume-mesh target (vtu, vtk) whose files end in
// .<target>: `tets` and `sphere` by our writer f, and `ascii`, a file in
// the ASCII encoding that no foldkit writer produces.
void put_mesh_seeds(const std::string& target, const MeshFormat& f, const Mesh& tets,
                    const Mesh& sphere, const std::string& ascii) {
  put(target, "tets." + target, written(f, tets));
  put(target, "sphere." + target, written(f, sphere));
  put(target, "ascii." + target, ascii);
}

Mesh octahedron_tets() {
  Mesh m;
  m.points.resize(6, 3);
  m.points << 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1;
  m.cells.resize(4, 4);
  m.cells << 0, 1, 2, 5, 1, 3, 2, 5, 3, 4, 2, 5, 4, 0, 2, 5;
  m.cell_data["mask"] = DataArray{1, {1, 0, 1, 0}, ScalarType::Int32};
  m.point_data["k"] = DataArray{1, {1, 2, 3, 4, 5, 6}, ScalarType::Float64};
  m.set_field("GA", 22);
  return m;
}

Mesh sphere(int level) {
  Mesh m = icosphere(level);
  DataArray k{1, {}, ScalarType::Float64}, lab{1, {}, ScalarType::Int32};
  for (Eigen::Index i = 0; i < m.num_points(); ++i) {
    k.values.push_back(m.points(i, 2));
    lab.values.push_back(static_cast<double>(i % 3));
  }
  m.point_data["curv"] = k;
  m.point_data["label"] = lab;
  m.set_field("GA", 30);
  return m;
}

// Our GIFTI file with every <Data> re-encoded: "gzip" (zlib stream in
// base64) or "ascii" (the values as text, by the array's DataType).
std::string reencode_gifti(std::string s, const std::string& how) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t da = s.find("<DataArray", at); da != std::string::npos;
       da = s.find("<DataArray", at)) {
    const std::size_t b = s.find("<Data>", da) + 6, e = s.find("</Data>", b);
    std::string head = s.substr(at, b - at);
    const auto bytes = base64_decode(std::string_view(s).substr(b, e - b));
    std::string data;
    if (how == "gzip") {
      const auto z = zlib_compress(bytes.data(), bytes.size());
      data = base64_encode(z.data(), z.size());
      head.replace(head.find("\"Base64Binary\""), 14, "\"GZipBase64Binary\"");
    } else {
      const bool f32 = head.find("NIFTI_TYPE_FLOAT32") != std::string::npos;
      for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4) {
        if (f32) {
          float v;
          std::memcpy(&v, bytes.data() + i, 4);
          data += format_number(v) + (i / 4 % 3 == 2 ? "\n" : " ");
        } else {
          std::int32_t v;
          std::memcpy(&v, bytes.data() + i, 4);
          data += std::to_string(v) + (i / 4 % 3 == 2 ? "\n" : " ");
        }
      }
      head.replace(head.find("\"Base64Binary\""), 14, "\"ASCII\"");
    }
    out += head + data;
    at = e;
  }
  return out + s.substr(at);
}

std::string ascii_stl(const Mesh& m) {
  std::string s = "solid fuzz\n";
  for (Eigen::Index f = 0; f < m.num_cells(); ++f) {
    s += " facet normal 0 0 1\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto p = m.points.row(m.cells(f, k));
      s += "   vertex " + format_number(p(0)) + " " + format_number(p(1)) + " " +
           format_number(p(2)) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid fuzz\n";
}

// A PNG of colour type `ctype` (0 grey, 3 palette, 4 grey+alpha) from raw
// 8-bit samples, filter type `filter` on every row.
std::string png_of(int w, int h, int ctype, const std::string& samples, int channels,
                   const std::string& plte) {
  auto chunk = [](const std::string& type, const std::string& data) {
    std::string c(4, '\0');
    const auto n = static_cast<std::uint32_t>(data.size());
    for (int i = 0; i < 4; ++i) c[i] = static_cast<char>(n >> (24 - 8 * i));
    c += type + data;
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(c.data() + 4), n + 4);
    for (int i = 3; i >= 0; --i) c += static_cast<char>(crc >> (8 * i));
    return c;
  };
  std::string ihdr(13, '\0');
  ihdr[3] = static_cast<char>(w), ihdr[7] = static_cast<char>(h), ihdr[8] = 8,
  ihdr[9] = static_cast<char>(ctype);
  std::string raw;
  for (int y = 0; y < h; ++y)
    raw += static_cast<char>(y % 5) + samples.substr(static_cast<std::size_t>(y) * w * channels,
                                                     static_cast<std::size_t>(w) * channels);
  const auto z = zlib_compress(raw.data(), raw.size());
  std::string s = "\x89PNG\r\n\x1a\n";
  s += chunk("IHDR", ihdr);
  if (!plte.empty()) s += chunk("PLTE", plte);
  s += chunk("IDAT", std::string(z.begin(), z.end())) + chunk("IEND", "");
  return s;
}

void curv(const std::string& name, bool big_endian, int n) {
  std::string s = "\xff\xff\xff";
  auto put32 = [&](const void* p) {
    char b[4];
    std::memcpy(b, p, 4);
    if (big_endian) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
    s.append(b, 4);
  };
  const std::int32_t head[3] = {n, 2 * n - 4, 1};
  for (const auto& h : head) put32(&h);
  for (int i = 0; i < n; ++i) {
    const float v = 0.25f * static_cast<float>(i) - 1.0f;
    put32(&v);
  }
  put("freesurfer_curv", name, s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds DIR\n";
    return 2;
  }
  root = argv[1];
  try {
    const Mesh tets = octahedron_tets(), s0 = sphere(0), s1 = sphere(1);
    put_mesh_seeds(
        "vtu", vtu_format(), tets, s0,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
        "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<PointData>\n<DataArray "
        "type=\"Float64\" Name=\"k\" format=\"ascii\">1 2 3 4</DataArray>\n</PointData>\n"
        "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
        "0 0 0 1 0 0 0 1 0 0 0 1</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" "
        "Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n<DataArray type=\"Int64\" "
        "Name=\"offsets\" format=\"ascii\">4</DataArray>\n<DataArray type=\"UInt8\" "
        "Name=\"types\" format=\"ascii\">10</DataArray>\n</Cells>\n</Piece>\n"
        "</UnstructuredGrid>\n</VTKFile>\n");
    put_mesh_seeds("vtk", vtk_format(), tets, s0,
                   "# vtk DataFile Version 3.0\nfuzz\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                   "0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
                   "POINT_DATA 4\nSCALARS k float 1\nLOOKUP_TABLE default\n1 2 3 4\n"
                   "CELL_DATA 4\nFIELD f 1\nid 1 4 int\n0 1 2 3\n");
    put("gifti_base64", "sphere.gii", written(gifti_format(), s0));
    put("gifti_base64", "sphere.surf.gii", written(gifti_surface_format(), s1));
    put("gifti_base64", "sphere.shape.gii", written(gifti_shape_format(), s0));
    put("gifti_base64", "sphere.label.gii", written(gifti_label_format(), s0));
    for (const char* how : {"gzip", "ascii"}) {
      put(std::string("gifti_") + how, "sphere.gii",
          reencode_gifti(written(gifti_format(), s0), how));
      put(std::string("gifti_") + how, "sphere1.gii",
          reencode_gifti(written(gifti_format(), s1), how));
    }
    put("netgen", "tets.mesh", written(netgen_format(), tets));
    put("stl_binary", "sphere.stl", written(stl_format(), s0));
    put("stl_binary", "sphere1.stl", written(stl_format(), s1));
    put("stl_ascii", "sphere.stl", ascii_stl(s0));
    put("off", "sphere.off", written(off_format(), s0));
    put("freesurfer_surf", "lh.white", written(freesurfer_format(), s0));
    curv("lh.curv", true, 12);
    curv("le.curv", false, 12);
    // Eigenpairs of 6 and 12 vertices (values need not be a real spectrum).
    for (int nv : {6, 12}) {
      const int n = nv / 3;
      Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(n, 0, n - 1);
      Eigen::MatrixXd vectors = Eigen::MatrixXd::Random(nv, n);
      const std::string dir = root + "/eigenpairs";
      fs::create_directories(dir);
      write_eigenpairs(dir + "/v" + std::to_string(nv) + ".bin", values, vectors, 1234567 + nv);
    }
    Image rgb(4, 3, 3), rgba(3, 2, 4);
    for (std::size_t i = 0; i < rgb.pixels.size(); ++i)
      rgb.pixels[i] = static_cast<std::uint8_t>(i * 17);
    for (std::size_t i = 0; i < rgba.pixels.size(); ++i)
      rgba.pixels[i] = static_cast<std::uint8_t>(255 - i * 9);
    put("png", "rgb.png", png_encode(rgb));
    put("png", "rgba.png", png_encode(rgba));
    put("png", "grey.png",
        png_of(3, 3, 0, std::string("\x00\x40\x80\xc0\xff\x10\x20\x30\x40", 9), 1, ""));
    put("png", "grey_alpha.png",
        png_of(2, 2, 4, std::string("\x00\xff\x40\x80\x80\x40\xff\x00", 8), 2, ""));
    put("png", "palette.png",
        png_of(3, 2, 3, std::string("\x00\x01\x02\x02\x01\x00", 6), 1,
               std::string("\xff\x00\x00\x00\xff\x00\x00\x00\xff", 9)));
    put("volume_csv", "table.csv",
        "# GA in "
        "weeks\nGA,volume_ml,bll_mm,label\n22,60.5,58.25,a\n\n26,120,70,b\n30,210.75,82,c\n");
    put("volume_csv", "reordered.csv", "bll_mm;x,volume_ml,GA\r\n58,1,60,22\r\n");
    put("json", "doc.json",
        R"({"gi": 1.25, "bands": [{"power": 1e-3, "k": -2}], "ok": true, "none": null, "s": "a\u00e9\"b"})");
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

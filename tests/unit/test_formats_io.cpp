// Round trips for every format, and hand-written (or meshio-written) files
// as independent references for the readers; one test per bad-input class.
#include <gtest/gtest.h>
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/formats.hpp"
#include "io/mesh_io.hpp"
#include "io/zlib_codec.hpp"

using namespace foldkit;

namespace {

std::string to_bytes(const MeshFormat& f, const Mesh& m) {
  std::ostringstream os;
  f.write(m, os);
  return os.str();
}

template <class F>
void expect_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error thrown, expected one containing '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << needle;
  }
}

// Positive tets, coordinates exact in float32 (multiples of 1/4).
Mesh tet_mesh() {
  Mesh m;
  m.points.resize(5, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1.25, 1.5, 1.75;
  m.cells.resize(2, 4);
  m.cells << 0, 1, 2, 3, 1, 2, 3, 4;
  m.point_data["velocity"] = DataArray{3, {}, ScalarType::Float64};
  for (int i = 0; i < 15; ++i) m.point_data["velocity"].values.push_back(0.1 * i - 0.7);
  m.point_data["distance"] = DataArray{1, {1e-300, -2.5, 3.0 / 7.0, 4e300, 0}, ScalarType::Float64};
  m.cell_data["growth_mask"] = DataArray{1, {0, -3}, ScalarType::Int32};
  m.cell_data["tet_normal"] = DataArray{3, {0.6, 0, 0.8, 1, 0, 0}, ScalarType::Float64};
  m.set_field("GA", 22.0);
  m.set_field("t", 0.1 + 0.2);
  m.field_data["vec"] = DataArray{1, {1, 2, 3}, ScalarType::Float64};
  return m;
}

// Octahedron, outward; vertices numbered in order of first appearance in the
// face list, so STL's vertex merging keeps the numbering.
Mesh octahedron() {
  Mesh m;
  m.points.resize(6, 3);
  m.points << 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1;
  m.cells.resize(8, 3);
  m.cells << 0, 1, 2, 1, 3, 2, 3, 4, 2, 4, 0, 2, 1, 0, 5, 3, 1, 5, 4, 3, 5, 0, 4, 5;
  return m;
}

void expect_same_geometry(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.num_points(), b.num_points());
  ASSERT_EQ(a.num_cells(), b.num_cells());
  ASSERT_EQ(a.cells.cols(), b.cells.cols());
  EXPECT_TRUE(a.points == b.points);
  EXPECT_TRUE(a.cells == b.cells);
}

void expect_same_arrays(const DataMap& a, const DataMap& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, x] : a) {
    auto it = b.find(name);
    ASSERT_NE(it, b.end()) << name;
    EXPECT_EQ(x.components, it->second.components) << name;
    EXPECT_EQ(x.values, it->second.values) << name;  // exact
    EXPECT_EQ(x.type, it->second.type) << name;
  }
}

std::string tmpdir() {
  static std::string d = [] {
    char t[] = "/tmp/foldkit_formats_XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return d;
}

}  // namespace

// ------------------------------------------------------------------ round trips

TEST(RoundTrip, VtuIsExactWithAllArrays) {
  Mesh m = tet_mesh();
  Mesh r = vtu_format().read(to_bytes(vtu_format(), m), "mem");
  expect_same_geometry(m, r);
  expect_same_arrays(m.point_data, r.point_data);
  expect_same_arrays(m.cell_data, r.cell_data);
  expect_same_arrays(m.field_data, r.field_data);
}

// The bytes do not depend on the writing process's history: a forked child
// whose heap was first filled with garbage (so uninitialised memory or
// padding that leaked into the file would show), under another numeric
// locale and another thread count, writes what this process writes.
TEST(RoundTrip, VtuBytesDoNotDependOnTheProcess) {
  const std::string here = to_bytes(vtu_format(), tet_mesh());
  int fd[2];
  ASSERT_EQ(::pipe(fd), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fd[0]);
    for (int i = 0; i < 64; ++i) {  // recycled blocks full of 0xA5
      std::vector<char*> blocks;
      for (std::size_t n = 16; n < (1u << 20); n *= 2) {
        blocks.push_back(static_cast<char*>(std::malloc(n)));
        std::memset(blocks.back(), 0xA5, n);
      }
      for (char* b : blocks) std::free(b);
    }
    std::setlocale(LC_ALL, "C.UTF-8");
    omp_set_num_threads(3);
    const std::string there = to_bytes(vtu_format(), tet_mesh());
    std::size_t off = 0;
    while (off < there.size()) {
      const ssize_t w = ::write(fd[1], there.data() + off, there.size() - off);
      if (w <= 0) ::_exit(2);
      off += static_cast<std::size_t>(w);
    }
    ::_exit(0);
  }
  ::close(fd[1]);
  std::string there;
  char buf[4096];
  for (ssize_t r; (r = ::read(fd[0], buf, sizeof buf)) > 0;) there.append(buf, buf + r);
  ::close(fd[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(there.size(), here.size());
  EXPECT_TRUE(there == here) << "the child's VTU bytes differ";
}

TEST(RoundTrip, VtuLargeArraysSpanSeveralBlocks) {
  Mesh m;
  const int n = 20000;  // 480000 bytes of points: 15 zlib blocks
  m.points.resize(n, 3);
  for (int i = 0; i < n; ++i) m.points.row(i) << std::sin(i), std::cos(i * 0.5), i * 1e-3;
  m.cells.resize(n - 2, 3);
  for (int i = 0; i + 2 < n; ++i) m.cells.row(i) << i, i + 1, i + 2;
  Mesh r = vtu_format().read(to_bytes(vtu_format(), m), "mem");
  expect_same_geometry(m, r);
}

TEST(RoundTrip, VtuSurface) {
  Mesh m = octahedron();
  m.point_data["curvature"] = DataArray{1, {1, 2, 3, 4, 5, 6}, ScalarType::Float64};
  m.set_field("bll_mm", 61.5);
  Mesh r = vtu_format().read(to_bytes(vtu_format(), m), "mem");
  expect_same_geometry(m, r);
  expect_same_arrays(m.point_data, r.point_data);
  expect_same_arrays(m.field_data, r.field_data);
}

TEST(RoundTrip, LegacyVtkIsExact) {
  Mesh m = tet_mesh();
  m.point_data["with space"] = DataArray{1, {1, 2, 3, 4, 5}, ScalarType::Float64};
  Mesh r = vtk_format().read(to_bytes(vtk_format(), m), "mem");
  expect_same_geometry(m, r);
  expect_same_arrays(m.point_data, r.point_data);
  expect_same_arrays(m.cell_data, r.cell_data);
  expect_same_arrays(m.field_data, r.field_data);
  Mesh s = octahedron();
  expect_same_geometry(s, vtk_format().read(to_bytes(vtk_format(), s), "mem"));
}

TEST(RoundTrip, NetgenKeepsDomainsOnlyWhenNotAllOne) {
  Mesh m = tet_mesh();
  m.point_data.clear();
  m.field_data.clear();
  m.cell_data.clear();
  Mesh r = netgen_format().read(to_bytes(netgen_format(), m), "mem");
  expect_same_geometry(m, r);
  EXPECT_TRUE(r.cell_data.empty());
  m.cell_data["domain"] = DataArray{1, {1, 2}, ScalarType::Int32};
  r = netgen_format().read(to_bytes(netgen_format(), m), "mem");
  expect_same_arrays(m.cell_data, r.cell_data);
}

TEST(RoundTrip, NetgenWritesOutwardBoundaryFaces) {
  Mesh m = tet_mesh();
  std::string s = to_bytes(netgen_format(), m);
  // 2 tets sharing one face: 6 boundary faces.
  EXPECT_NE(s.find("\n2\n1 1 2 3 4\n1 2 3 4 5\n6\n"), std::string::npos) << s;
  EXPECT_THROW(to_bytes(netgen_format(), octahedron()), Error);
}

TEST(RoundTrip, GiftiExactForFloat32Values) {
  Mesh m = octahedron();
  m.points *= 0.75;
  m.point_data["sulc"] = DataArray{1, {0.5, -1, 2, 3, 4, 5.25}, ScalarType::Float64};
  m.point_data["band"] = DataArray{1, {0, 1, 2, 3, 4, -5}, ScalarType::Int32};
  m.set_field("GA", 29.5);
  Mesh r = gifti_format().read(to_bytes(gifti_format(), m), "mem");
  expect_same_geometry(m, r);
  expect_same_arrays(m.point_data, r.point_data);
  expect_same_arrays(m.field_data, r.field_data);
  EXPECT_THROW(to_bytes(gifti_format(), tet_mesh()), Error);
}

TEST(RoundTrip, StlBinary) {
  Mesh m = octahedron();
  std::string b = to_bytes(stl_format(), m);
  ASSERT_EQ(b.size(), 84u + 50u * 8u);
  expect_same_geometry(m, stl_format().read(b, "mem"));
}

TEST(RoundTrip, Off) {
  Mesh m = octahedron();
  m.points *= 1.0 / 3.0;  // not float-exact: OFF text must keep every digit
  expect_same_geometry(m, off_format().read(to_bytes(off_format(), m), "mem"));
}

TEST(RoundTrip, ThroughFilesWithOrientationRepair) {
  Mesh m = octahedron();
  for (int f : {2, 5}) std::swap(m.cells(f, 1), m.cells(f, 2));
  for (const char* ext : {".vtu", ".vtk", ".gii", ".stl", ".off"}) {
    std::string path = tmpdir() + "/oct" + ext;
    write_mesh(m, path);
    Mesh r = read_mesh(path);
    Mesh ref = octahedron();
    expect_same_geometry(ref, r);
  }
  Mesh t = tet_mesh();
  std::swap(t.cells(1, 0), t.cells(1, 1));  // negative
  write_mesh(t, tmpdir() + "/t.mesh");
  Mesh r = read_mesh(tmpdir() + "/t.mesh");
  EXPECT_EQ(r.cells(1, 0), 2);
  EXPECT_EQ(r.cells(1, 1), 1);
  EXPECT_EQ(r.cells(1, 2), 4);  // local vertices 2 and 3 swapped: positive again
  EXPECT_EQ(r.cells(1, 3), 3);
}

// ------------------------------------------------------------------ vtu readers

// Written by meshio 5.0.0 (UInt32 headers, zlib), not by our writer.
static const char* kMeshioVtu = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian" compressor="vtkZLibDataCompressor">
<!--This file was created by meshio v5.0.0-->
<UnstructuredGrid>
<Piece NumberOfPoints="5" NumberOfCells="2">
<Points>
<DataArray type="Float64" Name="Points" NumberOfComponents="3" format="binary">
AQAAAACAAAB4AAAAFAAAAA==eJxjYMAHPtjjlSZaHpMGAPByBxs=
</DataArray>
</Points>
<Cells>
<DataArray type="Int64" Name="connectivity" format="binary">
AQAAAACAAABAAAAAFgAAAA==eJxjYIAARijNBKWZCYizQGkAAfAAEQ==
</DataArray>
<DataArray type="Int64" Name="offsets" format="binary">
AQAAAACAAAAQAAAADgAAAA==eJxjYYAADigNAACQAA0=
</DataArray>
<DataArray type="Int64" Name="types" format="binary">
AQAAAACAAAAQAAAADgAAAA==eJzjYoAALigNAAEAABU=
</DataArray>
</Cells>
<PointData>
<DataArray type="Float64" Name="temp" format="binary">
AQAAAACAAAAoAAAAGwAAAA==eJxjYACBB/ZgiuEHlGZxgNA8UFrIAQBNAgM5
</DataArray>
</PointData>
<CellData>
<DataArray type="Int32" Name="lab" format="binary">
AQAAAACAAAAIAAAADgAAAA==eJxjZ2Bg4ARiAABkABE=
</DataArray>
</CellData>
</Piece>
</UnstructuredGrid>
</VTKFile>
)";

TEST(VtuReader, MeshioFile) {
  Mesh m = vtu_format().read(kMeshioVtu, "meshio.vtu");
  ASSERT_EQ(m.num_points(), 5);
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.points(4, 0), 1.0);
  EXPECT_EQ(m.points(3, 2), 1.0);
  EXPECT_EQ(m.cells(1, 0), 1);
  EXPECT_EQ(m.cells(1, 3), 4);
  EXPECT_EQ(m.point_array("temp", 1).values, (std::vector<double>{0.5, 1.5, 2.5, 3.5, 4.5}));
  EXPECT_EQ(m.cell_array("lab", 1).values, (std::vector<double>{7, 9}));
  EXPECT_EQ(m.cell_data.at("lab").type, ScalarType::Int32);
}

static const char* kAsciiVtu = R"(<?xml version="1.0"?>
<!-- hand written -->
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <FieldData>
      <DataArray type="Float64" Name="GA" NumberOfTuples="1" format="ascii">24.5</DataArray>
    </FieldData>
    <Piece NumberOfPoints="4" NumberOfCells="2">
      <PointData Scalars="s">
        <DataArray type="Float32" Name="s" format="ascii">0.25 0.5
          0.75 1</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">
          0 0 0  1 0 0  0 1 0  1 1 0
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 1 3 2</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3 6</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">5 5</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";

TEST(VtuReader, AsciiFile) {
  Mesh m = vtu_format().read(kAsciiVtu, "ascii.vtu");
  ASSERT_TRUE(m.is_surface());
  EXPECT_EQ(m.num_cells(), 2);
  EXPECT_EQ(m.points(3, 1), 1.0);
  EXPECT_EQ(m.cells(1, 1), 3);
  EXPECT_EQ(m.field("GA"), 24.5);
  EXPECT_EQ(m.point_array("s", 1).values, (std::vector<double>{0.25, 0.5, 0.75, 1}));
}

namespace {
// A .vtu whose arrays are given as (attributes, payload) pieces.
std::string vtu_with(const std::string& root_attrs, const std::string& points,
                     const std::string& conn, const std::string& offs, const std::string& types,
                     const std::string& appended = "") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" " + root_attrs +
         ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<Points>" +
         points + "</Points>\n<Cells>" + conn + offs + types + "</Cells>\n</Piece>\n" +
         "</UnstructuredGrid>\n" + appended + "</VTKFile>\n";
}
template <class T>
std::string raw(std::initializer_list<T> v) {
  std::vector<T> a(v);
  return std::string(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(T));
}
const double kPts[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
}  // namespace

TEST(VtuReader, UncompressedUInt32HeaderBothBase64Layouts) {
  std::string p(reinterpret_cast<const char*>(kPts), sizeof kPts);
  std::string h = raw<std::uint32_t>({96});
  // One stream (header + data) for the points, two streams for the rest.
  auto da = [](const char* type, const char* name, int nc, const std::string& b64) {
    return std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
           "\" NumberOfComponents=\"" + std::to_string(nc) + "\" format=\"binary\">" + b64 +
           "</DataArray>";
  };
  std::string c = raw<std::int32_t>({0, 1, 2, 3}), o = raw<std::int32_t>({4}),
              t = raw<std::uint8_t>({10});
  auto two = [](const std::string& d) {
    std::string hh = raw<std::uint32_t>({static_cast<std::uint32_t>(d.size())});
    return base64_encode(hh.data(), hh.size()) + "\n  " + base64_encode(d.data(), d.size());
  };
  std::string one = h + p;
  std::string f = vtu_with("byte_order=\"LittleEndian\"",
                           da("Float64", "Points", 3, base64_encode(one.data(), one.size())),
                           da("Int32", "connectivity", 1, two(c)),
                           da("Int32", "offsets", 1, two(o)), da("UInt8", "types", 1, two(t)));
  Mesh m = vtu_format().read(f, "u32.vtu");
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.points(3, 2), 1.0);
  EXPECT_EQ(m.cells(0, 3), 3);
}

TEST(VtuReader, RawAppendedCompressedUInt64) {
  // Layout as ParaView writes by default: raw appended data, zlib blocks.
  std::string app;
  std::vector<std::size_t> offsets;
  auto add = [&](const std::string& d) {
    offsets.push_back(app.size());
    auto z = zlib_compress(d.data(), d.size());
    app += raw<std::uint64_t>({1, 32768, d.size(), z.size()});
    app.append(reinterpret_cast<const char*>(z.data()), z.size());
  };
  add(std::string(reinterpret_cast<const char*>(kPts), sizeof kPts));
  add(raw<std::int64_t>({0, 1, 2, 3}));
  add(raw<std::int64_t>({4}));
  add(raw<std::uint8_t>({10}));
  auto da = [&](const char* type, const char* name, int nc, int i) {
    return std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
           "\" NumberOfComponents=\"" + std::to_string(nc) + "\" format=\"appended\" offset=\"" +
           std::to_string(offsets[i]) + "\"/>";
  };
  std::string f = vtu_with(
      "byte_order=\"LittleEndian\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
      da("Float64", "Points", 3, 0), da("Int64", "connectivity", 1, 1),
      da("Int64", "offsets", 1, 2), da("UInt8", "types", 1, 3),
      "<AppendedData encoding=\"raw\">\n   _" + app + "\n</AppendedData>\n");
  Mesh m = vtu_format().read(f, "raw.vtu");
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.points(1, 0), 1.0);
  EXPECT_EQ(m.cells(0, 2), 2);
}

TEST(VtuReader, Base64AppendedUncompressed) {
  // Each array: one base64 stream of [UInt32 byte count][data], at a
  // character offset into the appended section.
  std::string app;
  std::vector<std::size_t> offsets;
  auto add = [&](const std::string& d) {
    offsets.push_back(app.size());
    std::string b = raw<std::uint32_t>({static_cast<std::uint32_t>(d.size())}) + d;
    app += base64_encode(b.data(), b.size());
  };
  add(std::string(reinterpret_cast<const char*>(kPts), sizeof kPts));
  add(raw<std::int32_t>({0, 1, 2, 3}));
  add(raw<std::int32_t>({4}));
  add(raw<std::uint8_t>({10}));
  auto da = [&](const char* type, const char* name, int nc, int i) {
    return std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
           "\" NumberOfComponents=\"" + std::to_string(nc) + "\" format=\"appended\" offset=\"" +
           std::to_string(offsets[i]) + "\"/>";
  };
  std::string f = vtu_with("byte_order=\"LittleEndian\"", da("Float64", "Points", 3, 0),
                           da("Int32", "connectivity", 1, 1), da("Int32", "offsets", 1, 2),
                           da("UInt8", "types", 1, 3),
                           "<AppendedData encoding=\"base64\">_" + app + "</AppendedData>\n");
  Mesh m = vtu_format().read(f, "b64app.vtu");
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.points(3, 2), 1.0);
  EXPECT_EQ(m.cells(0, 3), 3);
}

TEST(VtuReader, BigEndianUncompressed) {
  auto be = [](const std::string& le, int size) {
    std::string b = le;
    for (std::size_t i = 0; i < b.size(); i += size)
      std::reverse(b.begin() + i, b.begin() + i + size);
    return b;
  };
  auto da = [&](const char* type, const char* name, int nc, const std::string& le, int size) {
    std::string d = be(le, size);
    std::string h = be(raw<std::uint32_t>({static_cast<std::uint32_t>(d.size())}), 4) + d;
    return std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
           "\" NumberOfComponents=\"" + std::to_string(nc) + "\" format=\"binary\">" +
           base64_encode(h.data(), h.size()) + "</DataArray>";
  };
  std::string f = vtu_with(
      "byte_order=\"BigEndian\"",
      da("Float64", "Points", 3, std::string(reinterpret_cast<const char*>(kPts), sizeof kPts), 8),
      da("Int32", "connectivity", 1, raw<std::int32_t>({0, 1, 2, 3}), 4),
      da("Int32", "offsets", 1, raw<std::int32_t>({4}), 4),
      da("UInt8", "types", 1, raw<std::uint8_t>({10}), 1));
  Mesh m = vtu_format().read(f, "be.vtu");
  EXPECT_EQ(m.points(2, 1), 1.0);
  EXPECT_EQ(m.cells(0, 1), 1);
}

TEST(VtuReader, Errors) {
  const std::string good = to_bytes(vtu_format(), tet_mesh());
  // Tuple count mismatch: claim 6 points.
  {
    std::string s = good;
    s.replace(s.find("NumberOfPoints=\"5\""), 18, "NumberOfPoints=\"6\"");
    expect_error([&] { vtu_format().read(s, "x"); }, "'Points' has 5 tuples, expected 6");
  }
  // Truncated base64 in the velocity array.
  {
    std::string s = good;
    std::size_t p = s.find("Name=\"velocity\"");
    std::size_t e = s.find("\n", s.find(">", p) + 2);
    s.erase(e - 5, 5);
    expect_error([&] { vtu_format().read(s, "x"); }, "array 'velocity'");
    expect_error([&] { vtu_format().read(s, "x"); }, "base64");
  }
  // Corrupt zlib data.
  {
    std::string s = good;
    std::size_t p = s.find("Name=\"distance\"");
    std::size_t b = s.find("\n", p) + 1;
    while (s[b] == ' ') ++b;
    // Skip the base64 header (3 + 1 UInt64 = 32 bytes = 44 chars), break the data.
    s[b + 44 + 2] = s[b + 44 + 2] == 'A' ? 'B' : 'A';
    s[b + 44 + 3] = s[b + 44 + 3] == 'A' ? 'B' : 'A';
    expect_error([&] { vtu_format().read(s, "x"); }, "zlib");
  }
  // Mixed cell types.
  {
    std::string s = kAsciiVtu;
    s.replace(s.find(">5 5<"), 5, ">5 10<");
    expect_error([&] { vtu_format().read(s, "x"); }, "mixed cell types");
  }
  // Unsupported cell type names the type.
  {
    std::string s = kAsciiVtu;
    s.replace(s.find(">5 5<"), 5, ">5 9<");
    expect_error([&] { vtu_format().read(s, "x"); }, "VTK cell type 9");
  }
  // Index out of range.
  {
    std::string s = kAsciiVtu;
    s.replace(s.find("0 1 2 1 3 2"), 11, "0 1 2 1 4 2");
    expect_error([&] { vtu_format().read(s, "x"); }, "refers to vertex 4");
  }
  // Malformed XML.
  expect_error([&] { vtu_format().read(good.substr(0, good.size() / 2), "x"); }, "XML");
}

// ------------------------------------------------------------------ legacy vtk

static const char* kAsciiVtk42 = R"(# vtk DataFile Version 4.2
hand written
ASCII
DATASET UNSTRUCTURED_GRID
FIELD FieldData 1
GA 1 1 double
26
POINTS 4 float
0 0 0 1 0 0
0 1 0 0 0 1
CELLS 1 5
4 0 1 2 3
CELL_TYPES 1
10
POINT_DATA 4
SCALARS temp float
LOOKUP_TABLE default
1 2 3 4.5
VECTORS vel double
1 0 0 0 1 0 0 0 1 1 1 1
CELL_DATA 1
FIELD FieldData 1
mask 1 1 int
1
)";

TEST(VtkReader, Ascii42) {
  Mesh m = vtk_format().read(kAsciiVtk42, "a.vtk");
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.field("GA"), 26);
  EXPECT_EQ(m.point_array("temp", 1).values, (std::vector<double>{1, 2, 3, 4.5}));
  EXPECT_EQ(m.point_array("vel", 3).values[11], 1);
  EXPECT_EQ(m.cell_array("mask", 1).values[0], 1);
  EXPECT_EQ(m.cell_data.at("mask").type, ScalarType::Int32);
}

TEST(VtkReader, Ascii51PolyData) {
  const char* f = R"(# vtk DataFile Version 5.1
poly
ASCII
DATASET POLYDATA
POINTS 4 double
0 0 0 1 0 0 0 1 0 1 1 0
POLYGONS 3 6
OFFSETS vtktypeint64
0 3 6
CONNECTIVITY vtktypeint64
0 1 2 1 3 2
)";
  Mesh m = vtk_format().read(f, "p.vtk");
  ASSERT_TRUE(m.is_surface());
  EXPECT_EQ(m.cells(1, 1), 3);
}

TEST(VtkReader, BinaryBigEndianPolyData) {
  std::string f = "# vtk DataFile Version 3.0\nb\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n";
  auto put = [&](const void* v, int n) {
    for (int i = n - 1; i >= 0; --i) f += static_cast<const char*>(v)[i];
  };
  float pts[9] = {0, 0, 0, 2, 0, 0, 0, 2, 0};
  for (float x : pts) put(&x, 4);
  f += "\nPOLYGONS 1 4\n";
  for (std::int32_t x : {3, 0, 1, 2}) put(&x, 4);
  f += "\nPOINT_DATA 3\nSCALARS k double 1\nLOOKUP_TABLE default\n";
  for (double x : {0.5, 10.0, -1.0}) put(&x, 8);
  f += "\n";
  Mesh m = vtk_format().read(f, "b.vtk");
  EXPECT_EQ(m.points(1, 0), 2.0);
  EXPECT_EQ(m.cells(0, 2), 2);
  EXPECT_EQ(m.point_array("k", 1).values, (std::vector<double>{0.5, 10, -1}));
}

TEST(VtkReader, Errors) {
  std::string s = kAsciiVtk42;
  expect_error([&] { vtk_format().read(s.substr(0, s.find("CELLS") + 12), "x"); }, "truncated");
  std::string t = s;
  t.replace(t.find("4 0 1 2 3"), 9, "4 0 1 2 7");
  expect_error([&] { vtk_format().read(t, "x"); }, "refers to vertex 7");
  t = s;
  t.replace(t.find("CELL_TYPES 1\n10"), 15, "CELL_TYPES 1\n12");
  expect_error([&] { vtk_format().read(t, "x"); }, "VTK cell type 12");
  t = s;
  t.replace(t.find("UNSTRUCTURED_GRID"), 17, "STRUCTURED_POINTS");
  expect_error([&] { vtk_format().read(t, "x"); }, "STRUCTURED_POINTS");
}

// ------------------------------------------------------------------ netgen

TEST(NetgenReader, CrlfAndDomains) {
  const std::string f =
      "5\r\n 0 0 0\r\n 1 0 0\r\n 0 1 0\r\n 0 0 1\r\n 1 1 1\r\n2\r\n 3 1 2 3 4\r\n 1 2 4 3 "
      "5\r\n1\r\n 1 1 2 3\r\n";
  Mesh m = netgen_format().read(f, "x.mesh");
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.points(4, 2), 1.0);
  EXPECT_EQ(m.cells(1, 3), 4);
  EXPECT_EQ(m.cell_array("domain", 1).values, (std::vector<double>{3, 1}));
}

TEST(NetgenReader, Errors) {
  const std::string good = "4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n1 1 2 3 4\n1\n1 1 2 3\n";
  EXPECT_NO_THROW(netgen_format().read(good, "x"));
  expect_error([&] { netgen_format().read("4\n0 0 0\n1 0 0\n", "x"); },
               "truncated: it ends after 2 of 4 vertex lines");
  expect_error([&] { netgen_format().read("4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n2\n1 1 2 3 4\n", "x"); },
               "ends after 1 of 2 tetrahedron lines");
  expect_error([&] { netgen_format().read("4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n1 1 2 3 5\n", "x"); },
               "line 7: vertex index 5 out of range [1, 4]");
  expect_error(
      [&] {
        netgen_format().read("4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n1 1 2 3 4\n1\n1 0 2 3\n", "x");
      },
      "line 9: vertex index 0 out of range");
  expect_error(
      [&] { netgen_format().read("4\n0 0 0\n1 nan 0\n0 1 0\n0 0 1\n1\n1 1 2 3 4\n", "x"); },
      "line 3: vertex 2 has a non-finite coordinate");
  expect_error([&] { netgen_format().read("four\n0 0 0\n", "x"); }, "line 1: bad vertex count");
  expect_error([&] { netgen_format().read("-3\n", "x"); }, "bad vertex count");
  expect_error([&] { netgen_format().read(good + "1 2 3\n", "x"); }, "counts match");
}

// ------------------------------------------------------------------ gifti

namespace {
std::string gifti_with(const std::string& pts_attrs, const std::string& pts_data,
                       const std::string& tri_attrs, const std::string& tri_data) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!DOCTYPE GIFTI SYSTEM \"http://www.nitrc.org/frs/download.php/115/gifti.dtd\">\n"
         "<GIFTI Version=\"1.0\" NumberOfDataArrays=\"2\">\n"
         "<MetaData><MD><Name><![CDATA[GA]]></Name><Value>30</Value></MD>"
         "<MD><Name>Date</Name><Value>today</Value></MD></MetaData>\n"
         "<DataArray Intent=\"NIFTI_INTENT_POINTSET\" Dimensionality=\"2\" Dim0=\"4\" Dim1=\"3\" " +
         pts_attrs + "><MetaData/><Data>" + pts_data +
         "</Data></DataArray>\n"
         "<DataArray Intent=\"NIFTI_INTENT_TRIANGLE\" Dimensionality=\"2\" Dim0=\"4\" Dim1=\"3\" " +
         tri_attrs + "><Data>" + tri_data + "</Data></DataArray>\n</GIFTI>\n";
}
// Tetrahedron surface: vertices (0,0,0) (1,0,0) (0,1,0) (0,0,1).
const float kGPts[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::int32_t kGTri[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
void expect_gifti_tet(const Mesh& m) {
  ASSERT_EQ(m.num_points(), 4);
  ASSERT_EQ(m.num_cells(), 4);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(m.points.data()[i], kGPts[i]) << i;
    EXPECT_EQ(m.cells.data()[i], kGTri[i]) << i;
  }
  EXPECT_EQ(m.field("GA"), 30);
  EXPECT_EQ(m.field_data.count("Date"), 0u);
}
}  // namespace

TEST(GiftiReader, AsciiRowMajor) {
  Mesh m = gifti_format().read(
      gifti_with(
          "DataType=\"NIFTI_TYPE_FLOAT32\" Encoding=\"ASCII\"", "0 0 0\n1 0 0\n0 1 0\n0 0 1",
          "DataType=\"NIFTI_TYPE_INT32\" Encoding=\"ASCII\" ArrayIndexingOrder=\"RowMajorOrder\"",
          "0 2 1 0 1 3 0 3 2 1 2 3"),
      "a.gii");
  expect_gifti_tet(m);
}

TEST(GiftiReader, ColumnMajorBigEndianBase64) {
  // Column-major: all x, then all y, then all z; big-endian bytes.
  std::string p, t;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 4; ++i) {
      float x = kGPts[i * 3 + c];
      std::int32_t v = kGTri[i * 3 + c];
      for (int b = 3; b >= 0; --b) p += reinterpret_cast<const char*>(&x)[b];
      for (int b = 3; b >= 0; --b) t += reinterpret_cast<const char*>(&v)[b];
    }
  const std::string attrs =
      "Encoding=\"Base64Binary\" Endian=\"BigEndian\" ArrayIndexingOrder=\"ColumnMajorOrder\"";
  Mesh m = gifti_format().read(
      gifti_with("DataType=\"NIFTI_TYPE_FLOAT32\" " + attrs, base64_encode(p.data(), p.size()),
                 "DataType=\"NIFTI_TYPE_INT32\" " + attrs, base64_encode(t.data(), t.size())),
      "c.gii");
  expect_gifti_tet(m);
}

TEST(GiftiReader, GzipFloat64AndUint8) {
  double pd[12];
  std::uint8_t td[12];
  for (int i = 0; i < 12; ++i) pd[i] = kGPts[i], td[i] = static_cast<std::uint8_t>(kGTri[i]);
  auto zp = zlib_compress(pd, sizeof pd);
  auto zt = zlib_compress(td, sizeof td);
  Mesh m = gifti_format().read(
      gifti_with("DataType=\"NIFTI_TYPE_FLOAT64\" Encoding=\"GZipBase64Binary\"",
                 base64_encode(zp.data(), zp.size()),
                 "DataType=\"NIFTI_TYPE_UINT8\" Encoding=\"GZipBase64Binary\"",
                 base64_encode(zt.data(), zt.size())),
      "g.gii");
  expect_gifti_tet(m);
}

TEST(GiftiReader, Errors) {
  auto zp = zlib_compress(kGPts, sizeof kGPts);
  std::string zb64 = base64_encode(zp.data(), zp.size());
  const std::string tri = "DataType=\"NIFTI_TYPE_INT32\" Encoding=\"ASCII\"";
  const std::string tri_data = "0 2 1 0 1 3 0 3 2 1 2 3";
  // Wrong base64.
  expect_error(
      [&] {
        gifti_format().read(gifti_with("DataType=\"NIFTI_TYPE_FLOAT32\" Encoding=\"Base64Binary\"",
                                       "AAAA*AAA", tri, tri_data),
                            "x");
      },
      "invalid base64 character '*'");
  // Bad gzip: plain bytes labelled as compressed.
  expect_error(
      [&] {
        gifti_format().read(
            gifti_with("DataType=\"NIFTI_TYPE_FLOAT32\" Encoding=\"GZipBase64Binary\"",
                       base64_encode(kGPts, sizeof kGPts), tri, tri_data),
            "x");
      },
      "zlib");
  // Truncated gzip.
  expect_error(
      [&] {
        gifti_format().read(
            gifti_with("DataType=\"NIFTI_TYPE_FLOAT32\" Encoding=\"GZipBase64Binary\"",
                       base64_encode(zp.data(), zp.size() - 6), tri, tri_data),
            "x");
      },
      "DataArray 0 (NIFTI_INTENT_POINTSET)");
  // Size mismatch.
  expect_error(
      [&] {
        gifti_format().read(gifti_with("DataType=\"NIFTI_TYPE_FLOAT32\" Encoding=\"Base64Binary\"",
                                       base64_encode(kGPts, 40), tri, tri_data),
                            "x");
      },
      "40 bytes, expected 48");
  // Index out of range.
  expect_error(
      [&] {
        gifti_format().read(
            gifti_with("DataType=\"NIFTI_TYPE_FLOAT32\" Encoding=\"GZipBase64Binary\"", zb64, tri,
                       "0 2 1 0 1 3 0 3 2 1 2 4"),
            "x");
      },
      "refers to vertex 4");
}

// ------------------------------------------------------------------ stl, off

TEST(StlReader, AsciiMergesVertices) {
  const char* f = R"(solid t
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
endsolid t
)";
  Mesh m = stl_format().read(f, "a.stl");
  ASSERT_EQ(m.num_points(), 4);
  ASSERT_EQ(m.num_cells(), 2);
  EXPECT_EQ(m.cells(1, 0), 0);
  EXPECT_EQ(m.cells(1, 1), 2);
  EXPECT_EQ(m.cells(1, 2), 3);
  EXPECT_EQ(m.points(3, 2), 1.0);
  expect_error([&] { stl_format().read(std::string(f).substr(0, 150), "x"); }, "truncated");
}

TEST(StlReader, BinaryTruncated) {
  std::string b = to_bytes(stl_format(), octahedron());
  expect_error([&] { stl_format().read(b.substr(0, b.size() - 10), "x"); }, "truncated");
}

TEST(OffReader, CommentsQuadsAndErrors) {
  const char* f =
      "OFF\n# a unit square and a triangle\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
      "4 0 1 2 3 255 0 0\n3 0 1 4\n";
  Mesh m = off_format().read(f, "a.off");
  ASSERT_EQ(m.num_cells(), 3);  // the quad becomes two triangles
  EXPECT_EQ(m.cells(1, 0), 0);
  EXPECT_EQ(m.cells(1, 1), 2);
  EXPECT_EQ(m.cells(1, 2), 3);
  expect_error([&] { off_format().read("OFF\n3 1 0\n0 0 0\n1 0 0\n", "x"); }, "truncated");
  expect_error([&] { off_format().read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "x"); },
               "vertex index 3 out of range");
  expect_error([&] { off_format().read("COFF\n3 1 0\n", "x"); }, "not supported");
}

// ------------------------------------------------------------------ registry

TEST(Registry, SniffersRecogniseTheirOwnOutput) {
  Mesh s = octahedron(), t = tet_mesh();
  for (const MeshFormat* f : mesh_formats()) {
    std::string b = to_bytes(*f, f->writes_tets ? t : s);
    std::string_view head(b.data(), std::min<std::size_t>(b.size(), 4096));
    const MeshFormat* found = nullptr;
    for (const MeshFormat* g : mesh_formats())
      if (g->sniff(head)) {
        found = g;
        break;
      }
    ASSERT_NE(found, nullptr) << f->name;
    EXPECT_EQ(found->name, f->name);
  }
}

TEST(Registry, UnknownExtension) {
  expect_error([] { format_for_path("x.ply"); }, "unknown file extension '.ply'");
}

TEST(Vtu, SameBytesForAnyThreadCount) {
  // 60000 points and 30000 triangles: dozens of 32 KiB blocks, compressed
  // in parallel by the writer; 1 and 2 threads must give the same file, and
  // it must read back to the same values.
  Mesh m;
  m.points.resize(60000, 3);
  for (Eigen::Index i = 0; i < m.points.rows(); ++i)
    m.points.row(i) << std::sin(0.001 * i), std::cos(0.0007 * i), 1e-3 * i;
  m.cells.resize(30000, 3);
  for (Eigen::Index t = 0; t < m.cells.rows(); ++t)
    m.cells.row(t) << 2 * t, 2 * t + 1, (7 * t) % 60000;
  const int saved = omp_get_max_threads();
  std::string bytes[2];
  for (int k = 0; k < 2; ++k) {
    omp_set_num_threads(k + 1);
    const std::string path = tmpdir() + "/threads" + std::to_string(k + 1) + ".vtu";
    write_mesh(m, path);
    std::ifstream in(path, std::ios::binary);
    bytes[k].assign(std::istreambuf_iterator<char>(in), {});
  }
  omp_set_num_threads(saved);
  EXPECT_GT(bytes[0].size(), 500000u);
  EXPECT_TRUE(bytes[0] == bytes[1]) << "the writer's bytes depend on the thread count";
  const Mesh r = read_mesh(tmpdir() + "/threads2.vtu");
  EXPECT_TRUE(r.points == m.points);
  EXPECT_TRUE(r.cells == m.cells);
}

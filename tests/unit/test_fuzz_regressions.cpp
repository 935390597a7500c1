// Inputs the fuzz targets (tests/fuzz, docs/design.md section 6) found, each
// with what the reader must do with it now. Binary inputs are carried as
// base64 (the fuzzer's saved file, unchanged).
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/formats.hpp"

using namespace foldkit;

namespace {

std::string bytes_of(const std::string& b64) {
  const auto b = base64_decode(b64);
  return std::string(b.begin(), b.end());
}

// The reader must refuse the bytes with an Error whose message contains
// `what`.
void expect_refused(const MeshFormat& f, const std::string& bytes, const std::string& what) {
  try {
    Mesh m = f.read(bytes, "regression");
    ADD_FAILURE() << f.name << " accepted the input (" << m.num_points() << " points)";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

}  // namespace

// fuzz_vtk, first seconds: our own BINARY .vtk with a coordinate's bytes
// mutated into a NaN (FF FF FF FF FF FF FF F8) was returned as a mesh.
TEST(FuzzRegressions, VtkBinaryNaNCoordinate) {
  const std::string crash = bytes_of(
      "IyB2dGsgRGF0YUZpbGUgVmVyc2lvbiA0LjIKZm9sZGtpdApCSU5BUlkKREFUQVNFVCBVTlNUUlVDVFVSRURfR1JJRApG"
      "SUVMRCBGaWVsZERhdGEgMQpHQSAxIDEgZG91YmxlCkA2AAAAAAAAClBPSU5UUyA2IGRvdWJsZQo/"
      "8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAD/wAAAA//////////gAAAAAAAAAAAAAAAAAAAAAAAAAP/"
      "AAAAAAAAC/8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAL/"
      "wAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAv/"
      "AAAAAAAAAKQ0VMTFMgNCAyMAoAAAAEAAAAAAAAAAEAAAACAAAABQAAAAQAAAABAAAAAwAAAAIAAAAFAAAABAAAAAMAAA"
      "AEAAAAAgAAAAUAAAAEAAAABAAAAAAAAAACAAAABQpDRUxMX1RZUEVTIDQKAAAACgAAAAoAAAAKAAAACgpQT0lOVF9EQV"
      "RBIDYKRklFTEQgRmllbGREYXRhIDEKayAxIDYgZG91YmxlCj/"
      "wAAAAAAAAQAAAAAAAAABACAAAAAAAAEAQAAAAAAAAQBQAAAAAAABAGAAAAAAAAApDRUxMX0RBVEEgNApGSUVMRCBGaWV"
      "sZERhdGEgMQptYXNrIDEgNCBpbnQKAAAAAQAAAAAAAAABAAAAAAo=");
  expect_refused(vtk_format(), crash, "point 1 has a non-finite coordinate");
}

// The same hole in the VTU reader and in both readers' ASCII paths: "nan"
// parses, and "1e999" overflows to infinity.
TEST(FuzzRegressions, VtuAndAsciiVtkNonFiniteValues) {
  auto vtu = [](const std::string& coords, const std::string& k) {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
           "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<PointData>\n<DataArray "
           "type=\"Float64\" Name=\"k\" format=\"ascii\">" +
           k +
           "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" "
           "NumberOfComponents=\"3\" format=\"ascii\">" +
           coords +
           "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" "
           "Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n<DataArray "
           "type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n<DataArray "
           "type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n</Cells>\n"
           "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  };
  const std::string good = "0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_NO_THROW(vtu_format().read(vtu(good, "1 2 3 4"), "ok"));
  expect_refused(vtu_format(), vtu("0 0 0 1 0 0 0 nan 0 0 0 1", "1 2 3 4"),
                 "point 2 has a non-finite coordinate");
  expect_refused(vtu_format(), vtu(good, "1 2 1e999 4"),
                 "point array 'k' has a non-finite value at tuple 2");
  const std::string vtk =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
      "0 0 0 1 0 0 0 1 0 0 0 -1e999\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  expect_refused(vtk_format(), vtk, "point 3 has a non-finite coordinate");
}

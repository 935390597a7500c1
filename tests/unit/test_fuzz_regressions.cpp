// Inputs the fuzz targets (tests/fuzz, docs/design.md section 6) found, each
// with what the reader must do with it now. Binary inputs are carried as
// base64 (the fuzzer's saved file, unchanged).
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/formats.hpp"
#include "io/zlib_codec.hpp"
#include "render/png_read.hpp"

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

// fuzz_png (input made by hand from reading zlib_uncompress, then confirmed
// by the target: "libFuzzer: out-of-memory (malloc(4295000064))"): a 69-byte
// PNG announcing 32768 x 32768 RGBA made the decoder allocate the whole
// 4.3 GB image before inflating 100 bytes. Now refused without the
// allocation: the child process below gets 512 MB of address space.
TEST(FuzzRegressions, PngHugeHeaderSmallData) {
  const std::string png = bytes_of(
      "iVBORw0KGgoAAAANSUhEUgAAgAAAAIAACAYAAADEfKN/"
      "AAAADElEQVR4nGNgoD0AAABkAAGGZDw1AAAAAElFTkSuQmCC");
  ASSERT_EQ(png.size(), 69u);
  try {
    png_decode(png, "huge.png");
    FAIL() << "decoded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("zlib data inflates to 100 bytes, expected 4295000064"),
              std::string::npos)
        << e.what();
  }
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "address-space limit not applicable under a sanitizer (its shadow memory)";
#else
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit lim{512u << 20, 512u << 20};
    setrlimit(RLIMIT_AS, &lim);
    try {
      png_decode(png, "huge.png");
    } catch (const Error& e) {
      _exit(std::string(e.what()).find("out of memory") == std::string::npos ? 0 : 2);
    } catch (...) {
      _exit(3);
    }
    _exit(4);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "exit " << WEXITSTATUS(status) << " (2: out of memory)";
#endif
}

// The same cap for every zlib user: a claim far beyond what the input can
// inflate to is checked against the data, not allocated.
TEST(FuzzRegressions, ZlibExpectedSizeIsOnlyAClaim) {
  const std::string text(1000, 'a');
  const auto z = zlib_compress(text.data(), text.size());
  EXPECT_EQ(zlib_uncompress(z.data(), z.size(), 1000).size(), 1000u);
  try {
    zlib_uncompress(z.data(), z.size(), std::size_t(1) << 40);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "zlib data inflates to 1000 bytes, expected 1099511627776");
  }
  try {
    zlib_uncompress(z.data(), z.size(), 999);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "zlib data inflates to more than the expected 999 bytes");
  }
}

// fuzz_gifti_ascii, campaign (UBSan build, after 71,560 executions): a
// character reference "&#x" followed by a NUL and a control byte in an
// attribute value made std::stoul throw std::invalid_argument, not a foldkit
// Error; references with no digits, other characters or a code beyond
// U+10FFFF are now refused.
TEST(FuzzRegressions, GiftiBadCharacterReference) {
  const std::string crash = bytes_of(
      "PD94bWwgdmVyc2lvbj0iMS4wIiBlbmNvZGluZz0iVVRGLTgiPz4KPCFET0NUWVBFIEdJ4EZUSSBTWVNURU0gImh0dHA6"
      "L2ZyPD94bWwgdmVyc2lvbj0iMS4wIiBlbmNvZGluZz0iVVRGLTgiPz4KPCFET0NUWVBFIEdJRlRJIFNZU1RFTSAiaHR0"
      "cDovZnJzL2Rvd25sb2FkLnBocDxWYWx1ZT4vMTE1L2dpZnRpLmR0ZCI+CjxHSUZUSSBWZXJzaW9uPSKxLjAiIE51bWJl"
      "ck88IVtDREFUQVt5cz0iNCI+CiAgPE1ldGFEYXRhPgogICAgPE1EPgogICAgICA8TmFtZT5BbmFhbFNtcnVjdHVyZWV0"
      "YURhdGE+CiAgPExhYmVsVGFimJiYmJiYmCuYmJiYmJiYmJiYmJiYmJiYmJiYmJiYmJhgmJiYmGxlLz4KICA8RGF0YUFy"
      "cmF5IEludGVudD0iTklGVElfSU5URU5UXyYjeAAeO0VUIiBEYXRhVHlwZT0iTklGVElHSV1GVEkgVk1zL2Rvd25sb2Fk"
      "LnBocDxWYWx1ZT4vMTE1L2dpZnRpLmR0ZCI+CjxHSUZUSSBWZXJzaW9uPSKxLjAiIE51bWJlck88IVtDREFUQVt5cz0i"
      "NCI+CiAgPE1ldGFEYXRhPgogICAgPE1EPgplbFRhYpiYmJiYmJgrmJiYmJiYmJiYmJiYmJiYmJiYmJiYmJiYmJiYmGxl"
      "Lz4KICA8RGF0YUFycmF5IEludGVudD0iTklGVElfSU5URU5UXyYjeDQwO0VUIiBEYXRhVHlwZT0iTlJGVElHSV1GVEkg"
      "Vk0gQWh0cj10");
  expect_refused(gifti_format(), crash, "bad character reference");
  const std::string head = "<?xml version=\"1.0\"?><GIFTI a=\"";
  for (const char* ref : {"&#x;", "&#;", "&#12a;", "&#x110000;", "&#99999999999999999999999;"})
    expect_refused(gifti_format(), head + ref + "\"></GIFTI>", "bad character reference");
}

// fuzz_vtu, campaign (UBSan build, after 1,682,727 executions): a UInt64
// block header of all ones went through a double (2^64 after rounding) and
// back to uint64_t, which is undefined behaviour (UBSan: "1.84467e+19 is
// outside the range of representable values"). Header integers are now
// assembled as integers. The input is damaged elsewhere too and must be
// refused with a foldkit Error; the undefined conversion itself is what the
// UBSan run of this test (make test-asan-unit, CI) catches.
TEST(FuzzRegressions, VtuHeaderNear2To64) {
  const std::string crash = bytes_of(
      "PD94bWwgdmVyc2lvbj0iMS4wIj8+CjxWVEtGaWxlIHR5cGU9IlVuc3RydWN0dXJlZEdyaWQiIHZlcnNpb249IjEuMCIg"
      "Ynl0ZV9vcmRlcj0iTGl0dGxlRW5kaWFuIiBoZWFkZXJfdHlwZT0iVUludDY0IiBjb21wcmVzc29yPSJ2dGtaTGliRGF0"
      "YUNvbXByZXNzb3IiCiAgZm9sZGtpdF92ZXJzaW9uPSJiYjcyMDNjLWRpcnR5IiBmb2xka2l0X2NvbW1hbmRfbGluZT0i"
      "Ij4KICA8VW5zdHJ1Y3R1cmVkR3JpZD4KICAgIDxGaWVsZERhdGE+CiAgICAgIDxEYXRhQXJyYXkgdHlwZT0iRmxvYXQ2"
      "NCIgTmFtZT0iR0EiIE51bWJlck9mVHVwbGVzPSIxIiBmb3JtYXQ9ImJpbmFyeSI+CiAgICAgICAgQVFBQUFBQUFBQUFB"
      "Z0FBQUFBQUFBQWdBQUFBQUFBQUFEUUFBQUFBQUFBQT1lSnhqWUFBQk93Y0FBTVFBZnc9PQogICAgICA8L0RhdGFBcnJh"
      "eT4KICAgICAgPERhdGFBcnJheSB0eXBlPSJGbG9hdDY0IiBOYW1lPSJUaW1lVmFsdWUiIE51bWJlck9mVHVwbGVzPSIx"
      "IiBmb3JtYXQ9ImJpbmFyeSI+CiAgICAgICAgQVFBQUFBQUFBQUFBZ0FBQUFBQUFBQWdBQUFBQUFBQUFEUUFBQUFBQUFB"
      "QT1lSnhqWUFBQk93Y0FBTVFBZnc9PQogICAgICA8L0RhdGFBcnJheT4KICAgIDwvRmllbGREYXRhPgogICAgPFBpZWNl"
      "IE51bWJlck9mUG9pbnRzPSIxMiIgTnVtYmVyT2ZDZWxscz0iMjAiPgogICAgICA8UG9pbnREYXRhPgogICAgICAgIDxE"
      "YXRhQXJyYXkgdHlwZT0iRmxvYXQ2NCIgTmFhdD0iYmluYXJ5Ij4KICAgICAgICAgIEFRQUFBQUFBQUFBQWdBQUFGSUFB"
      "MD0KICAgICAgICA8L0RhdGFBcnJheT4KICAgICAgPC9Qb2ludERhdGE+CiAgICAgIDxQb2ludHM+CiAgICAgICAgPERh"
      "dGFBcnJheSB0eXBlPSJGbG9hdDY0IiBOYW1lPSJQb2ludHMiIE51bWJlck9mQ29tcG9uZW50cz0iMyIgZm9ybWF0PSJi"
      "aW5hcnkiPgogICAgICAgICAgQVFBQUFBQUFBQUFBZ0FBQUFBQUFBQ0FCQUFBQUFBQUFOZ0FBQUFBQUFBQT1lSnpqRFY3"
      "SWUrclNnLzFQbWQyNE95eGUyek5BQVM5RTNCNkhPRXo5Zmh6cTRlSTQ5RkhOSGdMNmNObURiaDVPZXdEdUIxa1IKICAg"
      "ICAgICA8L0RhdGFBcnJheT4KICAgICAgPC9Qb2ludHM+CiAgICAgIDxDZWxscz4KIDxEYXRhQXJyYXkgdHlwZT0iSW50"
      "NjQiIE5hbWU9ImNvbm5lY3Rpdml0eSIgZm9ybWF0PSJiaW5hcnkiPgogICAgLy8vLy8vLy8vLy8vLy8vLy8vL3lwZT0i"
      "VUludDgiIE5hbWU9InR5cGVzIiBmb3JtYXQ9KmJpbmFyeSI+CiAgICAgICAgICBBUUFBQUFBQUFBQUFnQUFBQUFBQUFC"
      "UUFBQUFBQUFBQUN3QUFBQUFBQUFBPWVKeGpaY1VFQUFRdUFHVT0KICAgICAgICA8L0RhdGFBcnJheT4KICAgICAgPC9D"
      "ZWxscz4KICAgIDwvUGllY2U+CiAgPC9VbnN0cnVjdHVyZWRHcmlkPgo8L1ZUS0ZpbGU+Cg==");
  try {
    Mesh m = vtu_format().read(crash, "regression");
    ADD_FAILURE() << "vtu accepted the input (" << m.num_points() << " points)";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("base64"), std::string::npos) << e.what();
  }
}

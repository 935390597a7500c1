// File formats: base64/zlib codecs, .vtu, .mesh, orientation repair.
// References are hand-written files and analytic values, not our own output.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/formats.hpp"
#include "io/mesh_io.hpp"
#include "io/zlib_codec.hpp"
#include "mesh/orientation.hpp"

#include <zlib.h>

using namespace foldkit;

namespace {

// Expects `f` to throw an Error whose message contains `needle`.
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

Mesh unit_tet_mesh() {
  // Two tets sharing the face (1,2,3); the second is given negative.
  Mesh m;
  m.points.resize(5, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  m.cells.resize(2, 4);
  m.cells << 0, 1, 2, 3, 2, 1, 3, 4;
  return m;
}

double signed_volume(const Mesh& s) {
  double v = 0;
  for (Eigen::Index f = 0; f < s.num_cells(); ++f) {
    Eigen::Vector3d a = s.points.row(s.cells(f, 0)), b = s.points.row(s.cells(f, 1)),
                    c = s.points.row(s.cells(f, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// Octahedron with outward faces, vertices +-x, +-y, +-z: volume 4/3.
Mesh octahedron() {
  Mesh m;
  m.points.resize(6, 3);
  m.points << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  m.cells.resize(8, 3);
  m.cells << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return m;
}

}  // namespace

// ------------------------------------------------------------------ codecs

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64_encode("", 0), "");
  EXPECT_EQ(base64_encode("f", 1), "Zg==");
  EXPECT_EQ(base64_encode("fo", 2), "Zm8=");
  EXPECT_EQ(base64_encode("foo", 3), "Zm9v");
  EXPECT_EQ(base64_encode("foobar", 6), "Zm9vYmFy");
  auto d = base64_decode("Zm9v\nYmFy");
  EXPECT_EQ(std::string(d.begin(), d.end()), "foobar");
}

TEST(Base64, ConcatenatedStreamsAsVtkWritesThem) {
  auto d = base64_decode("Zg==Zm8=Zm9v");
  EXPECT_EQ(std::string(d.begin(), d.end()), "ffofoo");
  Base64Reader r("Zg==Zm9v");
  char a, b[3];
  r.read(&a, 1);
  r.read(b, 3);
  EXPECT_EQ(a, 'f');
  EXPECT_EQ(std::string(b, 3), "foo");
  EXPECT_TRUE(r.at_end());
}

TEST(Base64, RandomBytesAnyChunkingAndWhitespace) {
  // Every length 0-200 and all 256 byte values: the encoder's text, with
  // blanks and line breaks scattered in it and a second stream after it,
  // decodes to the bytes whether read whole or in chunks of 1-7 bytes (the
  // fast path for whole groups and the group-by-group path meet at every
  // offset).
  std::mt19937 rng(17);
  for (std::size_t n = 0; n <= 200; ++n) {
    std::string bytes(n, '\0');
    for (auto& c : bytes) c = static_cast<char>(rng() & 255);
    std::string text;
    for (char c : base64_encode(bytes.data(), bytes.size())) {
      text += c;
      if (rng() % 9 == 0) text += (rng() % 2) ? "\n" : "  ";
    }
    text += "Zm9v";  // a second stream, as VTK writes header and data
    const std::vector<std::uint8_t> all = base64_decode(text);
    ASSERT_EQ(std::string(all.begin(), all.end()), bytes + "foo") << "length " << n;
    Base64Reader r(text);
    std::string got;
    while (got.size() < n + 3) {
      char buf[7];
      const std::size_t k = std::min<std::size_t>(1 + rng() % 7, n + 3 - got.size());
      r.read(buf, k);
      got.append(buf, k);
    }
    ASSERT_EQ(got, bytes + "foo") << "length " << n;
    EXPECT_TRUE(r.at_end());
  }
}

TEST(Base64, Errors) {
  expect_error([] { base64_decode("Zm9vYmF"); }, "truncated");
  expect_error([] { base64_decode("Zm9v*mFy"); }, "invalid base64 character '*'");
  expect_error(
      [] {
        Base64Reader r("Zm9v");
        char b[4];
        r.read(b, 4);
      },
      "truncated");
}

TEST(Zlib, RoundTripAndErrors) {
  std::string s(100000, 'a');
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = static_cast<char>('a' + (i * 7919) % 26);
  auto c = zlib_compress(s.data(), s.size());
  auto d = zlib_uncompress(c.data(), c.size(), s.size());
  EXPECT_EQ(std::string(d.begin(), d.end()), s);
  auto d2 = zlib_uncompress(c.data(), c.size());
  EXPECT_EQ(d2.size(), s.size());
  expect_error([&] { zlib_uncompress(c.data(), c.size(), s.size() - 1); }, "more than");
  expect_error([&] { zlib_uncompress(c.data(), c.size() / 2, s.size()); }, "truncated");
  std::vector<std::uint8_t> bad = c;
  bad[0] = 0x12;
  expect_error([&] { zlib_uncompress(bad.data(), bad.size()); }, "zlib");
}

TEST(Zlib, InflatesGzipStreams) {
  // GIFTI writers differ: nibabel writes zlib streams, others real gzip.
  const std::string s = "GZipBase64Binary data, gzip flavour";
  z_stream z{};
  ASSERT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::vector<unsigned char> out(256);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(s.data()));
  z.avail_in = static_cast<uInt>(s.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  ASSERT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  ASSERT_EQ(out[0], 0x1f);  // gzip magic
  auto d = zlib_uncompress(out.data(), out.size(), s.size());
  EXPECT_EQ(std::string(d.begin(), d.end()), s);
}

// ------------------------------------------------------------------ orientation

TEST(Orientation, FlipsNegativeTets) {
  Mesh m = unit_tet_mesh();
  EXPECT_EQ(repair_orientation(m), 1u);
  for (Eigen::Index t = 0; t < 2; ++t) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) p[k] = m.points.row(m.cells(t, k));
    EXPECT_GT((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]), 0) << "tet " << t;
  }
  EXPECT_EQ(repair_orientation(m), 0u);
}

TEST(Orientation, ScrambledClosedSurfaceBecomesOutward) {
  Mesh m = octahedron();
  ASSERT_NEAR(signed_volume(m), 4.0 / 3.0, 1e-14);  // reference is outward
  // Flip faces 1, 4, 5 and then everything: mostly inward and inconsistent.
  for (int f : {1, 4, 5}) std::swap(m.cells(f, 1), m.cells(f, 2));
  for (int f = 0; f < 8; ++f) std::swap(m.cells(f, 1), m.cells(f, 2));
  EXPECT_EQ(repair_orientation(m), 5u);
  EXPECT_NEAR(signed_volume(m), 4.0 / 3.0, 1e-14);
  EXPECT_EQ(repair_orientation(m), 0u);
}

TEST(Orientation, NonManifoldSurfaceDoesNotThrow) {
  Mesh m = octahedron();
  // A ninth face on edge (0,2) makes it shared by three faces.
  m.points.conservativeResize(7, 3);
  m.points.row(6) << 2, 2, 2;
  m.cells.conservativeResize(9, 3);
  m.cells.row(8) << 0, 2, 6;
  EXPECT_NO_THROW(repair_orientation(m));
}

TEST(Orientation, OpenSurfaceKeepsMajority) {
  Mesh m = octahedron();
  m.cells.conservativeResize(4, 3);  // upper half: open
  std::swap(m.cells(2, 1), m.cells(2, 2));
  EXPECT_EQ(repair_orientation(m), 1u);
  for (int f = 0; f < 4; ++f) {
    Eigen::Vector3d a = m.points.row(m.cells(f, 0)), b = m.points.row(m.cells(f, 1)),
                    c = m.points.row(m.cells(f, 2));
    EXPECT_GT((b - a).cross(c - a).z(), 0) << "face " << f;
  }
}

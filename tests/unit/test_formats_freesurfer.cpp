// FreeSurfer binary surfaces and curv files, read from bytes composed here
// by hand (float bit patterns written as hex constants), not by our writer.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/curvature_file.hpp"
#include "io/formats.hpp"
#include "io/mesh_io.hpp"

using namespace foldkit;

namespace {

void be32(std::string& s, std::uint32_t u) {
  for (int k = 24; k >= 0; k -= 8) s += static_cast<char>((u >> k) & 0xFF);
}
void le32(std::string& s, std::uint32_t u) {
  for (int k = 0; k <= 24; k += 8) s += static_cast<char>((u >> k) & 0xFF);
}

// float32 bit patterns: 0, 1, -2.5, 0.125.
constexpr std::uint32_t kZero = 0x00000000u, kOne = 0x3F800000u, kM25 = 0xC0200000u,
                        kEighth = 0x3E000000u;
// Tetrahedron: (0,0,0) (1,0,0) (0,-2.5,0) (0,0,0.125), outward faces.
const std::uint32_t kPts[12] = {kZero, kZero, kZero, kOne,  kZero, kZero,
                                kZero, kM25,  kZero, kZero, kZero, kEighth};
const double kPtsD[12] = {0, 0, 0, 1, 0, 0, 0, -2.5, 0, 0, 0, 0.125};
const std::uint32_t kTri[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

std::string surface(bool big, const std::string& comment = "created by hand on today\n\n",
                    std::int32_t nv = 4, std::int32_t nf = 4) {
  auto put = big ? be32 : le32;
  std::string s = big ? "\xFF\xFF\xFE" : "\xFE\xFF\xFF";
  s += comment;
  put(s, static_cast<std::uint32_t>(nv));
  put(s, static_cast<std::uint32_t>(nf));
  for (auto u : kPts) put(s, u);
  for (auto u : kTri) put(s, u);
  return s;
}

void expect_tet(const Mesh& m) {
  ASSERT_EQ(m.num_points(), 4);
  ASSERT_EQ(m.num_cells(), 4);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(m.points.data()[i], kPtsD[i]) << i;
    EXPECT_EQ(m.cells.data()[i], static_cast<int>(kTri[i])) << i;
  }
}

template <class F>
void expect_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error thrown, expected one containing '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::string tmpdir() {
  static std::string d = [] {
    char t[] = "/tmp/foldkit_freesurfer_XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return d;
}

void save(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

TEST(FreeSurferSurface, BigEndianAsFreeSurferWritesIt) {
  Mesh m = freesurfer_format().read(surface(true), "subj/surf/lh.pial");
  expect_tet(m);
  EXPECT_EQ(m.metadata.at("AnatomicalStructurePrimary"), "CortexLeft");
  EXPECT_EQ(m.metadata.at("AnatomicalStructureSecondary"), "Pial");
  EXPECT_EQ(m.metadata.at("GeometricType"), "Anatomical");
  Mesh w = freesurfer_format().read(surface(true), "rh.white");
  EXPECT_EQ(w.metadata.at("AnatomicalStructurePrimary"), "CortexRight");
  EXPECT_EQ(w.metadata.at("AnatomicalStructureSecondary"), "GrayWhite");
  Mesh s = freesurfer_format().read(surface(true), "lh.sphere");
  EXPECT_EQ(s.metadata.at("GeometricType"), "Spherical");
  EXPECT_EQ(s.metadata.count("AnatomicalStructureSecondary"), 0u);
  EXPECT_TRUE(freesurfer_format().read(surface(true), "brain").metadata.empty());
}

TEST(FreeSurferSurface, LittleEndianSingleNewlineAndTrailer) {
  expect_tet(freesurfer_format().read(surface(false), "x"));
  // nibabel reads a comment followed by one newline only, too.
  expect_tet(freesurfer_format().read(surface(true, "created by someone\n"), "x"));
  // The volume-geometry trailer FreeSurfer appends is ignored.
  expect_tet(
      freesurfer_format().read(surface(true) + std::string("\0\0\0\x14valid = 1\n", 14), "x"));
}

TEST(FreeSurferSurface, Errors) {
  expect_error([] { freesurfer_format().read("\xFF\xFF\xFD rest", "x"); }, "magic");
  std::string s = surface(true);
  expect_error([&] { freesurfer_format().read(s.substr(0, s.size() - 1), "x"); }, "truncated");
  expect_error([&] { freesurfer_format().read(surface(true, "c\n\n", -1, 4), "x"); },
               "negative counts");
  std::string bad = surface(true);
  bad[bad.size() - 1] = 9;  // last index of the last face: 9 of 4 vertices
  expect_error([&] { freesurfer_format().read(bad, "x"); },
               "face 3 refers to vertex 9, out of range [0, 4)");
  std::string nan = surface(true);
  const std::size_t first = 3 + std::string("created by hand on today\n\n").size() + 8;
  nan[first] = '\x7F', nan[first + 1] = '\xC0';  // 0x7FC00000: NaN
  expect_error([&] { freesurfer_format().read(nan, "x"); }, "vertex 0 has a non-finite");
}

TEST(FreeSurferSurface, RecognisedByMagicWhateverTheName) {
  save(tmpdir() + "/lh.white", surface(true));
  save(tmpdir() + "/lh.smoothwm.surf", surface(false));  // unknown extension
  expect_tet(read_mesh_as_stored(tmpdir() + "/lh.white"));
  expect_tet(read_mesh_as_stored(tmpdir() + "/lh.smoothwm.surf"));
  save(tmpdir() + "/lh.txt", "hello\n");
  expect_error([] { read_mesh(tmpdir() + "/lh.txt"); }, "unknown file extension '.txt'");
  // A known extension wins over the content.
  save(tmpdir() + "/lh.off", surface(true));
  EXPECT_THROW(read_mesh(tmpdir() + "/lh.off"), Error);
}

TEST(FreeSurferSurface, WriterBytes) {
  Mesh m = freesurfer_format().read(surface(false), "x");
  std::ostringstream os;
  freesurfer_format().write(m, os);
  // Big-endian, comment and blank line, no trailer: the hand-made file with
  // our comment.
  EXPECT_EQ(os.str(), surface(true, "created by foldkit\n\n"));
  Mesh t;
  t.points = m.points;
  t.cells.resize(1, 4);
  t.cells << 0, 1, 2, 3;
  EXPECT_THROW(freesurfer_format().write(t, os), Error);
  EXPECT_EQ(find_format("freesurfer"), &freesurfer_format());
}

namespace {
std::string curv(bool big, std::int32_t nv, std::int32_t per, std::vector<std::uint32_t> v) {
  auto put = big ? be32 : le32;
  std::string s = "\xFF\xFF\xFF";
  put(s, static_cast<std::uint32_t>(nv));
  put(s, 8u);  // faces: not used
  put(s, static_cast<std::uint32_t>(per));
  for (auto u : v) put(s, u);
  return s;
}
}  // namespace

TEST(FreeSurferCurv, BigAndLittleEndian) {
  const std::vector<double> want = {1, -2.5, 0.125};
  EXPECT_EQ(parse_curvature(curv(true, 3, 1, {kOne, kM25, kEighth}), "lh.curv"), want);
  EXPECT_EQ(parse_curvature(curv(false, 3, 1, {kOne, kM25, kEighth}), "lh.curv"), want);
  EXPECT_TRUE(parse_curvature(curv(true, 0, 1, {}), "x").empty());
}

TEST(FreeSurferCurv, Errors) {
  expect_error(
      [] {
        parse_curvature(curv(true, 3, 1, {kOne, kM25}), "lh.sulc");
      },
      "lh.sulc: curv file truncated: 3 values need 12 bytes, 8 follow");
  expect_error([] { parse_curvature(curv(true, 1, 2, {kOne, kOne}), "x"); }, "2 values per vertex");
  expect_error([] { parse_curvature(std::string("\x00\x00\x03", 3) + "abcdef", "x"); },
               "old-format");
  expect_error([] { parse_curvature(curv(true, 1, 1, {0x7F800000u}), "x"); }, "not finite");
  expect_error([] { parse_curvature("\xFF\xFF\xFF\x00", "x"); }, "truncated");
}

TEST(FreeSurferCurv, ThroughAFileAndNames) {
  save(tmpdir() + "/lh.thickness", curv(true, 2, 1, {kEighth, kOne}));
  EXPECT_EQ(read_curvature(tmpdir() + "/lh.thickness"), (std::vector<double>{0.125, 1}));
  EXPECT_EQ(curvature_name("a/b/lh.sulc"), "sulc");
  EXPECT_EQ(curvature_name("rh.curv.pial"), "curv.pial");
  EXPECT_EQ(curvature_name("thickness"), "thickness");
}

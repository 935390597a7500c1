// ParaView collections (.pvd) and the TimeValue field of .vtu files.
#include <gtest/gtest.h>

#include <sstream>

#include "core/error.hpp"
#include "core/provenance.hpp"
#include "io/formats.hpp"
#include "io/pvd_collection.hpp"

using namespace foldkit;

TEST(PvdCollection, TextInIncreasingTime) {
  const std::string want =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\"\n"
      "  foldkit_version=\"" +
      foldkit_version() +
      "\" foldkit_command_line=\"\">\n"  // no command line in a unit test
      "  <Collection>\n"
      "    <DataSet timestep=\"22\" group=\"\" part=\"0\" file=\"a/s22.vtu\"/>\n"
      "    <DataSet timestep=\"29.5\" group=\"\" part=\"0\" file=\"x&amp;&quot;y.vtu\"/>\n"
      "  </Collection>\n"
      "</VTKFile>\n";
  EXPECT_EQ(pvd_text({{29.5, "x&\"y.vtu"}, {22, "a/s22.vtu"}}), want);
}

TEST(PvdCollection, RefusesDuplicateAndNonFiniteTimes) {
  EXPECT_THROW(pvd_text({{22, "a.vtu"}, {22, "b.vtu"}}), Error);
  EXPECT_THROW(pvd_text({{std::nan(""), "a.vtu"}}), Error);
  EXPECT_NO_THROW(pvd_text({}));
}

TEST(PvdCollection, PathsRelativeToTheCollectionFolder) {
  EXPECT_EQ(path_from_collection("out/series.pvd", "work/s.vtu"), "../work/s.vtu");
  EXPECT_EQ(path_from_collection("series.pvd", "work/./s.vtu"), "work/s.vtu");
  EXPECT_EQ(path_from_collection("/a/b/c.pvd", "/a/b/d/s.vtu"), "d/s.vtu");
  EXPECT_EQ(path_from_collection("/a/b/c.pvd", "/x/s.vtu"), "../../x/s.vtu");
}

TEST(VtuTimeValue, WrittenFromGAAndDroppedOnRead) {
  Mesh m;
  m.points.resize(3, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  m.cells.resize(1, 3);
  m.cells << 0, 1, 2;
  m.set_field("GA", 24.5);
  std::ostringstream os;
  vtu_format().write(m, os);
  const std::string b = os.str();
  EXPECT_NE(b.find("<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\""),
            std::string::npos)
      << b;
  Mesh r = vtu_format().read(b, "mem");
  EXPECT_EQ(r.field_data.count("TimeValue"), 0u);
  EXPECT_EQ(r.field("GA"), 24.5);
  // A TimeValue of its own (not GA's) is data, and kept.
  m.set_field("TimeValue", 3);
  std::ostringstream os2;
  vtu_format().write(m, os2);
  EXPECT_EQ(vtu_format().read(os2.str(), "mem").field("TimeValue"), 3);
  // No GA, no TimeValue.
  Mesh n = m;
  n.field_data.clear();
  std::ostringstream os3;
  vtu_format().write(n, os3);
  EXPECT_EQ(os3.str().find("TimeValue"), std::string::npos);
}

// GIFTI as FreeSurfer, dHCP and Connectome Workbench write it: metadata
// (file-level, per array, coordinate system) and label tables through a read
// and a write, the split into .surf.gii / .shape.gii / .label.gii by
// extension, and a Workbench-style file written by hand (not by our writer)
// as the reference for the reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <sstream>

#include "core/error.hpp"
#include "io/formats.hpp"
#include "io/mesh_io.hpp"

using namespace foldkit;

namespace {

std::string to_bytes(const MeshFormat& f, const Mesh& m) {
  std::ostringstream os;
  f.write(m, os);
  return os.str();
}

int count(const std::string& s, const std::string& needle) {
  int n = 0;
  for (auto p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1)) ++n;
  return n;
}

// Octahedron with a measure, a label array and structure metadata.
Mesh labelled_octahedron() {
  Mesh m;
  m.points.resize(6, 3);
  m.points << 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1;
  m.cells.resize(8, 3);
  m.cells << 0, 1, 2, 1, 3, 2, 3, 4, 2, 4, 0, 2, 1, 0, 5, 3, 1, 5, 4, 3, 5, 0, 4, 5;
  m.point_data["mean_curvature"] = DataArray{1, {0.5, -1, 2, 0.25, 4, -5.5}, ScalarType::Float64};
  m.point_data["dominant_band"] = DataArray{1, {1, -1, 2, -2, 3, 1}, ScalarType::Int32};
  m.set_field("GA", 29.5);
  m.set_field("hemisphere", 1);
  return m;
}

}  // namespace

TEST(GiftiMeta, HemisphereFieldGivesTheStructureOnThePointset) {
  Mesh m = labelled_octahedron();
  const std::string b = to_bytes(gifti_surface_format(), m);
  // Workbench reads the structure of a surface from the POINTSET's MetaData;
  // it is in the file MetaData too (metric and label files keep it there).
  EXPECT_EQ(count(b, "<Value>CortexLeft</Value>"), 2) << b.substr(0, 2000);
  EXPECT_NE(b.find("<DataSpace>NIFTI_XFORM_UNKNOWN</DataSpace>"), std::string::npos);
  m.set_field("hemisphere", 2);
  EXPECT_NE(to_bytes(gifti_surface_format(), m).find("CortexRight"), std::string::npos);
  m.set_field("hemisphere", 0);
  EXPECT_NE(to_bytes(gifti_surface_format(), m).find("<Value>Cortex</Value>"), std::string::npos);
  m.field_data.erase("hemisphere");  // no hemisphere: Workbench's "Other", not "Invalid"
  EXPECT_NE(to_bytes(gifti_surface_format(), m).find("<Value>Other</Value>"), std::string::npos);
  m.metadata["AnatomicalStructurePrimary"] = "Cerebellum";  // explicit wins
  EXPECT_NE(to_bytes(gifti_surface_format(), m).find("<Value>Cerebellum</Value>"),
            std::string::npos);
}

TEST(GiftiMeta, SurfaceFileHoldsGeometryOnly) {
  const std::string b = to_bytes(gifti_surface_format(), labelled_octahedron());
  EXPECT_NE(b.find("NumberOfDataArrays=\"2\""), std::string::npos);
  EXPECT_EQ(count(b, "<DataArray "), 2);
  EXPECT_EQ(count(b, "NIFTI_INTENT_POINTSET"), 1);
  EXPECT_EQ(count(b, "NIFTI_INTENT_TRIANGLE"), 1);
  EXPECT_EQ(b.find("mean_curvature"), std::string::npos);
  Mesh r = gifti_format().read(b, "mem");
  EXPECT_TRUE(r.point_data.empty());
  EXPECT_EQ(r.field("GA"), 29.5);
}

TEST(GiftiMeta, ShapeFileHoldsEveryScalarArrayAndNoGeometry) {
  const std::string b = to_bytes(gifti_shape_format(), labelled_octahedron());
  EXPECT_NE(b.find("NumberOfDataArrays=\"2\""), std::string::npos);
  EXPECT_EQ(count(b, "Intent=\"NIFTI_INTENT_SHAPE\""), 2);
  EXPECT_EQ(b.find("NIFTI_INTENT_POINTSET"), std::string::npos);
  EXPECT_NE(b.find("<Value>mean_curvature</Value>"), std::string::npos);
  EXPECT_NE(b.find("<Value>dominant_band</Value>"), std::string::npos);
  EXPECT_NE(b.find("<Value>CortexLeft</Value>"), std::string::npos);
  Mesh bare = labelled_octahedron();
  bare.point_data.clear();
  EXPECT_THROW(to_bytes(gifti_shape_format(), bare), Error);
  bare.point_data["v"] = DataArray{3, std::vector<double>(18, 0.0), ScalarType::Float64};
  EXPECT_THROW(to_bytes(gifti_shape_format(), bare), Error);  // not one value per vertex
}

TEST(GiftiMeta, LabelFileGetsATableForEveryValue) {
  Mesh m = labelled_octahedron();
  m.labels[2] = Label{"gyral B2", 1, 0, 0, 1};
  const std::string b = to_bytes(gifti_label_format(), m);
  EXPECT_EQ(count(b, "<DataArray "), 1);
  EXPECT_NE(b.find("Intent=\"NIFTI_INTENT_LABEL\""), std::string::npos);
  EXPECT_NE(b.find("DataType=\"NIFTI_TYPE_INT32\""), std::string::npos);
  EXPECT_EQ(count(b, "<Label Key="), 5);  // values -2 -1 1 2 3
  EXPECT_NE(
      b.find("<Label Key=\"2\" Red=\"1\" Green=\"0\" Blue=\"0\" Alpha=\"1\">gyral B2</Label>"),
      std::string::npos);
  EXPECT_NE(b.find(">dominant_band_-2</Label>"), std::string::npos);
  EXPECT_NE(b.find(">dominant_band_3</Label>"), std::string::npos);
  // A plain .gii keeps the mesh's own table, without defaults.
  Mesh r = gifti_format().read(to_bytes(gifti_format(), m), "mem");
  ASSERT_EQ(r.labels.size(), 1u);
  EXPECT_EQ(r.labels.at(2).name, "gyral B2");
  EXPECT_EQ(r.labels.at(2).red, 1);
  Mesh floats = m;
  floats.point_data.erase("dominant_band");
  EXPECT_THROW(to_bytes(gifti_label_format(), floats), Error);  // no Int32 array
}

TEST(GiftiMeta, DefaultLabelColoursDependOnTheKeyOnly) {
  Mesh a = labelled_octahedron(), b = labelled_octahedron();
  b.point_data["dominant_band"].values = {3, 3, 3, 3, 3, 3};
  auto colour_of_3 = [](const std::string& s) {
    auto p = s.find("<Label Key=\"3\"");
    return s.substr(p, s.find('>', p) - p);
  };
  EXPECT_EQ(colour_of_3(to_bytes(gifti_label_format(), a)),
            colour_of_3(to_bytes(gifti_label_format(), b)));
  // Hue frac(0.5 + 3 * 0.618034) = 0.354, saturation 0.7, value 0.9:
  // h * 6 = 2.1246: sector 2, f = 0.1246; p = 0.9 (1 - 0.7) = 0.27,
  // t = 0.9 (1 - 0.7 (1 - f)) = 0.3485: RGB (p, v, t).
  EXPECT_EQ(colour_of_3(to_bytes(gifti_label_format(), a)),
            "<Label Key=\"3\" Red=\"0.27\" Green=\"0.9\" Blue=\"0.349\" Alpha=\"1\"");
}

TEST(GiftiMeta, MetadataSurvivesWriteAndRead) {
  Mesh m = labelled_octahedron();
  m.metadata["AnatomicalStructureSecondary"] = "Pial";
  m.metadata["GeometricType"] = "Anatomical";
  m.metadata["Date"] = "2026 <12> & \"17\"";  // escaped on write, decoded on read
  m.metadata["gifti:DataSpace"] = "NIFTI_XFORM_SCANNER_ANAT";
  m.metadata["gifti:TransformedSpace"] = "NIFTI_XFORM_MNI_152";
  m.metadata["gifti:MatrixData"] = "1 0 0 -2.5 0 1 0 3 0 0 1 0.125 0 0 0 1";
  m.point_metadata["mean_curvature"]["Units"] = "1/mm";
  m.labels[-1] = Label{"sulcal B1", 0, 0, 1, 0.5};
  for (const MeshFormat* f : {&gifti_format(), &gifti_surface_format()}) {
    Mesh r = gifti_format().read(to_bytes(*f, m), "mem");
    EXPECT_EQ(r.metadata.at("AnatomicalStructurePrimary"), "CortexLeft") << f->name;
    EXPECT_EQ(r.metadata.at("AnatomicalStructureSecondary"), "Pial");
    EXPECT_EQ(r.metadata.at("GeometricType"), "Anatomical");
    EXPECT_EQ(r.metadata.at("Date"), "2026 <12> & \"17\"");
    EXPECT_EQ(r.metadata.at("gifti:DataSpace"), "NIFTI_XFORM_SCANNER_ANAT");
    EXPECT_EQ(r.metadata.at("gifti:TransformedSpace"), "NIFTI_XFORM_MNI_152");
    EXPECT_EQ(r.metadata.at("gifti:MatrixData"), "1 0 0 -2.5 0 1 0 3 0 0 1 0.125 0 0 0 1");
    EXPECT_EQ(r.field("GA"), 29.5);
    EXPECT_EQ(r.field("hemisphere"), 1);
    EXPECT_EQ(r.metadata.count("GA"), 0u);  // numbers are field data, not text
  }
  Mesh r = gifti_format().read(to_bytes(gifti_format(), m), "mem");
  EXPECT_EQ(r.point_metadata.at("mean_curvature").at("Units"), "1/mm");
  EXPECT_EQ(r.point_metadata.count("dominant_band"), 0u);
  ASSERT_EQ(r.labels.size(), 1u);
  EXPECT_EQ(r.labels.at(-1).name, "sulcal B1");
  EXPECT_EQ(r.labels.at(-1).blue, 1);
  EXPECT_EQ(r.labels.at(-1).alpha, 0.5);
  // Written again, the same bytes: nothing is lost or reordered.
  EXPECT_EQ(to_bytes(gifti_format(), r), to_bytes(gifti_format(), m));
}

TEST(GiftiMeta, WriterRefusesABadCoordinateSystem) {
  Mesh m = labelled_octahedron();
  m.metadata["gifti:DataSpace"] = "RAS";
  EXPECT_THROW(to_bytes(gifti_surface_format(), m), Error);
  m.metadata["gifti:DataSpace"] = "NIFTI_XFORM_TALAIRACH";
  m.metadata["gifti:MatrixData"] = "1 0 0 1";
  EXPECT_THROW(to_bytes(gifti_surface_format(), m), Error);
}

// As Workbench 1.5 writes a surface (wb_command -set-structure): CDATA
// everywhere, the structure only on the POINTSET, a LabelTable with key 0,
// ASCII data here to keep the text short.
TEST(GiftiMeta, ReadsWorkbenchStyleFile) {
  const std::string wb = R"(<?xml version="1.0" encoding="UTF-8"?>
<GIFTI Version="1" NumberOfDataArrays="3">
   <MetaData>
      <MD><Name><![CDATA[Caret-Version]]></Name><Value><![CDATA[1.5.0]]></Value></MD>
      <MD><Name><![CDATA[ProgramProvenance]]></Name><Value><![CDATA[a &amp; b]]></Value></MD>
   </MetaData>
   <LabelTable>
      <Label Key="0" Red="1" Green="1" Blue="1" Alpha="0"><![CDATA[???]]></Label>
      <Label Key="7" Red="0.25" Green="0.5" Blue="0.75" Alpha="1"><![CDATA[V1]]></Label>
   </LabelTable>
<DataArray Intent="NIFTI_INTENT_POINTSET" DataType="NIFTI_TYPE_FLOAT32" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="4" Dim1="3" Encoding="ASCII" Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="0">
   <MetaData>
      <MD><Name><![CDATA[AnatomicalStructurePrimary]]></Name><Value><![CDATA[CortexRight]]></Value></MD>
      <MD><Name><![CDATA[AnatomicalStructureSecondary]]></Name><Value><![CDATA[MidThickness]]></Value></MD>
      <MD><Name><![CDATA[Name]]></Name><Value><![CDATA[#1]]></Value></MD>
   </MetaData>
   <CoordinateSystemTransformMatrix>
      <DataSpace><![CDATA[NIFTI_XFORM_TALAIRACH]]></DataSpace>
      <TransformedSpace><![CDATA[NIFTI_XFORM_TALAIRACH]]></TransformedSpace>
      <MatrixData>
         2 0 0 0
         0 2 0 0
         0 0 2 0
         0 0 0 1
      </MatrixData>
   </CoordinateSystemTransformMatrix>
   <Data>0 0 0 1 0 0 0 1 0 0 0 1</Data>
</DataArray>
<DataArray Intent="NIFTI_INTENT_TRIANGLE" DataType="NIFTI_TYPE_INT32" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="4" Dim1="3" Encoding="ASCII" Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="0">
   <MetaData><MD><Name><![CDATA[Name]]></Name><Value><![CDATA[#2]]></Value></MD></MetaData>
   <Data>0 2 1 0 1 3 0 3 2 1 2 3</Data>
</DataArray>
<DataArray Intent="NIFTI_INTENT_LABEL" DataType="NIFTI_TYPE_INT32" ArrayIndexingOrder="RowMajorOrder" Dimensionality="1" Dim0="4" Encoding="ASCII" Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="0">
   <MetaData><MD><Name><![CDATA[Name]]></Name><Value><![CDATA[areas]]></Value></MD>
   <MD><Name>Description</Name><Value>visual &lt;cortex&gt;</Value></MD></MetaData>
   <Data>0 7 7 0</Data>
</DataArray>
</GIFTI>
)";
  Mesh m = gifti_format().read(wb, "wb.surf.gii");
  EXPECT_EQ(m.metadata.at("Caret-Version"), "1.5.0");
  EXPECT_EQ(m.metadata.at("ProgramProvenance"), "a & b");
  EXPECT_EQ(m.metadata.at("AnatomicalStructurePrimary"), "CortexRight");
  EXPECT_EQ(m.metadata.at("AnatomicalStructureSecondary"), "MidThickness");
  EXPECT_EQ(m.metadata.count("Name"), 0u);
  EXPECT_EQ(m.metadata.at("gifti:DataSpace"), "NIFTI_XFORM_TALAIRACH");
  EXPECT_EQ(m.metadata.at("gifti:MatrixData"), "2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1");
  ASSERT_EQ(m.labels.size(), 2u);
  EXPECT_EQ(m.labels.at(0).name, "???");
  EXPECT_EQ(m.labels.at(0).alpha, 0);
  EXPECT_EQ(m.labels.at(7).name, "V1");
  EXPECT_EQ(m.labels.at(7).green, 0.5);
  const DataArray& a = m.point_array("areas", 1);
  EXPECT_EQ(a.type, ScalarType::Int32);
  EXPECT_EQ(a.values, (std::vector<double>{0, 7, 7, 0}));
  EXPECT_EQ(m.point_metadata.at("areas").at("Description"), "visual <cortex>");
  // Written as a label file and read again: the table is the file's own.
  Mesh r = gifti_format().read(to_bytes(gifti_format(), m), "x");
  EXPECT_EQ(r.labels.at(7).name, "V1");
  EXPECT_EQ(r.metadata.at("AnatomicalStructurePrimary"), "CortexRight");
  const std::string lb = to_bytes(gifti_label_format(), m);
  EXPECT_EQ(count(lb, "<Label Key="), 2);
  EXPECT_NE(lb.find(">V1</Label>"), std::string::npos);
}

TEST(GiftiMeta, ReaderRefusesABadLabelTable) {
  const std::string head =
      "<GIFTI><LabelTable><Label Key=\"x\">a</Label></LabelTable>"
      "<DataArray Intent=\"NIFTI_INTENT_POINTSET\" DataType=\"NIFTI_TYPE_FLOAT32\" "
      "Dimensionality=\"2\" Dim0=\"1\" Dim1=\"3\" Encoding=\"ASCII\"><Data>0 0 0</Data>"
      "</DataArray><DataArray Intent=\"NIFTI_INTENT_TRIANGLE\" DataType=\"NIFTI_TYPE_INT32\" "
      "Dimensionality=\"2\" Dim0=\"0\" Dim1=\"3\" Encoding=\"ASCII\"><Data></Data></DataArray>"
      "</GIFTI>";
  EXPECT_THROW(gifti_format().read(head, "x"), Error);
  std::string red = head;
  red.replace(red.find("Key=\"x\""), 7, "Key=\"1\" Red=\"2\"");
  EXPECT_THROW(gifti_format().read(red, "x"), Error);
  std::string ok = head;
  ok.replace(ok.find("Key=\"x\""), 7, "Key=\"1\" Red=\"0.5\"");
  EXPECT_EQ(gifti_format().read(ok, "x").labels.at(1).red, 0.5);
}

TEST(GiftiMeta, PartsChosenByTheDoubleExtension) {
  EXPECT_EQ(format_for_path("a/lh.surf.gii").name, "surf.gii");
  EXPECT_EQ(format_for_path("lh.SHAPE.GII").name, "shape.gii");
  EXPECT_EQ(format_for_path("lh.label.gii").name, "label.gii");
  EXPECT_EQ(format_for_path("lh.gii").name, "gii");
  EXPECT_EQ(format_for_path("a.surf/x.gii").name, "gii");
  EXPECT_EQ(find_format("shape.gii"), &gifti_shape_format());
  EXPECT_EQ(find_format(".label.gii"), &gifti_label_format());
  // Through files: the surface reads back as a mesh, the others hold no
  // geometry and say so.
  char t[] = "/tmp/foldkit_gifti_meta_XXXXXX";
  const std::string dir = mkdtemp(t);
  Mesh m = labelled_octahedron();
  write_mesh(m, dir + "/x.surf.gii");
  write_mesh(m, dir + "/x.shape.gii");
  write_mesh(m, dir + "/x.label.gii");
  EXPECT_EQ(read_mesh(dir + "/x.surf.gii").num_cells(), 8);
  EXPECT_THROW(read_mesh(dir + "/x.shape.gii"), Error);
  for (const char* f : {"/x.surf.gii", "/x.shape.gii", "/x.label.gii"})
    std::remove((dir + f).c_str());
  rmdir(dir.c_str());
}

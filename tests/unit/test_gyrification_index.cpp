// gi's computation and output (lib/measure/gyrification_index) on shapes
// whose areas are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "measure/gyrification_index.hpp"

using namespace foldkit;

namespace {
// The corner tetrahedron 0, e_x, e_y, e_z: area 3/2 + sqrt(3)/2, its own hull.
void corner_tet(Points& V, Tris& F, double s = 1) {
  V.resize(4, 3);
  V << 0, 0, 0, s, 0, 0, 0, s, 0, 0, 0, s;
  F.resize(4, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
}
std::string error_of(const Points& V, const Tris& F) {
  try {
    gyrification_index(V, F, "x.off");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(GyrificationIndex, UsedVerticesKeepTheirOrder) {
  Points V(5, 3);
  for (int i = 0; i < 5; ++i) V.row(i) << i, 0, 0;
  Tris F(1, 3);
  F << 4, 0, 2;
  const Points p = used_vertices(V, F);
  ASSERT_EQ(p.rows(), 3);
  EXPECT_EQ(p(0, 0), 0);
  EXPECT_EQ(p(1, 0), 2);
  EXPECT_EQ(p(2, 0), 4);
}

TEST(GyrificationIndex, ConvexSurfaceIsItsOwnHull) {
  Points V;
  Tris F;
  corner_tet(V, F);
  const GyrificationIndex g = gyrification_index(V, F, "t");
  EXPECT_NEAR(g.area, 1.5 + std::sqrt(3.0) / 2, 1e-14);
  EXPECT_NEAR(g.hull_area, g.area, 1e-14);
  EXPECT_NEAR(g.gi, 1, 1e-14);
  EXPECT_EQ(g.vertices, 4);
  EXPECT_EQ(g.boundary_edges, 0);
  EXPECT_TRUE(gi_open_surface_warning(g, "t").empty());
}

TEST(GyrificationIndex, DentedSurfaceExceedsItsHull) {
  // Face (1, 2, 3) replaced by three triangles to q = (0.2, 0.2, 0.2): each
  // has area |(e_y - e_x) x (q - e_x)| / 2 = |(0.2, 0.2, 0.6)| / 2 =
  // sqrt(0.44) / 2; the hull is still the tetrahedron.
  Points V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.2, 0.2;
  Tris F(6, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 4, 2, 3, 4, 3, 1, 4;
  const GyrificationIndex g = gyrification_index(V, F, "d");
  const double area = 1.5 + 1.5 * std::sqrt(0.44), hull = 1.5 + std::sqrt(3.0) / 2;
  EXPECT_NEAR(g.area, area, 1e-14);
  EXPECT_NEAR(g.hull_area, hull, 1e-14);
  EXPECT_NEAR(g.gi, area / hull, 1e-14);  // 1.0545...
  EXPECT_EQ(g.vertices, 5);
  EXPECT_EQ(g.boundary_edges, 0);
}

TEST(GyrificationIndex, OpenSurfacesAndSoupsAreNamedInTheWarning) {
  // Two triangles each with its own corners, two of which coincide.
  Points V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1;
  Tris F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  const GyrificationIndex g = gyrification_index(V, F, "soup.off");
  EXPECT_EQ(g.boundary_edges, 6);
  EXPECT_EQ(g.coincident_vertices, 2u);
  EXPECT_EQ(gi_open_surface_warning(g, "soup.off"),
            "soup.off: the surface is open (6 boundary edges; 2 vertices coincide with others, "
            "so some triangles use separate copies of one point, which leaves area and hull as "
            "for the merged surface); GI compares it with the hull of its vertices all the same");
  GyrificationIndex open = g;
  open.coincident_vertices = 0;
  EXPECT_EQ(gi_open_surface_warning(open, "s"),
            "s: the surface is open (6 boundary edges); GI compares it with the hull of its "
            "vertices all the same");
}

TEST(GyrificationIndex, RefusedInputs) {
  Points V;
  Tris F;
  corner_tet(V, F, 1e60);  // diagonal sqrt(3) 1e60 > 1e50
  EXPECT_NE(error_of(V, F).find("x.off: surface extent (bounding-box diagonal) 1.73"),
            std::string::npos);
  corner_tet(V, F, 1e-6);  // inside the bounds: fine
  EXPECT_NEAR(gyrification_index(V, F, "t").gi, 1, 1e-12);
  corner_tet(V, F);
  V(1, 0) = NAN;
  EXPECT_EQ(error_of(V, F), "x.off: some vertex coordinates are not finite");
  EXPECT_EQ(error_of(V, Tris(0, 3)), "x.off: has no triangles");
  corner_tet(V, F);
  Tris Z(4, 3);  // every triangle repeats a vertex: area 0
  Z << 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 0;
  EXPECT_EQ(error_of(V, Z).substr(0, 52), "x.off: surface area is 0 (every triangle is degenera");
}

TEST(GyrificationIndex, OutputText) {
  GyrificationIndex g;
  g.gi = 0.5, g.area = 2, g.hull_area = 4, g.vertices = 10;
  EXPECT_EQ(gi_text(g, 22.5, "line"), "gi=0.5 area_mm2=2 hull_area_mm2=4 vertices=10 GA=22.5\n");
  EXPECT_EQ(gi_text(g, std::nullopt, "line"),
            "gi=0.5 area_mm2=2 hull_area_mm2=4 vertices=10 GA=NA\n");
  g.gi = 0.1;  // %.17g shows the binary value
  EXPECT_EQ(gi_text(g, std::nullopt, "line").substr(0, 22), "gi=0.10000000000000001");
  const std::string js = gi_text(g, std::nullopt, "json");
  EXPECT_EQ(js.back(), '\n');
  const auto j = nlohmann::ordered_json::parse(js);
  EXPECT_EQ(j.begin().key(), "gi");
  EXPECT_EQ(j["area_mm2"], 2.0);
  EXPECT_EQ(j["vertices"], 10);
  EXPECT_TRUE(j["GA"].is_null());
  EXPECT_EQ(nlohmann::ordered_json::parse(gi_text(g, 30, "json"))["GA"], 30.0);
}

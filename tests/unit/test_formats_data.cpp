// Real meshes from $FOLDKIT_SHARED/data (skipped when absent). Expected counts
// and measures come from the data README, not from our code.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/formats.hpp"
#include "io/mesh_io.hpp"
#include "mesh/boundary.hpp"
#include "mesh/orientation.hpp"

using namespace foldkit;

namespace {

std::string data_path(const std::string& name) {
  const char* s = std::getenv("FOLDKIT_SHARED");
  return std::string(s ? s : "../shared") + "/data/" + name;
}

#define NEED(name)                          \
  const std::string path = data_path(name); \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent, test skipped";

double min_tet_volume(const Mesh& m) {
  double v = 1e300;
  for (Eigen::Index t = 0; t < m.num_cells(); ++t)
    v = std::min(v, tet_volume(m.points.row(m.cells(t, 0)), m.points.row(m.cells(t, 1)),
                               m.points.row(m.cells(t, 2)), m.points.row(m.cells(t, 3))));
  return v;
}

// Divergence theorem; independent of the orientation code's own sum.
double surface_volume(const Mesh& s) {
  double v = 0;
  for (Eigen::Index f = 0; f < s.num_cells(); ++f) {
    Eigen::Vector3d a = s.points.row(s.cells(f, 0)), b = s.points.row(s.cells(f, 1)),
                    c = s.points.row(s.cells(f, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

double surface_area(const Mesh& s) {
  double a = 0;
  for (Eigen::Index f = 0; f < s.num_cells(); ++f) {
    Eigen::Vector3d p = s.points.row(s.cells(f, 0)), q = s.points.row(s.cells(f, 1)),
                    r = s.points.row(s.cells(f, 2));
    a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

struct EdgeStats {
  std::size_t edges = 0, not_two = 0, directed_repeats = 0;
};
EdgeStats edge_stats(const Mesh& s) {
  std::map<std::pair<int, int>, int> undirected, directed;
  for (Eigen::Index f = 0; f < s.num_cells(); ++f)
    for (int k = 0; k < 3; ++k) {
      int u = s.cells(f, k), v = s.cells(f, (k + 1) % 3);
      ++undirected[{std::min(u, v), std::max(u, v)}];
      ++directed[{u, v}];
    }
  EdgeStats e;
  e.edges = undirected.size();
  for (auto& [k, n] : undirected) e.not_two += n != 2;
  for (auto& [k, n] : directed) e.directed_repeats += n != 1;
  return e;
}

void check_tet_mesh(const std::string& path, long nodes, long tets, long faces) {
  Mesh m = read_mesh(path);
  EXPECT_EQ(m.num_points(), nodes);
  ASSERT_EQ(m.num_cells(), tets);
  ASSERT_TRUE(m.is_tet());
  EXPECT_GT(min_tet_volume(m), 0.0);
  Mesh surface;
  surface.points = m.points;
  surface.cells = boundary_faces(m.cells);
  EXPECT_EQ(surface.num_cells(), faces);
  // Outward boundary: the enclosed volume equals the sum of tet volumes.
  double tets_volume = 0;
  for (Eigen::Index t = 0; t < m.num_cells(); ++t)
    tets_volume += tet_volume(m.points.row(m.cells(t, 0)), m.points.row(m.cells(t, 1)),
                              m.points.row(m.cells(t, 2)), m.points.row(m.cells(t, 3)));
  EXPECT_GT(tets_volume, 0.0);
  EXPECT_NEAR(surface_volume(surface), tets_volume, 1e-9 * tets_volume);
  EXPECT_TRUE(m.cell_data.empty()) << "all domain labels are 1: no 'domain' array";
}

}  // namespace

TEST(RealData, BrainSimpRed) {
  NEED("brain_simp_red.mesh");
  check_tet_mesh(path, 8622, 42981, 5058);
}

TEST(RealData, DhcpBrain) {
  NEED("dhcpbrain_ras_iso_fine.mesh");
  check_tet_mesh(path, 4204, 20204, 2858);
}

TEST(RealData, Sphere5Crlf) {
  NEED("sphere5.mesh");
  check_tet_mesh(path, 6761, 35497, 4164);
}

TEST(RealData, BrainThroughVtuIsExact) {
  NEED("brain_simp_red.mesh");
  Mesh m = read_mesh(path);
  std::ostringstream os;
  vtu_format().write(m, os);
  Mesh r = vtu_format().read(os.str(), "mem");
  EXPECT_TRUE(r.points == m.points);
  EXPECT_TRUE(r.cells == m.cells);
}

TEST(RealData, LhGiftiColumnMajor) {
  NEED("lh.gii");
  Mesh m = read_mesh(path);
  ASSERT_EQ(m.num_points(), 40962);
  ASSERT_EQ(m.num_cells(), 81920);
  EXPECT_LT(m.cells.maxCoeff(), 40962);
  EdgeStats e = edge_stats(m);
  EXPECT_EQ(e.not_two, 0u) << "closed manifold: every edge in exactly two triangles";
  EXPECT_EQ(e.directed_repeats, 0u) << "consistently oriented";
  EXPECT_EQ(static_cast<long>(m.num_points()) - static_cast<long>(e.edges) + m.num_cells(), 2);
  EXPECT_GT(surface_volume(m), 0.0);
}

TEST(RealData, SlamGiftiGzip) {
  NEED("slam_example_mesh.gii");
  Mesh m = read_mesh(path);
  ASSERT_EQ(m.num_points(), 2328);
  ASSERT_EQ(m.num_cells(), 4652);
  EXPECT_NEAR(surface_volume(m), 30652.09, 0.01);
  EXPECT_NEAR(surface_area(m), 6436.88, 0.01);
  EXPECT_EQ(edge_stats(m).directed_repeats, 0u);
}

TEST(RealData, InvertedSurfaceAndTetsAreRepaired) {
  NEED("slam_example_mesh.gii");
  Mesh s = read_mesh(path);
  for (Eigen::Index f = 0; f < s.num_cells(); ++f)
    std::swap(s.cells(f, 1), s.cells(f, 2));  // all inward
  EXPECT_LT(surface_volume(s), 0.0);
  EXPECT_EQ(repair_orientation(s), static_cast<std::size_t>(s.num_cells()));
  EXPECT_NEAR(surface_volume(s), 30652.09, 0.01);

  const std::string brain = data_path("brain_simp_red.mesh");
  if (!std::filesystem::exists(brain)) GTEST_SKIP() << brain << " absent";
  Mesh m = read_mesh(brain);
  for (Eigen::Index t = 0; t < m.num_cells(); t += 3) std::swap(m.cells(t, 0), m.cells(t, 1));
  EXPECT_EQ(repair_orientation(m), static_cast<std::size_t>((m.num_cells() + 2) / 3));
  EXPECT_GT(min_tet_volume(m), 0.0);
}

// boundary_faces (mesh/boundary.hpp): the faces that belong to one tet only,
// oriented outward, ordered by (tet, local face); the packed-key path (vertex
// ids below 2^21) and the general path give the same faces.
#include <gtest/gtest.h>

#include <random>

#include "mesh/boundary.hpp"

using namespace foldkit;

namespace {
// A grid of n^3 cubes, each split into 6 positive tets around its diagonal:
// the boundary is 2 triangles per outer cube face, 12 n^2 in all.
Tets cube_grid(int n, Points& X) {
  const int m = n + 1;
  X.resize(m * m * m, 3);
  auto id = [&](int i, int j, int k) { return (k * m + j) * m + i; };
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) X.row(id(i, j, k)) << i, j, k;
  const int split[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                           {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  Tets T(6 * n * n * n, 4);
  int t = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int c[8] = {
            id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        for (const auto& s : split) {
          for (int q = 0; q < 4; ++q) T(t, q) = c[s[q]];
          if (tet_volume(X.row(T(t, 0)), X.row(T(t, 1)), X.row(T(t, 2)), X.row(T(t, 3))) < 0)
            std::swap(T(t, 1), T(t, 2));
          ++t;
        }
      }
  return T;
}
}  // namespace

TEST(BoundaryFaces, CubeGridCountAndOutwardOrientation) {
  Points X;
  const Tets T = cube_grid(3, X);
  const Tris F = boundary_faces(T);
  ASSERT_EQ(F.rows(), 12 * 9);
  // Outward: the divergence theorem gives the enclosed volume 27 > 0.
  double v = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    v += tet_volume(Eigen::Vector3d::Zero(), X.row(F(f, 0)), X.row(F(f, 1)), X.row(F(f, 2)));
  EXPECT_NEAR(v, 27.0, 1e-12);
}

TEST(BoundaryFaces, PackedAndGeneralPathsAgree) {
  // Shuffled tets; the same mesh with every id shifted past 2^21 takes the
  // general path and must give the same faces, shifted.
  Points X;
  Tets T = cube_grid(4, X);
  std::mt19937 rng(8);
  for (Eigen::Index t = T.rows() - 1; t > 0; --t) T.row(t).swap(T.row(rng() % (t + 1)));
  const Tris a = boundary_faces(T);
  const int shift = (1 << 21) + 5;
  const Tris b = boundary_faces((T.array() + shift).matrix());
  ASSERT_EQ(a.rows(), b.rows());
  EXPECT_TRUE(((b.array() - shift).matrix() == a));
}

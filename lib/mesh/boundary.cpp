#include "mesh/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

namespace foldkit {

double tet_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

Tris boundary_faces(const Tets& tets) {
  // For a positive tet (0,1,2,3) these faces have outward normals.
  static constexpr int kFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  struct Entry {
    std::array<int, 3> key;  // sorted vertex ids
    int tet, local;
  };
  std::vector<Entry> e;
  e.reserve(static_cast<std::size_t>(tets.rows()) * 4);
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> k = {tets(t, kFace[f][0]), tets(t, kFace[f][1]), tets(t, kFace[f][2])};
      std::sort(k.begin(), k.end());
      e.push_back({k, static_cast<int>(t), f});
    }
  std::sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : (a.tet != b.tet ? a.tet < b.tet : a.local < b.local);
  });
  std::vector<std::pair<int, int>> owners;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && e[j].key == e[i].key) ++j;
    if (j - i == 1) owners.emplace_back(e[i].tet, e[i].local);
    i = j;
  }
  std::sort(owners.begin(), owners.end());
  Tris faces(static_cast<Eigen::Index>(owners.size()), 3);
  for (std::size_t i = 0; i < owners.size(); ++i)
    for (int k = 0; k < 3; ++k)
      faces(static_cast<Eigen::Index>(i), k) = tets(owners[i].first, kFace[owners[i].second][k]);
  return faces;
}

std::vector<int> face_vertices(const Tris& faces) {
  std::vector<int> v(faces.data(), faces.data() + faces.size());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace foldkit

#include "mesh/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace foldkit {

double tet_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

namespace {
// For a positive tet (0,1,2,3) these faces have outward normals.
constexpr int kFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// Every face of every tet as (key of its sorted vertex ids, 4 tet + local
// face), sorted; a key that occurs once is a boundary face. key(k) maps the
// sorted ids to a key type whose order is theirs.
template <class Key, class MakeKey>
Tris unique_faces(const Tets& tets, MakeKey key) {
  std::vector<std::pair<Key, std::uint64_t>> e;
  e.reserve(static_cast<std::size_t>(tets.rows()) * 4);
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> k = {tets(t, kFace[f][0]), tets(t, kFace[f][1]), tets(t, kFace[f][2])};
      std::sort(k.begin(), k.end());
      e.emplace_back(key(k), 4 * static_cast<std::uint64_t>(t) + static_cast<std::uint64_t>(f));
    }
  std::sort(e.begin(), e.end());
  std::vector<std::uint64_t> owners;  // 4 tet + local face, ascending
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && e[j].first == e[i].first) ++j;
    if (j - i == 1) owners.push_back(e[i].second);
    i = j;
  }
  std::sort(owners.begin(), owners.end());
  Tris faces(static_cast<Eigen::Index>(owners.size()), 3);
  for (std::size_t i = 0; i < owners.size(); ++i)
    for (int k = 0; k < 3; ++k)
      faces(static_cast<Eigen::Index>(i), k) =
          tets(static_cast<Eigen::Index>(owners[i] / 4), kFace[owners[i] % 4][k]);
  return faces;
}
}  // namespace

Tris boundary_faces(const Tets& tets) {
  // Vertex ids below 2^21 (2M nodes): the key packed in 63 bits, so the sort
  // compares integers (three-int keys compared as arrays were most of this
  // function's time); larger meshes keep the three ints. Same order, same
  // faces.
  if (tets.size() == 0 || (tets.minCoeff() >= 0 && tets.maxCoeff() < (1 << 21)))
    return unique_faces<std::uint64_t>(tets, [](const std::array<int, 3>& k) {
      return std::uint64_t(k[0]) << 42 | std::uint64_t(k[1]) << 21 | std::uint64_t(k[2]);
    });
  return unique_faces<std::array<int, 3>>(tets, [](const std::array<int, 3>& k) { return k; });
}

std::vector<int> face_vertices(const Tris& faces) {
  std::vector<int> v(faces.data(), faces.data() + faces.size());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace foldkit

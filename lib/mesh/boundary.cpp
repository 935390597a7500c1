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

Tris faces_of(const Tets& tets, std::vector<std::pair<int, int>>& owners) {
  std::sort(owners.begin(), owners.end());
  Tris faces(static_cast<Eigen::Index>(owners.size()), 3);
  for (std::size_t i = 0; i < owners.size(); ++i)
    for (int k = 0; k < 3; ++k)
      faces(static_cast<Eigen::Index>(i), k) = tets(owners[i].first, kFace[owners[i].second][k]);
  return faces;
}
}  // namespace

Tris boundary_faces(const Tets& tets) {
  // Every face of every tet, keyed by its sorted vertex ids; a key that
  // occurs once is a boundary face, kept with its owner (tet, local face).
  std::vector<std::pair<int, int>> owners;
  const int max_id = tets.size() > 0 ? tets.maxCoeff() : 0;
  if (tets.size() > 0 && tets.minCoeff() >= 0 && max_id < (1 << 21) &&
      tets.rows() < (Eigen::Index{1} << 29)) {
    // Common case: the key packed in 63 bits and (tet, local) in 32, so the
    // sort compares two integers (three-int keys compared as arrays were
    // most of this function's time); the order is the same.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> e;
    e.reserve(static_cast<std::size_t>(tets.rows()) * 4);
    for (Eigen::Index t = 0; t < tets.rows(); ++t)
      for (int f = 0; f < 4; ++f) {
        std::array<int, 3> k = {tets(t, kFace[f][0]), tets(t, kFace[f][1]), tets(t, kFace[f][2])};
        std::sort(k.begin(), k.end());
        const std::uint64_t key =
            std::uint64_t(k[0]) << 42 | std::uint64_t(k[1]) << 21 | std::uint64_t(k[2]);
        e.emplace_back(key, static_cast<std::uint32_t>(4 * t + f));
      }
    std::sort(e.begin(), e.end());
    for (std::size_t i = 0; i < e.size();) {
      std::size_t j = i;
      while (j < e.size() && e[j].first == e[i].first) ++j;
      if (j - i == 1)
        owners.emplace_back(static_cast<int>(e[i].second / 4), static_cast<int>(e[i].second % 4));
      i = j;
    }
    return faces_of(tets, owners);
  }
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
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && e[j].key == e[i].key) ++j;
    if (j - i == 1) owners.emplace_back(e[i].tet, e[i].local);
    i = j;
  }
  return faces_of(tets, owners);
}

std::vector<int> face_vertices(const Tris& faces) {
  std::vector<int> v(faces.data(), faces.data() + faces.size());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace foldkit

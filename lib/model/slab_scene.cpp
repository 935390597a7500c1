#include "model/slab_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/error.hpp"

namespace foldkit {

namespace {
std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1), from the top 53 bits.
double unit_noise(std::uint64_t seed, std::uint64_t i) {
  const std::uint64_t r = splitmix64(splitmix64(seed) ^ (i * 0x632be59bd9b4e019ULL));
  return 2.0 * (static_cast<double>(r >> 11) * 0x1.0p-53) - 1.0;
}

double signed_volume(const Points& X, int a, int b, int c, int d) {
  const Eigen::Vector3d e1 = X.row(b) - X.row(a), e2 = X.row(c) - X.row(a),
                        e3 = X.row(d) - X.row(a);
  return e1.dot(e2.cross(e3)) / 6.0;
}
}  // namespace

std::vector<double> slab_levels(const SlabSceneParams& p) {
  const double a = p.spacing, top = p.nz * a;
  std::vector<double> z;
  if (p.film_layers <= 0) {
    for (int k = 0; k <= p.nz; ++k) z.push_back(k * a);
    return z;
  }
  const double sub = top - p.film_thickness;
  const int ns = std::max(1, static_cast<int>(std::ceil(sub / a - 1e-9)));
  for (int k = 0; k < ns; ++k) z.push_back(sub * k / ns);
  for (int k = 0; k < p.film_layers; ++k) z.push_back(sub + p.film_thickness * k / p.film_layers);
  z.push_back(top);
  return z;
}

State slab_scene(const SlabSceneParams& p) {
  if (p.nx < 1 || p.ny < 1 || p.nz < 1)
    throw Error("slab scene: cell counts must be positive (nx " + std::to_string(p.nx) + ", ny " +
                std::to_string(p.ny) + ", nz " + std::to_string(p.nz) + ")");
  if (!(p.spacing > 0) || !std::isfinite(p.spacing))
    throw Error("slab scene: spacing must be positive and finite");
  if (p.film_layers < 0) throw Error("slab scene: film layers must not be negative");
  if (p.film_layers > 0 && !(p.film_thickness > 0 && p.film_thickness < p.nz * p.spacing))
    throw Error("slab scene: film thickness must be in (0, nz spacing) for a graded film");
  if (p.sharp_film && p.film_layers == 0) throw Error("slab scene: a sharp film needs film layers");
  const std::vector<double> lv = slab_levels(p);
  double dz = p.spacing;
  if (p.film_layers > 0)  // the uniform grid keeps mesh_spacing = a exactly
    for (std::size_t k = 1; k < lv.size(); ++k) dz = std::min(dz, lv[k] - lv[k - 1]);
  if (!(p.amplitude >= 0) || !(p.amplitude < 0.25 * dz))
    throw Error("slab scene: imperfection amplitude must be in [0, spacing/4)");
  const int nzl = static_cast<int>(lv.size()) - 1;  // cell layers
  if (p.growth_normal_axis < 0 || p.growth_normal_axis > 2)
    throw Error("slab scene: growth normal axis must be 0, 1 or 2");

  const int nv = (p.nx + 1) * (p.ny + 1) * (nzl + 1);
  const int nt = 6 * p.nx * p.ny * nzl;
  const double a = p.spacing, top = p.nz * a;
  State s;
  s.X.resize(nv, 3);
  s.y.resize(nv);
  s.velocity_mask.resize(nv, 3);
  for (int k = 0; k <= nzl; ++k)
    for (int j = 0; j <= p.ny; ++j)
      for (int i = 0; i <= p.nx; ++i) {
        const int v = slab_node(p, i, j, k);
        double z = lv[static_cast<std::size_t>(k)];
        if (k == nzl) z += p.amplitude * unit_noise(p.seed, static_cast<std::uint64_t>(i));
        s.X.row(v) << i * a, j * a, z;
        s.y(v) = top - lv[static_cast<std::size_t>(k)];
        const bool roller = i == 0 || i == p.nx, bottom = k == 0;
        s.velocity_mask.row(v) << (bottom || roller ? 0.0 : 1.0), 0.0, (bottom ? 0.0 : 1.0);
      }
  s.x = s.X;
  s.v = Points::Zero(nv, 3);

  // Kuhn subdivision: one tet per ordering of the axes, walking from corner
  // (0,0,0) to (1,1,1) one axis at a time.
  static constexpr std::array<std::array<int, 3>, 6> kPerm = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  s.tets.resize(nt, 4);
  int t = 0;
  s.growth_mask = Eigen::VectorXd::Ones(nt);
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < p.ny; ++j)
      for (int i = 0; i < p.nx; ++i)
        for (const auto& perm : kPerm) {
          // Mirrored cells walk x from the cell's far side (i + 1 to i).
          const bool mirror = p.mirror_cells && (i % 2 == 1);
          std::array<int, 3> c = {mirror ? i + 1 : i, j, k};
          const std::array<int, 3> step = {mirror ? -1 : 1, 1, 1};
          std::array<int, 4> n{};
          n[0] = slab_node(p, c[0], c[1], c[2]);
          for (int s3 = 0; s3 < 3; ++s3) {
            const auto ax = static_cast<std::size_t>(perm[static_cast<std::size_t>(s3)]);
            c[ax] += step[ax];
            n[static_cast<std::size_t>(s3) + 1] = slab_node(p, c[0], c[1], c[2]);
          }
          if (signed_volume(s.X, n[0], n[1], n[2], n[3]) < 0) std::swap(n[2], n[3]);
          // Sharp film: the cell's layer lies above depth h (levels are
          // exact at Lz - h, so compare the layer's mid-depth).
          const double mid =
              top - 0.5 * (lv[static_cast<std::size_t>(k)] + lv[static_cast<std::size_t>(k) + 1]);
          if (p.sharp_film && mid > p.film_thickness) s.growth_mask[t] = 0.0;
          s.tets.row(t++) << n[0], n[1], n[2], n[3];
        }
  s.tet_normal = Points::Zero(nt, 3);
  s.tet_normal.col(p.growth_normal_axis).setOnes();
  s.mesh_spacing = dz;
  s.hemispheres = 1;
  s.long_axis = Eigen::Vector3d::UnitX();
  return s;
}

}  // namespace foldkit

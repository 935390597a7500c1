#include "meshing/prepare_state.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"
#include "mesh/edge_topology.hpp"
#include "model/growth_schedule.hpp"

namespace foldkit {

namespace {
// Longest principal axis of a surface: eigenvector of the largest eigenvalue
// of the area-weighted second moment of its triangles about their centroid.
// The sign makes the largest component positive (deterministic).
Eigen::Vector3d longest_principal_axis(const Points& X, const Tris& F) {
  double area = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = X.row(F(f, 0)), b = X.row(F(f, 1)), d = X.row(F(f, 2));
    const double A = 0.5 * (b - a).cross(d - a).norm();
    area += A;
    c += A * (a + b + d) / 3.0;
  }
  c /= area;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = X.row(F(f, 0)).transpose() - c, b = X.row(F(f, 1)).transpose() - c,
                          d = X.row(F(f, 2)).transpose() - c;
    const double A = 0.5 * (b - a).cross(d - a).norm();
    const Eigen::Vector3d s = a + b + d;
    // Exact integral of p p^T over the triangle.
    M += A / 12.0 * (a * a.transpose() + b * b.transpose() + d * d.transpose() + s * s.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  Eigen::Vector3d axis = es.eigenvectors().col(2).normalized();
  Eigen::Index k;
  axis.cwiseAbs().maxCoeff(&k);
  if (axis[k] < 0) axis = -axis;
  return axis;
}
}  // namespace

State prepare_state(const Points& V, const Tets& T, const PrepareOptions& opt,
                    PrepareReport* report) {
  if (V.rows() == 0 || T.rows() == 0) throw Error("mesh has no nodes or no tetrahedra");
  if (opt.hemispheres != 1 && opt.hemispheres != 2) throw Error("hemispheres must be 1 or 2");
  if (opt.midplane_axis < 0 || opt.midplane_axis > 2)
    throw Error("midplane axis must be 0, 1 or 2");
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite())
      throw Error("node " + std::to_string(i) + " has a non-finite coordinate");

  // Only nodes used by tets take part (others would float unconstrained).
  std::vector<int> used(T.data(), T.data() + T.size());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  if (used.front() < 0 || used.back() >= V.rows()) throw Error("tet vertex index out of range");
  if (used.size() != static_cast<std::size_t>(V.rows()))
    throw Error(std::to_string(V.rows() - static_cast<Eigen::Index>(used.size())) +
                " nodes are not used by any tetrahedron");

  State s;
  s.cog = V.colwise().mean().transpose();
  double maxd = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    maxd = std::max(maxd, (V.row(i) - s.cog.transpose()).cwiseAbs().maxCoeff());
  if (!(maxd > 0)) throw Error("mesh has zero extent");
  s.maxd = maxd;
  s.X = (V.rowwise() - s.cog.transpose()) / maxd;
  s.tets = T;
  s.x = s.X;
  s.v = Points::Zero(V.rows(), 3);

  double volume = 0, min_volume = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const double v =
        tet_volume(s.X.row(T(t, 0)), s.X.row(T(t, 1)), s.X.row(T(t, 2)), s.X.row(T(t, 3)));
    if (!(v > 0))
      throw Error("tetrahedron " + std::to_string(t) + " has non-positive volume " +
                  std::to_string(v) + " (model units)");
    volume += v;
    min_volume = std::min(min_volume, v);
  }

  const Tris F = boundary_faces(T);
  const std::vector<int> sn = face_vertices(F);

  // Reference normals: sum of adjacent face cross products (area-weighted).
  Points N = Points::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = s.X.row(F(f, 0)), b = s.X.row(F(f, 1)), c = s.X.row(F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += n;
  }
  for (int i : sn) {
    const double l = N.row(i).norm();
    if (!(l > 0)) throw Error("surface node " + std::to_string(i) + " has a zero normal");
    N.row(i) /= l;
  }

  std::vector<int> nearest;
  distance_to_surface(s.X, F, opt.distance, s.y, nearest);

  s.tet_normal.resize(T.rows(), 3);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    Eigen::RowVector3d n = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k) n += N.row(nearest[static_cast<std::size_t>(T(t, k))]);
    double l = n.norm();
    if (!(l > 1e-12)) {
      // The four nearest normals cancel (a tet spanning a thin slab): take
      // the first node's so n stays a unit vector.
      n = N.row(nearest[static_cast<std::size_t>(T(t, 0))]);
      l = n.norm();
    }
    s.tet_normal.row(t) = n / l;
  }

  // Mesh spacing a: mean length of the distinct surface edges, summed in
  // (lexicographic) edge order. Only the edge list is needed here: the
  // boundary of a tet mesh is closed by construction, so nothing is refused;
  // its non-manifold edge count and Euler characteristic are reported
  // (mesh-prep prints and writes the latter) as a sanity check on the input
  // tet mesh (docs/design.md section 5.3).
  {
    const EdgeTopology topo = edge_topology(F);
    double sum = 0;
    for (Eigen::Index e = 0; e < topo.num_edges(); ++e)
      sum += (s.X.row(topo.edges(e, 0)) - s.X.row(topo.edges(e, 1))).norm();
    const long count = static_cast<long>(topo.num_edges());
    s.mesh_spacing = sum / static_cast<double>(count);
    if (report) {
      report->nonmanifold_edges = static_cast<std::size_t>(topo.nonmanifold);
      report->surface_euler = static_cast<long>(sn.size()) - count + static_cast<long>(F.rows());
    }
  }
  if (!(s.mesh_spacing > 0)) throw Error("mesh spacing is zero");

  s.long_axis = longest_principal_axis(s.X, F);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i : sn) {
    const double p = s.X.row(i).dot(s.long_axis.transpose());
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  const double bll = hi - lo;

  // Growth mask, per node then averaged per tet as Tallinen does.
  s.growth_mask = Eigen::VectorXd::Ones(T.rows());
  if (opt.growth_mask == GrowthMask::Basal) {
    Eigen::VectorXd g(V.rows());
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
      const Eigen::Vector3d q((s.X(i, 0) + 0.1) * 0.714, s.X(i, 1), s.X(i, 2) - 0.05);
      const double r = q.norm();
      g[i] = r < 0.6 ? std::max(1.0 - 10.0 * (0.6 - r), 0.0) : 1.0;
    }
    for (Eigen::Index t = 0; t < T.rows(); ++t)
      s.growth_mask[t] = 0.25 * (g[T(t, 0)] + g[T(t, 1)] + g[T(t, 2)] + g[T(t, 3)]);
  }

  s.t = 0.0;
  s.ga = kGaMin;
  s.step = 0;
  s.hemispheres = opt.hemispheres;
  s.midplane_axis = opt.midplane_axis;
  s.midplane_offset = opt.midplane_in_input_units
                          ? (opt.midplane_offset - s.cog[opt.midplane_axis]) / maxd
                          : opt.midplane_offset;

  if (report) {
    report->nodes = static_cast<std::size_t>(V.rows());
    report->tets = static_cast<std::size_t>(T.rows());
    report->surface_triangles = static_cast<std::size_t>(F.rows());
    report->surface_nodes = sn.size();
    report->mesh_spacing = s.mesh_spacing;
    report->bll_model = bll;
    report->volume_model = volume;
    report->zoom22_mm = kMmPerModelUnit / bll;
    report->volume_ml_at_bll59 = volume * std::pow(report->zoom22_mm, 3) / 1000.0;
    report->min_tet_volume_model = min_volume;
  }
  return s;
}

}  // namespace foldkit

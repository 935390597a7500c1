// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "spectral/mean_curvature.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

namespace foldkit {

namespace {

// Edge vectors opposite each corner: e0 = v2 - v1, e1 = v0 - v2, e2 = v1 - v0.
struct FaceGeometry {
  Eigen::Vector3d e[3];
  Eigen::Vector3d normal;  // unit
  double area;
};

FaceGeometry face_geometry(const Points& V, const Tris& F, Eigen::Index f) {
  FaceGeometry g;
  const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
  g.e[0] = p2 - p1;
  g.e[1] = p0 - p2;
  g.e[2] = p1 - p0;
  const Eigen::Vector3d c = (p1 - p0).cross(p2 - p0);
  const double cn = c.norm();
  g.area = 0.5 * cn;
  g.normal = cn > 0 ? Eigen::Vector3d(c / cn) : Eigen::Vector3d::Zero();
  return g;
}

}  // namespace

Eigen::MatrixX3d vertex_normals_max(const Points& V, const Tris& F) {
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const FaceGeometry g = face_geometry(V, F, f);
    const double l2[3] = {g.e[0].squaredNorm(), g.e[1].squaredNorm(), g.e[2].squaredNorm()};
    // Corner j is where the edges other than e_j meet.
    for (int j = 0; j < 3; ++j) {
      const double w = g.area / (l2[(j + 1) % 3] * l2[(j + 2) % 3]);
      N.row(F(f, j)) += w * g.normal.transpose();
    }
  }
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0) N.row(i) /= len;
  }
  return N;
}

Eigen::VectorXd mean_curvature(const Points& V, const Tris& F) {
  const Eigen::Index nv = V.rows(), nf = F.rows();
  const Eigen::MatrixX3d N = vertex_normals_max(V, F);
  // Corner areas (Meyer's mixed Voronoi), as slam's calcvertex_normals.
  Eigen::MatrixX3d corner(nf, 3);
  Eigen::VectorXd vertex_area = Eigen::VectorXd::Zero(nv);
  std::vector<FaceGeometry> geo(static_cast<std::size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const FaceGeometry& g = geo[f] = face_geometry(V, F, f);
    const double A = g.area;
    const double l2[3] = {g.e[0].squaredNorm(), g.e[1].squaredNorm(), g.e[2].squaredNorm()};
    const double ew[3] = {l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
                          l2[2] * (l2[0] + l2[1] - l2[2])};
    double c[3];
    if (ew[0] <= 0) {  // obtuse at corner 0
      c[1] = -0.25 * l2[2] * A / g.e[0].dot(g.e[2]);
      c[2] = -0.25 * l2[1] * A / g.e[0].dot(g.e[1]);
      c[0] = A - c[1] - c[2];
    } else if (ew[1] <= 0) {
      c[2] = -0.25 * l2[0] * A / g.e[1].dot(g.e[0]);
      c[0] = -0.25 * l2[2] * A / g.e[1].dot(g.e[2]);
      c[1] = A - c[2] - c[0];
    } else if (ew[2] <= 0) {
      c[0] = -0.25 * l2[1] * A / g.e[2].dot(g.e[1]);
      c[1] = -0.25 * l2[0] * A / g.e[2].dot(g.e[0]);
      c[2] = A - c[0] - c[1];
    } else {
      const double s = 0.5 * A / (ew[0] + ew[1] + ew[2]);
      for (int j = 0; j < 3; ++j) c[j] = s * (ew[(j + 1) % 3] + ew[(j + 2) % 3]);
    }
    for (int j = 0; j < 3; ++j) {
      corner(f, j) = c[j];
      vertex_area[F(f, j)] += c[j];
    }
  }
  // Per face: least squares for (ku, kuv, kv) from normal differences along
  // edges: [e.t e.b 0; 0 e.t e.b] x = [dn.t; dn.b], dn_j = n_{j+2} - n_{j+1}.
  Eigen::VectorXd trace_sum = Eigen::VectorXd::Zero(nv);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const FaceGeometry& g = geo[f];
    const Eigen::Vector3d t = g.e[0].normalized();
    const Eigen::Vector3d b = g.normal.cross(t).normalized();
    Eigen::Matrix<double, 6, 3> A = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> r;
    for (int j = 0; j < 3; ++j) {
      const double u = g.e[j].dot(t), v = g.e[j].dot(b);
      const Eigen::Vector3d dn = N.row(F(f, (j + 2) % 3)) - N.row(F(f, (j + 1) % 3));
      A(2 * j, 0) = u;
      A(2 * j, 1) = v;
      A(2 * j + 1, 1) = u;
      A(2 * j + 1, 2) = v;
      r[2 * j] = dn.dot(t);
      r[2 * j + 1] = dn.dot(b);
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(r);
    const double tr = x[0] + x[2];
    for (int j = 0; j < 3; ++j) {
      const int vtx = F(f, j);
      trace_sum[vtx] += corner(f, j) / vertex_area[vtx] * tr;
    }
  }
  return 0.5 * trace_sum;
}

}  // namespace foldkit

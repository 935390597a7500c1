#include "spectral/laplace_beltrami.hpp"

#include <Eigen/Geometry>
#include <vector>

namespace foldkit {

void laplace_beltrami(const Points& V, const Tris& F, SparseMatrixd& L, SparseMatrixd& B) {
  const Eigen::Index n = V.rows(), nf = F.rows();
  std::vector<Eigen::Triplet<double>> tl, tb;
  tl.reserve(static_cast<std::size_t>(nf) * 9);
  tb.reserve(static_cast<std::size_t>(nf) * 9);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int idx[3] = {F(f, 0), F(f, 1), F(f, 2)};
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = V.row(idx[k]).transpose();
    const double area2 = (p[1] - p[0]).cross(p[2] - p[0]).norm();  // twice the area
    const double area = 0.5 * area2;
    for (int k = 0; k < 3; ++k) {
      // Edge (i, j) opposite corner k; cot at k = (a.b)/|a x b|.
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const Eigen::Vector3d a = p[i] - p[k], b = p[j] - p[k];
      const double w = 0.5 * a.dot(b) / area2;  // cot/2
      tl.emplace_back(idx[i], idx[j], -w);
      tl.emplace_back(idx[j], idx[i], -w);
      tl.emplace_back(idx[i], idx[i], w);
      tl.emplace_back(idx[j], idx[j], w);
      tb.emplace_back(idx[i], idx[j], area / 12.0);
      tb.emplace_back(idx[j], idx[i], area / 12.0);
      tb.emplace_back(idx[k], idx[k], area / 6.0);
    }
  }
  L.resize(n, n);
  B.resize(n, n);
  L.setFromTriplets(tl.begin(), tl.end());
  B.setFromTriplets(tb.begin(), tb.end());
  L.makeCompressed();
  B.makeCompressed();
}

}  // namespace foldkit

// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "spectral/ritz_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace foldkit {

void ritz_pairs(const Eigen::VectorXd& theta, const Eigen::MatrixXd& S,
                const Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>& V,
                const double* r, double r_scale, const SparseMatrixd& L, const SparseMatrixd& B,
                int nev, double* values, double* vectors) {
  const Eigen::Index n = V.rows(), m = V.cols();
  // Wanted: the nev largest |theta| (nearest sigma).
  std::vector<int> wanted(static_cast<std::size_t>(m));
  std::iota(wanted.begin(), wanted.end(), 0);
  std::stable_sort(wanted.begin(), wanted.end(),
                   [&](int x, int y) { return std::abs(theta[x]) > std::abs(theta[y]); });
  Eigen::MatrixXd Sw(m, nev);
  Eigen::VectorXd pur(nev);
  for (int k = 0; k < nev; ++k) {
    const int i = wanted[static_cast<std::size_t>(k)];
    Sw.col(k) = S.col(i);
    pur[k] = r_scale * S(m - 1, i) / theta[i];
  }
  Eigen::MatrixXd Z(n, nev);
  Z.noalias() = V * Sw;
  if (r) Z.noalias() += Eigen::Map<const Eigen::VectorXd>(r, n) * pur.transpose();
  Eigen::VectorXd q(nev), Lz(n), Bz(n);
  for (int k = 0; k < nev; ++k) {
    Lz.noalias() = L * Z.col(k);
    Bz.noalias() = B * Z.col(k);
    q[k] = Z.col(k).dot(Lz) / Z.col(k).dot(Bz);
  }
  std::vector<int> order(static_cast<std::size_t>(nev));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return q[x] < q[y]; });
  Eigen::Map<Eigen::MatrixXd> out(vectors, n, nev);
  for (int k = 0; k < nev; ++k) {
    values[k] = q[order[static_cast<std::size_t>(k)]];
    out.col(k) = Z.col(order[static_cast<std::size_t>(k)]);
  }
}

}  // namespace foldkit

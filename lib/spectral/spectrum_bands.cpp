// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "spectral/spectrum_bands.hpp"

#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace foldkit {

Eigen::VectorXd spectral_coefficients(const Eigen::VectorXd& f, const SparseMatrixd& B,
                                      const Eigen::MatrixXd& Phi) {
  if (f.size() != B.rows() || Phi.rows() != B.rows())
    throw Error("spectral coefficients: field has " + std::to_string(f.size()) + " values, basis " +
                std::to_string(Phi.rows()) + " rows, mass matrix " + std::to_string(B.rows()));
  const Eigen::VectorXd Bf = B * f;
  return Phi.transpose() * Bf;
}

std::vector<BandRange> spectral_bands(const Eigen::VectorXd& lambda) {
  const int N = static_cast<int>(lambda.size());
  if (N < 3 || !(lambda[1] > 0))
    throw Error("spectral bands need at least 3 eigenvalues with lambda_1 > 0");
  const double l1 = lambda[1], lmax = lambda[N - 1];
  const int nbands = static_cast<int>(std::floor(std::log(lmax / l1) / std::log(4.0))) + 2;
  std::vector<BandRange> bands(static_cast<std::size_t>(nbands));
  bands[0] = {0, 0};
  for (int k = 1; k + 1 < nbands; ++k) {
    const double lo = l1 * std::pow(4.0, k - 1), hi = l1 * std::pow(4.0, k);
    int first = N, last = -1;
    for (int i = 0; i < N; ++i) {
      if (lambda[i] >= lo && first == N) first = i;
      if (lambda[i] <= hi) last = i;
    }
    bands[k] = {first, last};
  }
  bands[nbands - 1] = {bands[nbands - 2][1] + 1, N - 1};
  return bands;
}

std::vector<double> band_powers(const Eigen::VectorXd& C, const std::vector<BandRange>& bands) {
  std::vector<double> p;
  for (const BandRange& b : bands) {
    double s = 0;
    for (int i = b[0]; i <= b[1]; ++i) s += C[i] * C[i];
    p.push_back(s);
  }
  return p;
}

Eigen::MatrixXd band_synthesis(const Eigen::MatrixXd& Phi, const Eigen::VectorXd& C,
                               const std::vector<BandRange>& bands) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(Phi.rows(), static_cast<Eigen::Index>(bands.size()));
  for (std::size_t k = 0; k < bands.size(); ++k) {
    const int a = bands[k][0], b = bands[k][1];
    if (b < a) continue;
    S.col(static_cast<Eigen::Index>(k)).noalias() =
        Phi.middleCols(a, b - a + 1) * C.segment(a, b - a + 1);
  }
  return S;
}

Eigen::VectorXi dominant_band(const Eigen::VectorXd& f, const Eigen::MatrixXd& synthesis) {
  const Eigen::Index n = f.size(), nb = synthesis.cols();
  Eigen::VectorXi label = Eigen::VectorXi::Zero(n);
  if (nb < 2) return label;
  for (Eigen::Index v = 0; v < n; ++v) {
    Eigen::Index best = 1;
    for (Eigen::Index k = 2; k < nb; ++k) {
      const double s = synthesis(v, k), cur = synthesis(v, best);
      if (f[v] > 0 ? s > cur : s < cur) best = k;
    }
    label[v] = static_cast<int>(f[v] > 0 ? best : -best);
  }
  return label;
}

std::vector<std::array<int, 2>> band_parcels(const Tris& F, const Eigen::VectorXi& labels,
                                             int max_band) {
  const int n = static_cast<int>(labels.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (labels[a] != labels[b]) continue;
      const int ra = find(a), rb = find(b);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  std::vector<std::array<int, 2>> count(static_cast<std::size_t>(std::max(0, max_band)),
                                        std::array<int, 2>{0, 0});
  for (int v = 0; v < n; ++v) {
    if (find(v) != v) continue;
    const int l = labels[v];
    if (l == 0 || std::abs(l) > max_band) continue;
    count[static_cast<std::size_t>(std::abs(l) - 1)][l > 0 ? 0 : 1]++;
  }
  return count;
}

}  // namespace foldkit

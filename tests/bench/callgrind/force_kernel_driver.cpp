// Callgrind driver for the force passes (docs/design.md section 8.1):
// ElasticBody::forces on an n^3 cube grid split into 6 tets per cube
// (Kuhn), positions perturbed, grey matter within the cortical thickness of
// the faces. Built for x86-64-v3 by run.sh, because the tools' own
// -march=native build may use AVX-512, which valgrind cannot run.
// Usage: force_kernel_driver [n = 19] [evaluations = 3]; prints the sizes,
// the energy, the inverted count and an FNV-1a hash of the force bytes
// (equal hashes: bitwise equal forces).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "model/elastic_body.hpp"

using namespace foldkit;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 19, evals = argc > 2 ? std::atoi(argv[2]) : 3;
  const int m = n + 1;
  const double h = 1.0 / n;
  auto id = [&](int i, int j, int k) { return (i * m + j) * m + k; };
  Points X(m * m * m, 3);
  Eigen::VectorXd y(m * m * m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        X.row(id(i, j, k)) << i * h, j * h, k * h;
        y[id(i, j, k)] = h * std::min({i, j, k, n - i, n - j, n - k});
      }
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  Tets T(6 * n * n * n, 4);
  int e = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& p : perm) {
          int c[3] = {i, j, k}, v[4];
          v[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            v[s + 1] = id(c[0], c[1], c[2]);
          }
          Eigen::Matrix3d A;
          for (int s = 0; s < 3; ++s) A.col(s) = (X.row(v[s + 1]) - X.row(v[0])).transpose();
          if (A.determinant() < 0) std::swap(v[2], v[3]);
          T.row(e++) << v[0], v[1], v[2], v[3];
        }
  Points N(T.rows(), 3);
  for (Eigen::Index q = 0; q < T.rows(); ++q) N.row(q) << 0.6, 0.0, 0.8;
  const Eigen::VectorXd mask = Eigen::VectorXd::Ones(T.rows());
  ElasticBody body(X, T, N, y, mask, ModelParams{});
  Points x = X;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int r = 0; r < 3; ++r) x(i, r) += 0.004 * std::sin(1.0 + 7.0 * i + 3.0 * r);
  Points f;
  double E = 0.0;
  long inv = 0;
  for (int it = 0; it < evals; ++it) inv = body.forces(x, 0.3, f, it == 0 ? &E : nullptr);
  std::uint64_t hash = 1469598103934665603ull;
  const auto* b = reinterpret_cast<const unsigned char*>(f.data());
  for (std::size_t q = 0; q < sizeof(double) * f.size(); ++q)
    hash = (hash ^ b[q]) * 1099511628211ull;
  std::printf("tets %ld nodes %ld evals %d inverted %ld E %.17g fhash %016llx path %s\n",
              static_cast<long>(T.rows()), static_cast<long>(X.rows()), evals, inv, E,
              static_cast<unsigned long long>(hash), simd_path_name(body.simd()));
}

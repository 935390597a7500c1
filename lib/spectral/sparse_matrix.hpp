// The sparse matrix type of the spectral layer: Laplace-Beltrami operators,
// their factorisations and the eigen-solver share it.
#pragma once
#include <Eigen/Sparse>

namespace foldkit {

// Column-major with int indices, so products with vectors stay
// single-threaded and deterministic (the same bytes for any --threads).
using SparseMatrixd = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

}  // namespace foldkit

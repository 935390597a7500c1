// SPANGY spectrum of a per-vertex field on the Laplace-Beltrami eigenbasis
// (Germanaud et al. 2012; slam.spangy), docs/design.md section 5.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "mesh/mesh.hpp"
#include "spectral/sparse_matrix.hpp"

namespace foldkit {

// Inclusive [first, last] eigenpair indices of one band.
using BandRange = std::array<int, 2>;

// C_i = f^T B phi_i.
//   f    #V field (mean curvature, 1/mm)
//   B    #V by #V mass matrix
//   Phi  #V by N B-orthonormal eigenvectors
// Returns N coefficients (1/mm * mm = dimensionless for curvature on mm).
Eigen::VectorXd spectral_coefficients(const Eigen::VectorXd& f, const SparseMatrixd& B,
                                      const Eigen::MatrixXd& Phi);

// Bands from N ascending eigenvalues (N >= 3, lambda_1 > 0): B0 = {0}; band
// k >= 1 holds indices with lambda in [l1 4^(k-1), l1 4^k] (l1 = lambda_1);
// floor(log4(lambda_max / l1)) + 2 bands, the last taking every index above
// the previous band. A band may be empty (last < first).
std::vector<BandRange> spectral_bands(const Eigen::VectorXd& lambda);

// Sum of C_i^2 over each band (raw power, dimensionless).
std::vector<double> band_powers(const Eigen::VectorXd& C, const std::vector<BandRange>& bands);

// #V by #bands: column k = sum over band k of C_i phi_i (band synthesis).
Eigen::MatrixXd band_synthesis(const Eigen::MatrixXd& Phi, const Eigen::VectorXd& C,
                               const std::vector<BandRange>& bands);

// Local dominant band per vertex (#V labels): where f > 0, +k of the band
// k >= 1 whose synthesis is largest there; where f <= 0, -k of the band
// whose synthesis is smallest (most negative). B0 (a constant) is excluded.
Eigen::VectorXi dominant_band(const Eigen::VectorXd& f, const Eigen::MatrixXd& synthesis);

// Parcels: connected components (through mesh edges) of vertices sharing a
// label. Returns, for labels k = 1..max_band, {count of +k parcels, count of
// -k parcels} (index 0 holds band 1).
std::vector<std::array<int, 2>> band_parcels(const Tris& F, const Eigen::VectorXi& labels,
                                             int max_band);

}  // namespace foldkit

// P1 finite-element Laplace-Beltrami operator of a triangle surface, as slam
// builds it (lap_type 'fem'), so spectra are comparable with the literature.
#pragma once
#include "mesh/mesh.hpp"
#include "spectral/sparse_matrix.hpp"

namespace foldkit {

// Inputs:
//   V  #V by 3 vertex positions (any length unit, say mm)
//   F  #F by 3 triangles (0-based)
// Outputs (both #V by #V, symmetric, same sparsity pattern):
//   L  cotangent stiffness, L_ij = -(cot a_ij + cot b_ij)/2 for an edge ij,
//      L_ii = -sum_j L_ij; positive semi-definite, dimensionless
//   B  consistent mass matrix: per triangle area/6 on the diagonal and
//      area/12 off it (length unit squared); 1^T B 1 = surface area
// Eigenpairs of L phi = lambda B phi have lambda in 1/length^2.
void laplace_beltrami(const Points& V, const Tris& F, SparseMatrixd& L, SparseMatrixd& B);

}  // namespace foldkit

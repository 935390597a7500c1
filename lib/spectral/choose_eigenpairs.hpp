// How many Laplace-Beltrami eigenpairs N a SPANGY run computes
// (docs/design.md section 5.8): the study's fixed N = 1500, or N chosen from
// the surface so that band 6 (eigenvalues from 1024 lambda_1, section 5.7)
// is covered up to the same multiple of lambda_1 on every surface, whatever
// its area and resolution.
//
// Why a multiple of lambda_1 and not of the area: bands are defined relative
// to lambda_1, and by Weyl's law lambda_N / lambda_1 ~ 4 pi N / (lambda_1 A),
// where lambda_1 A is a shape constant (8 pi for a sphere): scaling N with
// the area does not keep band 6 fixed. What moves lambda_N / lambda_1 at a
// fixed N is the mesh resolution (P1 eigenvalues converge from above), which
// only counting the eigenvalues below the band's end (the inertia of
// L - sigma B) captures.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

// The study's N.
constexpr int kStudyEigenpairs = 1500;
// Band 6 spans [1024, 4096] lambda_1; --eigenpairs band6 covers it up to its
// geometric middle, 2048 lambda_1 (wavelengths 1/32 to 1/45 of lambda_1's;
// half the band's octave). Covering all of it (4096) would take about four
// times the study's N, on coarse surfaces more eigenpairs than P1 resolves.
constexpr double kBand6EndRatio = 2048;

// --eigenpairs: a positive count, or "band6". Returns the count (0 for
// "band6"), or nullopt for anything else.
std::optional<int> parse_eigenpairs(const std::string& text);

// Weyl's estimate of the number of eigenvalues below sigma on a closed
// surface of area A (mm^2): A sigma / (4 pi) (sigma in 1/mm^2).
double weyl_count(double area, double sigma);

// The number of eigenvalues of L phi = lambda B phi below sigma: the
// negative pivots of the LDL^T of L - sigma B (Sylvester's law of inertia,
// as the slices use it, section 5.5). L, B #V by #V (laplace_beltrami.hpp).
// A (nearly) singular factorisation moves sigma up by growing steps from
// 1e-9 of `scale` (1/mm^2, e.g. the Weyl spacing 4 pi / A), at most 12
// times; then throws Error.
int eigenvalues_below(const SparseMatrixd& L, const SparseMatrixd& B, double sigma, double scale);

struct EigenpairChoice {
  std::string rule = "band6";
  double end_ratio = kBand6EndRatio;  // band 6 covered up to end_ratio * lambda_1
  double lambda_1 = 0;                // 1/mm^2
  double end_lambda = 0;              // end_ratio * lambda_1, 1/mm^2
  double weyl_estimate = 0;           // weyl_count(area, end_lambda) + 1
  int below_end = 0;                  // eigenvalues below end_lambda (inertia)
  int eigenpairs = 0;                 // N = below_end + 1: lambda_{N-1} >= end_lambda
};

// N for a spectrum whose eigenvalue count below sigma is count_below(sigma):
// the smallest N whose largest eigenvalue lambda_{N-1} reaches
// end_ratio * lambda_1, i.e. below_end + 1. lambda_1 > 0 (1/mm^2), area in
// mm^2 (for the Weyl estimate only).
EigenpairChoice choose_eigenpairs(const std::function<int(double)>& count_below, double lambda_1,
                                  double area, double end_ratio = kBand6EndRatio);

// The JSON record of a choice: {rule, end_ratio, lambda_1, end_lambda,
// weyl_estimate, below_end, eigenpairs}.
nlohmann::ordered_json eigenpair_choice_json(const EigenpairChoice& c);

}  // namespace foldkit

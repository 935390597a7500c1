// spangy's JSON result (docs/design.md section 5): the bands of one spectrum
// with their eigenvalue ranges, wavelengths and powers, the folding power,
// the parcels, and the run's timings.
#pragma once
#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "spectral/eigen_solve.hpp"
#include "spectral/spectrum_bands.hpp"

namespace foldkit {

struct SpangyTimings {  // wall seconds
  double curvature = 0, assembly = 0, factorisation = 0, eigen_solve = 0, spectrum = 0, total = 0;
};

struct SpangyReportInput {
  std::string surface;                      // its name ("stdin" for -)
  int vertices = 0;                         // #V
  double area_mm2 = 0;                      // total surface area
  std::optional<double> ga;                 // the surface's GA field, if any (weeks)
  Eigen::VectorXd eigenvalues;              // N ascending, eigenvalues[0] = 0 (1/mm^2), N >= 2
  std::string curvature;                    // "computed" or "file:array"
  int clipped_vertices = 0;                 // z-score clipped
  std::vector<BandRange> bands;             // spectral_bands(eigenvalues)
  std::vector<double> power;                // band_powers, one per band
  std::vector<std::array<int, 2>> parcels;  // band_parcels: {+k, -k} for bands 1..
  double sum_c2 = 0, integral_h2 = 0;       // sum of C_i^2 and H^T B H
  SpangyTimings timings;
  std::optional<EigenSolveStats> solver;  // its counts, when the eigenpairs were solved for
  double memory_estimate_gib = 0;
  // The N coefficients C_i = H^T B phi_i; written per eigenpair only when set
  // (spangy --coefficients).
  std::optional<Eigen::VectorXd> coefficients;
  // How N was chosen (choose_eigenpairs.hpp), null for a fixed --eigenpairs N.
  nlohmann::ordered_json eigenpairs_rule;
};

// Band k's name and nominal eigenvalue bounds (1/mm^2): "B0" [0, 0]; "Bk"
// [l1 4^(k-1), l1 4^k] for k >= 1 (spectral_bands; the last band ends at
// lambda_max, below its upper bound).
std::string band_name(int k);
std::array<double, 2> band_lambda_range(int k, double lambda_1);

// Keys in this order: surface, vertices, area_mm2, GA (or null), eigenpairs
// (N), lambda_1, lambda_max, curvature, clipped_vertices, band_ranges
// ([first, last] per band), band_wavelength_mm ([2 pi / sqrt(lambda_first),
// 2 pi / sqrt(lambda_last)], [null, null] for B0 and empty bands),
// band_power, relative_power (power / sum of bands 1.., null for B0 or when
// that sum is not positive), folding_power (B4 + B5 + B6, null with fewer
// than 7 bands), parcels ({band, positive, negative} for bands 1..), sum_c2,
// integral_h2, timings_s, eigen_solver (slices, operator_applies, restarts, second_passes;
// only with `solver`), memory_estimate_gib; then bands (one object per band:
// name, lambda_range (band_lambda_range), eigenpairs (band_ranges' pair),
// wavelength_mm, power, relative_power: the band_* arrays above gathered by
// band, with names), and coefficients ({lambda: [N], c: [N]}, only with
// in.coefficients).
// When eigenpairs_rule is not null it follows eigenpairs, as key eigenpairs_rule.
nlohmann::ordered_json spangy_report(const SpangyReportInput& in);

// spangy --format csv: one row per band after the header
//   band,name,lambda_min,lambda_max,first,last,wavelength_max_mm,
//   wavelength_min_mm,power,relative_power
// (lambda in 1/mm^2, as in the JSON's bands; empty cells where the JSON has
// null). Numbers with 17 significant digits; no provenance comment (the
// tool adds it).
std::string spangy_bands_csv(const SpangyReportInput& in);

}  // namespace foldkit

#include "model/thin_film.hpp"

#include <cmath>
#include <numbers>

namespace foldkit {

double plane_strain_modulus(double mu, double K) {
  const double nu = (3 * K - 2 * mu) / (2 * (3 * K + mu));
  return 2 * mu / (1 - nu);
}

ThinFilmPrediction thin_film_prediction(double ratio, double bulk, double h) {
  const double Er = plane_strain_modulus(1.0, bulk) / plane_strain_modulus(1.0 / ratio, bulk);
  ThinFilmPrediction p;
  p.onset_plane_strain = 0.25 * std::pow(3.0 / Er, 2.0 / 3.0);
  p.wavelength_plane_strain = 2 * std::numbers::pi * h * std::cbrt(Er / 3.0);
  p.onset_incompressible = 0.25 * std::pow(3.0 / ratio, 2.0 / 3.0);
  p.wavelength_incompressible = 2 * std::numbers::pi * h * std::cbrt(ratio / 3.0);
  return p;
}

}  // namespace foldkit

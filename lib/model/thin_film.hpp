// Thin-film wrinkling theory for a stiff film (shear modulus mu_f) on a
// compliant substrate (mu_s) that both have bulk modulus K, the yardstick of
// the slab scene (docs/design.md section 6.4): small-strain onset strain
// eps_c = 1/4 (3 Ebar_s / Ebar_f)^(2/3) and wavelength
// lambda = 2 pi h (Ebar_f / (3 Ebar_s))^(1/3), with each layer's
// plane-strain modulus Ebar = 2 mu / (1 - nu), nu = (3K - 2 mu) / (2 (3K +
// mu)). With a shared K the two layers' nu differ; the incompressible
// values (nu = 1/2 in both, Ebar_f / Ebar_s = mu_f / mu_s) are given too.
#pragma once

namespace foldkit {

// Ebar = 2 mu / (1 - nu) of an isotropic solid with shear modulus mu and
// bulk modulus K (same units as mu).
double plane_strain_modulus(double mu, double K);

struct ThinFilmPrediction {
  double onset_plane_strain = 0, wavelength_plane_strain = 0;      // with each layer's Ebar
  double onset_incompressible = 0, wavelength_incompressible = 0;  // nu = 1/2
};

// ratio = mu_f / mu_s (> 1), bulk = K / mu_f, h: film thickness (the
// wavelengths are in its units).
ThinFilmPrediction thin_film_prediction(double ratio, double bulk, double h);

}  // namespace foldkit

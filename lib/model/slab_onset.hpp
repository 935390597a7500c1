// Wrinkling onset of a slab scene (slab_scene.hpp) as a bifurcation point,
// free of the loading rate and of the imperfection's spectrum: the film is
// grown to a fixed strain (a short ramp, then held), one surface mode
// cos(pi X / Lx) is seeded, and the damped dynamics of grow (simulation.hpp:
// f - gamma V0 v, masses rho V0, semi-implicit Euler, velocity_mask) run at
// that fixed growth. The growth rate sigma = d ln|c1| / dt of the mode's
// cosine coefficient c1 (of the seeded run minus an unseeded twin) at the top is negative below the
// onset strain of that wavelength and positive above; the onset eps_c(lambda = 2 Lx) is the root of
// sigma(eps) (regula falsi). results/validation/ELEMENTS.md.
//
// Growth: alpha is set so that g = 1 + alpha gm(0) = 1 / (1 - strain) at
// model time 1; the ramp runs the growth's model time from 0 to 1 over
// `ramp`, then holds it at 1.
#pragma once
#include <functional>
#include <vector>

#include "model/model_params.hpp"
#include "model/state.hpp"

namespace foldkit {

enum class SlabElement { Linear, Quadratic };

struct ModeGrowthParams {
  SlabElement element = SlabElement::Linear;
  double strain = 0.1;        // film compressive strain 1 - 1/g held after the ramp
  double ramp = 0.02;         // model time of the growth ramp
  double duration = 0.3;      // model time of the run (ramp included); long enough for the
                              // slowest mode to dominate its last third
  double seed = 1e-5;         // initial amplitude of the mode at the top, model units
  bool subtract_base = true;  // run an unseeded twin and measure the difference (needed
                              // when the flat state is not uniform in x: plain Kuhn cells)
  double dt_scale = 2.0;      // dt = 0.05 dt_scale sqrt(rho s^2 / K), s = mesh_spacing
                              // (linear) or mesh_spacing / 2 (quadratic)
};

struct ModeGrowth {
  double rate = 0;        // sigma: least-squares slope of ln|c1| over the last third, 1/t
  double c1 = 0;          // c1 of the perturbation (seeded minus base run) at the end
  double thickening = 0;  // mean rise of the top at the end, model units
  long steps = 0;         // steps of each of the two runs
  long inverted = 0;      // tets (quadrature points) with det <= 0 at the end
};

// s: a slab scene with zero imperfection (its x-ends are the mirror planes,
// so c1 is the longest mode in the box, wavelength 2 Lx). p: the material
// (mu_grey = film, mu_white = substrate, bulk, density, damping) and H
// (thickness_initial; thickening must be 0); p.alpha is ignored.
// Throws Error when the dynamics blow up (a node moves more than a tenth of
// the spacing in a step).
ModeGrowth mode_growth(const State& s, const ModelParams& p, const ModeGrowthParams& m);

// Root of a function increasing through zero by regula falsi (Illinois),
// from x0 < x1; extends the bracket by steps of (x1 - x0) when f(x0), f(x1)
// have the same sign (at most 8 times). Stops when the bracket is narrower
// than tol or after max_evals evaluations of f. *evals counts them.
double increasing_root(const std::function<double(double)>& f, double x0, double x1, double tol,
                       int max_evals, int* evals = nullptr);

}  // namespace foldkit

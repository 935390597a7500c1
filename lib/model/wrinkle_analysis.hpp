// Measures of the top surface of a slab state (lib/model/slab_scene.hpp): the
// vertical displacement profile along x, its dominant cosine mode (the x-ends
// are rollers, so the natural modes are cos(n pi x / Lx)), amplitudes, the
// sharpest bend of the current profile (creases) and the film strain implied
// by the growth law. Used by tools/wrinkle-measure and the validation pipeline.
#pragma once
#include <vector>

#include "model/state.hpp"

namespace foldkit {

struct WrinkleMeasure {
  double t = 0, ga = 0;
  double g = 1;                     // growth factor at the surface: 1 + alpha t gm(0)
  double strain = 0;                // film compressive strain under the lateral constraint: 1 - 1/g
  double film_thickness = 0;        // H(t) of the state's parameters, model units
  double length = 0;                // Lx, reference extent of the top profile along x
  int top_nodes = 0;                // nodes on the measured profile (the y = min plane)
  double amplitude_rms = 0;         // RMS of w - mean(w), w = z - Z of the top nodes
  double amplitude_half_range = 0;  // (max w - min w) / 2
  int dominant_mode = 0;            // n of the largest cosine coefficient, n >= 1
  double dominant_coefficient = 0;  // |c_n|, model units
  double wavelength = 0;            // 2 Lx / n
  double wavelength_interpolated = 0;  // 2 Lx / n*, n* from a parabola through |c|
  double max_turn_deg = 0;             // largest turning angle between consecutive segments
                                       // of the current profile, degrees (creases: large)
  double thickening = 0;               // mean w (uniform rise of the top by film thickening)
};

// Profile sample: reference x, current x, current z, w = z - Z.
struct ProfilePoint {
  double X, x, z, w;
};

// Throws Error when the state has no parameters (never grown: alpha unknown
// is fine, strain 0), fewer than 4 top nodes, or non-finite values.
WrinkleMeasure wrinkle_measure(const State& s, std::vector<ProfilePoint>* profile = nullptr);

}  // namespace foldkit

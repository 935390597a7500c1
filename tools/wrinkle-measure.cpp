// wrinkle-measure: wavelength, amplitude, crease sharpness and film strain of
// a grown slab state (lib/model/wrinkle_analysis.hpp), as JSON.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "io/state_io.hpp"
#include "model/state.hpp"
#include "model/wrinkle_analysis.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output = "-", profile;
} opt;
}  // namespace

ToolSpec spec() {
  return {"wrinkle-measure",
          "wavelength, amplitude and strain of a grown slab state",
          "Reads a slab state (scene-slab, then grow) and prints JSON: t, GA, the surface "
          "growth factor g = 1 + alpha t gm(0) and the film's compressive strain 1 - 1/g under "
          "the lateral constraint, the film thickness H(t), the profile length Lx, the "
          "vertical displacement w = z - Z of the top nodes (y = min plane): RMS and half "
          "range about its mean, the dominant cosine mode n (x-ends are rollers) and "
          "wavelength 2 Lx / n (also interpolated with a parabola through the mode "
          "spectrum), and the largest turning angle of the current profile in degrees (a "
          "crease shows as a sharp bend). Lengths in model units. --profile writes the "
          "profile as CSV (X, x, z, w).",
          {kAllen1969}};
}

void usage(App& app) {
  app.add_option("STATE", opt.input, "slab state .vtu ('-' = stdin)")->required();
  add_output(app, "-o,--output", opt.output, "JSON result; - = stdout")->capture_default_str();
  add_output(app, "--profile", opt.profile, "CSV of the top profile: X,x,z,w (model units)");
}

void run() {
  const State s = read_state(opt.input);
  std::vector<ProfilePoint> prof;
  const WrinkleMeasure m = with_context(
      opt.input, [&] { return wrinkle_measure(s, opt.profile.empty() ? nullptr : &prof); });
  nlohmann::ordered_json j;
  j["t"] = m.t;
  j["GA"] = m.ga;
  j["g"] = m.g;
  j["strain"] = m.strain;
  j["film_thickness"] = m.film_thickness;
  j["length"] = m.length;
  j["top_nodes"] = m.top_nodes;
  j["amplitude_rms"] = m.amplitude_rms;
  j["amplitude_half_range"] = m.amplitude_half_range;
  j["dominant_mode"] = m.dominant_mode;
  j["dominant_coefficient"] = m.dominant_coefficient;
  j["wavelength"] = m.wavelength;
  j["wavelength_interpolated"] = m.wavelength_interpolated;
  j["max_turn_deg"] = m.max_turn_deg;
  j["thickening"] = m.thickening;
  const std::string out = json_with_provenance(j.dump(2) + "\n");
  if (!opt.profile.empty()) {
    std::string csv = csv_provenance_comment() + "X,x,z,w\n";
    char b[128];
    for (const ProfilePoint& q : prof) {
      std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g,%.9g\n", q.X, q.x, q.z, q.w);
      csv += b;
    }
    write_file_atomic(opt.profile, csv);
  }
  if (opt.output == "-")
    std::cout << out << std::flush;
  else
    write_file_atomic(opt.output, out);
}

}  // namespace foldkit::cli

// series: a ParaView collection (.pvd) over surfaces or states, one time step
// per file at its GA. Thin adapter over lib/io/pvd_collection.hpp.
#include <filesystem>
#include <string>
#include <vector>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/pvd_collection.hpp"

namespace foldkit::cli {
namespace {
std::vector<std::string> g_inputs;
std::string g_output, g_field = "GA";
}  // namespace

ToolSpec spec() {
  return {"series", "ParaView time series (.pvd) of surfaces or states over GA",
          "Writes OUTPUT, a ParaView data collection (VTKFile type=\"Collection\") listing "
          "every FILE as one DataSet with timestep = its field --time-field (GA by default, in "
          "gestational weeks), in increasing time; file= is relative to OUTPUT's folder, as "
          "ParaView resolves it. The FILEs are only read, not rewritten: they must be VTK XML "
          ".vtu files (foldkit's .vtu already carry TimeValue = GA in their field data), each "
          "with the time field, and no two at the same time. Open OUTPUT in ParaView to play "
          "the series."};
}

void usage(App& app) {
  app.add_option("FILE", g_inputs, ".vtu surfaces or states, each with the time field")->required();
  add_output(app, "-o,--output", g_output, "collection file (.pvd)")->required();
  app.add_option("--time-field", g_field, "field data giving each file's time step")
      ->capture_default_str();
}

void run() {
  // /dev/null or a FIFO has no extension to check (docs/design.md section 2.4).
  std::error_code ec;
  const bool special =
      std::filesystem::exists(g_output, ec) && !std::filesystem::is_regular_file(g_output, ec);
  if (!special && (g_output.size() < 4 || g_output.compare(g_output.size() - 4, 4, ".pvd") != 0))
    throw UsageError("output '" + g_output +
                     "' should end in .pvd (ParaView picks its reader "
                     "by the extension)");
  std::vector<CollectionEntry> entries;
  for (const auto& f : g_inputs) {
    if (f.size() < 4 || f.compare(f.size() - 4, 4, ".vtu") != 0)
      throw Error("'" + f +
                  "': a ParaView collection lists VTK XML files; convert it to .vtu "
                  "with mesh-convert first");
    const Mesh m = read_mesh_as_stored(f);
    auto it = m.field_data.find(g_field);
    if (it == m.field_data.end() || it->second.values.size() != 1)
      throw Error("'" + f + "' has no scalar field '" + g_field + "' to use as its time");
    entries.push_back({it->second.values[0], path_from_collection(g_output, f)});
  }
  write_pvd(g_output, entries);
  info("wrote " + g_output + " (" + std::to_string(entries.size()) + " time steps)");
}

}  // namespace foldkit::cli

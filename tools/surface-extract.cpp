// surface-extract: the outer surface of a state, in mm, zoomed to the BLL of
// its GA (docs/design.md section 5). Thin adapter over lib/model/extract_surface.hpp.
#include <cstdio>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/format_number.hpp"
#include "io/mesh_io.hpp"
#include "io/state_io.hpp"
#include "model/extract_surface.hpp"
#include "model/state.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output, format, bll_model, hemisphere = "both", frame = "bll";
} opt;

std::string num(double v, const char* f = "%.6g") {
  return format_number(v, f);
}
}  // namespace

ToolSpec spec() {
  return {"surface-extract",
          "outer surface of a state, in mm, scaled to the BLL of its GA",
          "Takes the boundary triangles of the state's tet mesh (outward, vertices compacted) at "
          "the current positions and scales them isotropically by the zoom = BLL_model(GA) / "
          "(extent of the surface along the state's long axis), so the surface's BLL equals the "
          "BLL model at its GA. The BLL model is a post-processing choice: --bll-model picks "
          "it (so one grown state gives both the Wang and the Tallinen surface); without it, "
          "the model the grow run recorded in the state (param_bll_model), else wang.\n\n"
          "--hemisphere left|right (whole brains only) cuts the surface exactly at the state's "
          "midplane (left: +y for midplane axis y, the foldkit frame of the default brain; -x "
          "for axis x, RAS inputs; +z for axis z) and "
          "closes the cut with a flat cap in the plane, so the hemisphere is closed (GI, "
          "SPANGY, volume defined); the zoom stays that of the whole brain.\n\n"
          "Field data written: GA, t, zoom (mm per model unit), bll_mm, bll_model (0 wang, "
          "1 tallinen), area_mm2, volume_ml, long_axis_x/_y/_z, hemisphere (0 both, 1 left, "
          "2 right), cap_area_mm2, frame (0 bll, 1 subject), subject_scale and cog_x/_y/_z "
          "(mesh-prep's normalisation); point data state_vertex (-1 for cut vertices).\n\n"
          "--frame subject writes the positions in the input mesh's own coordinates and units "
          "(the inverse of mesh-prep's normalisation, input = cog + maxd x), so the GA-22 "
          "surface overlays the MRI it came from and later states show the model's growth in "
          "that frame; the fields (area_mm2, volume_ml, zoom) stay those of the mm surface. GIFTI "
          "outputs also carry AnatomicalStructurePrimary (Cortex, CortexLeft or CortexRight), "
          "AnatomicalStructureSecondary Pial and GeometricType Anatomical; write x.surf.gii for "
          "Connectome Workbench (geometry only).",
          {kStudy}};
}

void usage(App& app) {
  app.add_option("STATE", opt.input, "state .vtu (or .vtk) written by mesh-prep or grow; - = stdin")
      ->required();
  add_output(app, "-o,--output", opt.output,
             "surface file: .vtu .vtk .gii .stl .off by extension; - = stdout (vtu)")
      ->required();
  app.add_option("--mesh-format", opt.format,
                 "output format overriding the extension (vtu, vtk, ...)");
  // --format is the syntax of a result in every tool (docs/design.md section 2.1).
  deprecate(app.add_option("--format", opt.format), "--mesh-format");
  app.add_option("--bll-model", opt.bll_model,
                 "BLL model for the zoom: wang | tallinen (default: the state's, else wang)")
      ->check(IsMember({"wang", "tallinen"}));
  app.add_option("--hemisphere", opt.hemisphere,
                 "both | left | right (left/right: whole brains, cut at the midplane and capped)")
      ->check(IsMember({"both", "left", "right"}))
      ->capture_default_str();
  app.add_option("--frame", opt.frame,
                 "bll: mm, zoomed to the BLL model (for measures); subject: the input mesh's own "
                 "coordinates and units (overlays the MRI; no zoom)")
      ->check(IsMember({"bll", "subject"}))
      ->capture_default_str();
}

void run() {
  ExtractOptions eo;
  if (!opt.bll_model.empty()) eo.bll_model = parse_bll_model(opt.bll_model);
  eo.hemisphere = parse_hemisphere(opt.hemisphere);
  eo.frame = parse_frame(opt.frame);
  const State s = read_state(opt.input);
  Mesh m = with_context(opt.input, [&] { return extract_surface(s, eo); });
  // For GIFTI (docs/design.md section 3.2): the model's outer boundary is the
  // pial surface; the primary structure follows from the hemisphere field.
  m.metadata["AnatomicalStructureSecondary"] = "Pial";
  m.metadata["GeometricType"] = "Anatomical";
  write_mesh(m, opt.output, opt.format);  // names the file in its errors
  info("GA " + num(s.ga, "%.4f") + ": " + std::to_string(m.num_cells()) + " triangles, zoom " +
       num(m.field("zoom")) + " mm/unit (" + to_string(effective_bll_model(s, eo)) + " BLL " +
       num(m.field("bll_mm")) + " mm), area " + num(m.field("area_mm2")) + " mm^2, volume " +
       num(m.field("volume_ml")) + " ml" +
       (eo.hemisphere == Hemisphere::Both ? std::string()
                                          : ", " + opt.hemisphere + " hemisphere, cap " +
                                                num(m.field("cap_area_mm2")) + " mm^2"));
}

}  // namespace foldkit::cli

// The outer surface of a state in millimetres (docs/design.md section 5,
// surface-extract).
//
// Boundary faces of the tet mesh (outward), vertices compacted, at the current
// positions times the zoom, where
//   zoom (mm per model unit) = BLL_model(GA) / extent of the whole current
//   surface along the state's long axis (model units),
// so the written surface's extent along the long axis equals the BLL model at
// its GA to rounding. The zoom is a post-processing choice: the BLL model is
// the one asked for, else the state's param_bll_model when grow has set the
// parameters, else Wang. Positions are not re-centred (model origin = the
// reference centroid), so surfaces of one run stay aligned.
//
// Hemispheres (whole brains only, hemispheres = 2): the surface is cut
// exactly at the midplane x[midplane_axis] = midplane_offset. Which side is
// left follows the frame the axis implies: midplane axis y (the default
// brain, foldkit frame +x anterior, +y left, +z up): left = above the offset;
// axis x (RAS inputs: dHCP, FreeSurfer; +x right): left = below; axis z has
// no anatomical meaning: left = above (see left_side_sign). Triangles crossing
// the plane are clipped at it (new vertices on the cut edges, shared by both
// neighbours), and every cut loop is closed by a flat cap in the plane
// (constrained Delaunay triangulation of the loops, holes respected), so the
// hemisphere is a closed surface: enclosed volume, GI and SPANGY are defined.
// The cap is the medial wall; its area is reported (cap_area_mm2) and counts
// in area_mm2. The zoom is that of the whole brain, so both hemispheres share
// one scale (bll_mm is the whole brain's model BLL).
#pragma once
#include <optional>
#include <string>

#include "mesh/mesh.hpp"
#include "model/growth_schedule.hpp"
#include "model/state.hpp"

namespace foldkit {

enum class Hemisphere { Both, Left, Right };
Hemisphere parse_hemisphere(const std::string& name);  // "both" | "left" | "right"
std::string to_string(Hemisphere h);

// Where the written positions live.
//   Bll      model positions times the zoom: mm, the surface's BLL equals the
//            BLL model at its GA (the measures' frame: GI, SPANGY, volume)
//   Subject  the inverse of mesh-prep's normalisation, cog + maxd x: the
//            input mesh's own coordinates and units, so the reference state
//            overlays the MRI it came from exactly, and a grown state shows
//            the model's growth in that frame (no zoom to a BLL model)
enum class Frame { Bll, Subject };
Frame parse_frame(const std::string& name);  // "bll" | "subject"

struct ExtractOptions {
  std::optional<BllModel> bll_model;  // empty: the state's, else Wang
  Hemisphere hemisphere = Hemisphere::Both;
  Frame frame = Frame::Bll;
};

// +1 when the left hemisphere is x[axis] > offset, -1 when below (axis 0, 1, 2).
double left_side_sign(int midplane_axis);

// The BLL model extract_surface uses for `s` under `opt`.
BllModel effective_bll_model(const State& s, const ExtractOptions& opt);

// Returns a triangle Mesh:
//   points   #V x 3 positions, mm (compacted: only surface vertices); with
//            Frame::Subject in the input's units and coordinates instead
//            (the fields below stay those of the mm surface)
//   cells    #F x 3 outward triangles
//   field    GA, t, zoom (mm per model unit), bll_mm (the model's BLL at GA),
//            bll_model (0 Wang, 1 Tallinen), area_mm2, volume_ml,
//            long_axis_x/_y/_z (unit), hemisphere (0 both, 1 left, 2 right),
//            cap_area_mm2 (0 for the whole brain), frame (0 bll, 1 subject),
//            subject_scale (maxd: input units per model unit), cog_x/_y/_z
//   point    state_vertex: index of each vertex in the state (-1 for vertices
//            created on the cut), Int32
// Throws Error when the state has no boundary, the surface has zero extent
// along the long axis, a hemisphere is asked of a half brain, the cut leaves
// nothing on the asked side, or the cut loops cannot be capped.
Mesh extract_surface(const State& s, const ExtractOptions& opt = {});

}  // namespace foldkit

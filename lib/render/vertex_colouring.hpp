// Per-vertex colours of a surface from one point array (render --color-by):
// the choice of colour map and of its range, then the colours.
#pragma once
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "render/colormap.hpp"

namespace foldkit {

// The point array `name` (1 component) of `mesh`, for colouring. Throws
// Error "<source>: '<name>' is a cell array; --color-by draws point arrays
// only" when only a cell array has that name, and the point_array error
// (prefixed by "<source>: ") when it is missing or has several components.
const DataArray& colour_array(const Mesh& mesh, const std::string& name, const std::string& source);

// The map "auto" picks: categorical when looks_categorical(values), else
// diverging when the values have both signs (some < 0 and some > 0), else
// sequential.
ColorMapKind auto_colormap(const std::vector<double>& values);

struct VertexColouring {
  ColorMapKind kind = ColorMapKind::Diverging;
  double lo = 0, hi = 1;     // range of the map (unused by categorical)
  std::vector<Rgb> colours;  // one per value, sRGB
  bool nearest = false;      // draw labels without blending (categorical)
};

// Colours `values` with the map `colormap` ("auto" or a parse_colormap
// name). range: empty, or {MIN, MAX} used as given. Without a range:
// diverging takes [-c, c] with c = symmetric_clip_range(values,
// clip_quantile); sequential takes [min, max] of the values (max = min + 1
// when they are all equal; values must not be empty); categorical keeps
// lo = 0, hi = 1.
VertexColouring colour_vertices(const std::vector<double>& values, const std::string& colormap,
                                const std::vector<double>& range, double clip_quantile);

}  // namespace foldkit

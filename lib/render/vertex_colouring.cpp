#include "render/vertex_colouring.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace foldkit {

const DataArray& colour_array(const Mesh& m, const std::string& name, const std::string& source) {
  if (!m.point_data.count(name) && m.cell_data.count(name))
    throw Error(source + ": '" + name + "' is a cell array; --color-by draws point arrays only");
  return with_context(source, [&]() -> const DataArray& { return m.point_array(name, 1); });
}

ColorMapKind auto_colormap(const std::vector<double>& values) {
  bool negative = false, positive = false;
  for (double v : values) negative |= v<0, positive |= v> 0;
  return looks_categorical(values) ? ColorMapKind::Categorical
         : (negative && positive)  ? ColorMapKind::Diverging
                                   : ColorMapKind::Sequential;
}

VertexColouring colour_vertices(const std::vector<double>& values, const std::string& colormap,
                                const std::vector<double>& range, double clip_quantile) {
  VertexColouring c;
  c.kind = colormap == "auto" ? auto_colormap(values) : parse_colormap(colormap);
  if (range.size() == 2) {
    c.lo = range[0], c.hi = range[1];
  } else if (c.kind == ColorMapKind::Diverging) {
    c.hi = symmetric_clip_range(values, clip_quantile), c.lo = -c.hi;
  } else if (c.kind == ColorMapKind::Sequential) {
    c.lo = *std::min_element(values.begin(), values.end());
    c.hi = *std::max_element(values.begin(), values.end());
    if (!(c.lo < c.hi)) c.hi = c.lo + 1;
  }
  c.colours.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    c.colours[i] = c.kind == ColorMapKind::Categorical ? categorical_color(values[i])
                   : c.kind == ColorMapKind::Diverging ? diverging_color(values[i], c.lo, c.hi)
                                                       : sequential_color(values[i], c.lo, c.hi);
  c.nearest = c.kind == ColorMapKind::Categorical;
  return c;
}

}  // namespace foldkit

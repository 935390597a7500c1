#include "io/state_io.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace foldkit {

namespace {
DataArray from_points(const Points& p) {
  DataArray a;
  a.components = 3;
  a.values.assign(p.data(), p.data() + p.size());
  return a;
}
DataArray from_vector(const Eigen::VectorXd& v) {
  DataArray a;
  a.values.assign(v.data(), v.data() + v.size());
  return a;
}
Points to_points(const DataArray& a) {
  Points p(static_cast<Eigen::Index>(a.tuples()), 3);
  std::copy(a.values.begin(), a.values.end(), p.data());
  return p;
}
Eigen::VectorXd to_vector(const DataArray& a) {
  return Eigen::Map<const Eigen::VectorXd>(a.values.data(),
                                           static_cast<Eigen::Index>(a.values.size()));
}
}  // namespace

Mesh state_to_mesh(const State& s) {
  Mesh m;
  m.points = s.x;
  m.cells = s.tets;
  m.point_data["reference_position"] = from_points(s.X);
  m.point_data["velocity"] = from_points(s.v);
  m.point_data["distance_to_surface"] = from_vector(s.y);
  if (s.contact_anchor.rows() > 0) m.point_data["contact_anchor"] = from_points(s.contact_anchor);
  if (s.velocity_mask.rows() > 0) m.point_data["velocity_mask"] = from_points(s.velocity_mask);
  m.cell_data["tet_normal"] = from_points(s.tet_normal);
  m.cell_data["growth_mask"] = from_vector(s.growth_mask);
  m.set_field("t", s.t);
  m.set_field("GA", s.ga);
  m.set_field("step", static_cast<double>(s.step));
  m.set_field("mesh_spacing", s.mesh_spacing);
  m.set_field("cog_x", s.cog.x());
  m.set_field("cog_y", s.cog.y());
  m.set_field("cog_z", s.cog.z());
  m.set_field("maxd", s.maxd);
  m.set_field("long_axis_x", s.long_axis.x());
  m.set_field("long_axis_y", s.long_axis.y());
  m.set_field("long_axis_z", s.long_axis.z());
  m.set_field("hemispheres", s.hemispheres);
  m.set_field("midplane_axis", s.midplane_axis);
  m.set_field("midplane_offset", s.midplane_offset);
  m.set_field("params_set", s.params_set ? 1.0 : 0.0);
  if (s.params_set) {
    const ModelParams& p = s.params;
    m.set_field("param_thickness_initial", p.thickness_initial);
    m.set_field("param_thickening", p.thickening);
    m.set_field("param_alpha", p.alpha);
    m.set_field("param_mu_grey", p.mu_grey);
    m.set_field("param_mu_white", p.mu_white);
    m.set_field("param_bulk", p.bulk);
    m.set_field("param_density", p.density);
    m.set_field("param_damping", p.damping);
    m.set_field("param_dt_scale", p.dt_scale);
    m.set_field("param_contact", p.contact ? 1.0 : 0.0);
    m.set_field("param_contact_stiffness", p.contact_stiffness);
    m.set_field("param_contact_distance", p.contact_distance);
    m.set_field("param_bll_model", p.bll_model == BllModel::Wang ? 0.0 : 1.0);
  }
  return m;
}

State state_from_mesh(const Mesh& m) {
  if (!m.is_tet()) throw Error("not a state: cells are not tetrahedra");
  State s;
  s.x = m.points;
  s.tets = m.cells;
  s.X = to_points(m.point_array("reference_position", 3));
  s.v = to_points(m.point_array("velocity", 3));
  s.y = to_vector(m.point_array("distance_to_surface", 1));
  if (m.point_data.count("contact_anchor"))
    s.contact_anchor = to_points(m.point_array("contact_anchor", 3));
  if (m.point_data.count("velocity_mask")) {
    s.velocity_mask = to_points(m.point_array("velocity_mask", 3));
    for (Eigen::Index i = 0; i < s.velocity_mask.size(); ++i)
      if (!(s.velocity_mask.data()[i] >= 0.0 && s.velocity_mask.data()[i] <= 1.0))
        throw Error("point data 'velocity_mask' has a value outside [0, 1] at node " +
                    std::to_string(i / 3));
  }
  s.tet_normal = to_points(m.cell_array("tet_normal", 3));
  s.growth_mask = to_vector(m.cell_array("growth_mask", 1));
  s.t = m.field("t");
  s.ga = m.field("GA");
  s.step = std::llround(m.field("step"));
  s.mesh_spacing = m.field("mesh_spacing");
  if (!(s.mesh_spacing > 0)) throw Error("field data 'mesh_spacing' must be positive");
  s.cog = {m.field("cog_x"), m.field("cog_y"), m.field("cog_z")};
  s.maxd = m.field("maxd");
  s.long_axis = {m.field("long_axis_x"), m.field("long_axis_y"), m.field("long_axis_z")};
  if (std::fabs(s.long_axis.norm() - 1.0) > 1e-6)
    throw Error("field data 'long_axis_*' is not a unit vector");
  s.hemispheres = static_cast<int>(std::lround(m.field("hemispheres")));
  if (s.hemispheres != 1 && s.hemispheres != 2)
    throw Error("field data 'hemispheres' must be 1 or 2");
  s.midplane_axis = static_cast<int>(std::lround(m.field("midplane_axis")));
  if (s.midplane_axis < 0 || s.midplane_axis > 2)
    throw Error("field data 'midplane_axis' must be 0, 1 or 2");
  s.midplane_offset = m.field("midplane_offset");
  s.params_set = m.field_or("params_set", 0.0) != 0.0;
  if (s.params_set) {
    ModelParams& p = s.params;
    p.thickness_initial = m.field("param_thickness_initial");
    p.thickening = m.field("param_thickening");
    p.alpha = m.field("param_alpha");
    p.mu_grey = m.field("param_mu_grey");
    p.mu_white = m.field("param_mu_white");
    p.bulk = m.field("param_bulk");
    p.density = m.field("param_density");
    p.damping = m.field("param_damping");
    p.dt_scale = m.field("param_dt_scale");
    p.contact = m.field("param_contact") != 0.0;
    // Absent in states written before the option existed: the documented default (docs/design.md
    // section 4).
    p.contact_stiffness = m.field_or("param_contact_stiffness", 10.0);
    p.contact_distance = m.field_or("param_contact_distance", 0.0);
    if (!(p.contact_distance >= 0.0) || !std::isfinite(p.contact_distance))
      throw Error("field data 'param_contact_distance' must be >= 0 and finite");
    p.bll_model = m.field("param_bll_model") == 0.0 ? BllModel::Wang : BllModel::Tallinen;
  }
  return s;
}

Mesh read_state_mesh(const std::string& path) {
  // read_mesh_as_stored names the file in its own errors; validate needs the
  // frame here (one frame per layer, docs/design.md section 2.3).
  Mesh m = read_mesh_as_stored(path);
  with_context("reading " + (path == "-" ? std::string("stdin") : path), [&] { validate(m); });
  return m;
}

State read_state(const std::string& path) {
  const Mesh m = read_state_mesh(path);
  return with_context("reading " + (path == "-" ? std::string("stdin") : path),
                      [&] { return state_from_mesh(m); });
}

void write_state(const State& s, const std::string& path) {
  write_mesh(state_to_mesh(s), path);  // names the file in its errors
}

}  // namespace foldkit

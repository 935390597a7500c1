#include "model/grow_report.hpp"

#include "model/growth_schedule.hpp"

namespace foldkit {

double ns_per_tet_step(double wall_s, long long steps, Eigen::Index tets) {
  const double tet_steps = static_cast<double>(steps) * static_cast<double>(tets);
  return tet_steps > 0 ? 1e9 * wall_s / tet_steps : 0.0;
}

nlohmann::ordered_json grow_report(const GrowSegment& g) {
  nlohmann::ordered_json j;
  const long long steps = g.step_to - g.step_from;
  j["input"] = g.input;
  j["output"] = g.output;
  j["GA_from"] = g.ga_from;
  j["GA_to"] = g.ga_to;
  j["step_from"] = g.step_from;
  j["step_to"] = g.step_to;
  j["steps"] = steps;
  j["dt"] = g.dt;
  j["mesh_spacing"] = g.mesh_spacing;
  j["contact_distance"] = g.contact_distance;
  j["tets"] = g.tets;
  j["nodes"] = g.nodes;
  j["wall_s"] = g.wall_s;
  j["ns_per_tet_step"] = ns_per_tet_step(g.wall_s, steps, g.tets);
  j["inverted_tets"] = g.inverted_tets;
  j["min_altitude_over_a"] = g.stability.min_altitude_over_a;
  j["min_nodal_length_over_a"] = g.stability.min_nodal_length_over_a;
  j["dt_scale_estimate"] = g.stability.estimate;
  j["dt_scale_bound"] = g.stability.bound;
  const SubstepStats& u = g.substeps;
  j["substepped_steps"] = u.substepped_steps;
  j["substeps"] = u.substeps;
  j["substep_level_max"] = u.deepest_level;
  auto ga = [&](long long n) -> nlohmann::ordered_json {
    if (n < 0) return nullptr;
    const double t = static_cast<double>(n) * g.dt;
    return t >= 0.0 && t <= t_of_ga(kGaMax) ? nlohmann::ordered_json(ga_of_t(t)) : nullptr;
  };
  j["substep_GA_first"] = ga(u.first_step);
  j["substep_GA_last"] = ga(u.last_step);
  j["substep_deformed_level_max"] = u.deepest_deformed_level;
  j["deformed_bound_ratio_min"] = u.min_bound_ratio;
  j["max_base_step_displacement_over_a"] =
      g.mesh_spacing > 0 ? u.max_base_displacement / g.mesh_spacing : 0.0;
  j["contact_rebuilds"] = g.contact.rebuilds;
  j["contact_updates"] = g.contact.updates;
  j["contact_reanchored_nodes"] = g.contact.reanchored_nodes;
  j["contact_wall_s"] = g.contact.wall_s;
  j["contact_share"] = g.wall_s > 0 ? g.contact.wall_s / g.wall_s : 0.0;
  return j;
}

}  // namespace foldkit

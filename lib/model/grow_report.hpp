// grow --report: the JSON summary of one integration segment
// (docs/design.md section 4).
#pragma once
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "model/simulation.hpp"
#include "model/stability_check.hpp"

namespace foldkit {

struct GrowSegment {
  std::string input, output;             // state file names
  double ga_from = 0, ga_to = 0;         // gestational age, weeks
  long long step_from = 0, step_to = 0;  // global step numbers (t_n = n dt)
  double dt = 0;                         // time step, model units
  double mesh_spacing = 0;               // a, model units
  Eigen::Index tets = 0, nodes = 0;
  double wall_s = 0;                  // wall time of the time loop, s
  long inverted_tets = 0;             // in the output state
  StabilityReport stability;          // its numbers (not its messages) are reported
  SubstepStats substeps;              // docs/design.md section 4.8
  double contact_distance = 0;        // hc, model units (0 without contact)
  Simulation::ContactCounts contact;  // proximity-list work of the segment
};

// Keys in this order: input, output, GA_from, GA_to, step_from, step_to,
// steps (step_to - step_from), dt, mesh_spacing, contact_distance, tets, nodes, wall_s,
// ns_per_tet_step (1e9 wall_s / (steps tets), 0 for no steps),
// inverted_tets, min_altitude_over_a, min_nodal_length_over_a,
// dt_scale_estimate, dt_scale_bound, substepped_steps, substeps,
// substep_level_max, substep_GA_first and substep_GA_last (GA of the first
// and last sub-stepped base step, null when none), substep_deformed_level_max,
// deformed_bound_ratio_min (substep.hpp), max_base_step_displacement_over_a,
// contact_rebuilds, contact_updates, contact_reanchored_nodes (the segment's
// full proximity-list rebuilds, the first at its start included, partial
// updates and re-anchored nodes: Contact::update), contact_wall_s (wall
// seconds of the segment's contact work in the time loop) and
// contact_share (contact_wall_s / wall_s, 0 without loop time).
nlohmann::ordered_json grow_report(const GrowSegment& g);

// 1e9 wall_s / (steps tets), 0 when there is no tet-step (grow's summary line too).
double ns_per_tet_step(double wall_s, long long steps, Eigen::Index tets);

}  // namespace foldkit

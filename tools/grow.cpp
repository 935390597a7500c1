// grow: one integration segment of the growth model, state at GA a -> state
// at GA b (docs/design.md section 4). Thin adapter over lib/model/simulation.hpp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/state_io.hpp"
#include "mesh/boundary.hpp"
#include "model/contact.hpp"
#include "model/growth_schedule.hpp"
#include "model/simulation.hpp"
#include "model/state.hpp"
#include "model/tet_stability.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output, log, report;
  double to_ga = 0;
  int log_every = 100;
  bool override_params = false;
  // Option values in the units users type (mm for thicknesses).
  double thickness_mm = 2.48, thickening_mm = 0.3;
  ModelParams given;  // bound to the options (model units)
  bool no_contact = false;
  std::string bll = "wang";
  CLI::Option *o_thick = nullptr, *o_thicken = nullptr, *o_alpha = nullptr, *o_mug = nullptr,
              *o_muw = nullptr, *o_bulk = nullptr, *o_rho = nullptr, *o_damp = nullptr,
              *o_dts = nullptr, *o_noc = nullptr, *o_bll = nullptr, *o_kc = nullptr;
} opt;

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

// Applies explicitly given options to p. On a state whose parameters are
// already set, a differing value is an error unless --override-params.
void apply_params(State& s) {
  ModelParams want = s.params_set ? s.params : opt.given;
  struct Item {
    CLI::Option* o;
    const char* name;
    double* field;
    double value;
    double shown_scale;  // stored value * scale = value in option units
    const char* unit;
  };
  const Item items[] = {
      {opt.o_thick, "--thickness-mm", &want.thickness_initial, mm_to_model(opt.thickness_mm),
       kMmPerModelUnit, " mm"},
      {opt.o_thicken, "--thickening-mm", &want.thickening, mm_to_model(opt.thickening_mm),
       kMmPerModelUnit, " mm"},
      {opt.o_alpha, "--alpha", &want.alpha, opt.given.alpha, 1, ""},
      {opt.o_mug, "--mu-grey", &want.mu_grey, opt.given.mu_grey, 1, ""},
      {opt.o_muw, "--mu-white", &want.mu_white, opt.given.mu_white, 1, ""},
      {opt.o_bulk, "--bulk", &want.bulk, opt.given.bulk, 1, ""},
      {opt.o_rho, "--density", &want.density, opt.given.density, 1, ""},
      {opt.o_damp, "--damping", &want.damping, opt.given.damping, 1, ""},
      {opt.o_dts, "--dt-scale", &want.dt_scale, opt.given.dt_scale, 1, ""},
      {opt.o_kc, "--contact-stiffness", &want.contact_stiffness, opt.given.contact_stiffness, 1,
       ""},
  };
  std::vector<std::string> changed;
  for (const Item& it : items) {
    if (!s.params_set) {
      *it.field = it.value;  // defaults or the given value
      continue;
    }
    if (it.o->count() == 0 || *it.field == it.value) continue;
    changed.push_back(std::string(it.name) + " " + num(it.value * it.shown_scale) + it.unit +
                      " (state: " + num(*it.field * it.shown_scale) + it.unit + ")");
    *it.field = it.value;
  }
  const bool contact = !opt.no_contact;
  const BllModel bll = parse_bll_model(opt.bll);
  if (!s.params_set) {
    want.contact = contact;
    want.bll_model = bll;
  } else {
    if (opt.o_noc->count() && want.contact != contact) {
      changed.push_back("--no-contact (state: contact on)");
      want.contact = contact;
    }
    if (opt.o_bll->count() && want.bll_model != bll) {
      changed.push_back("--bll-model " + opt.bll + " (state: " + to_string(want.bll_model) + ")");
      want.bll_model = bll;
    }
  }
  if (!changed.empty()) {
    std::string list;
    for (const auto& c : changed) list += (list.empty() ? "" : "; ") + c;
    if (!opt.override_params)
      throw Error("parameters differ from those stored in '" + opt.input +
                  "' (set by its first grow segment): " + list +
                  "; pass --override-params to change them mid-run");
    warn("overriding stored parameters: " + list);
  }
  for (double v : {want.thickness_initial, want.alpha, want.mu_grey, want.mu_white, want.bulk,
                   want.density, want.dt_scale, want.contact_stiffness})
    if (!(v > 0) || !std::isfinite(v))
      throw UsageError("model parameters must be positive and finite");
  if (!(want.thickening >= 0) || !(want.damping >= 0))
    throw UsageError("--thickening-mm and --damping must be >= 0");
  s.params = want;
  s.params_set = true;
}

// Below this initial cortical thickness in mesh spacings (Hi / a) the cortex
// is not resolved: the study's run at Hi / a = 0.38 did not fold
// (results/stability/grow.md). Tallinen's own meshes use Hi / a = 0.76.
constexpr double kMinThicknessOverSpacing = 0.5;
// Contact penalty kc / K: its stiffness kc K a^2 / hc on a surface node of
// mass ~ rho a^3 oscillates at omega dt ~ dt_scale sqrt(kc) / 10, so large
// kc dt_scale^2 blows up once folds touch (measured limits: 450 at kc 100,
// 740 at kc 1000; kc 10 at dt-scale 1 is far inside); below kc 1 folds
// interpenetrate (results/stability/grow.md).
constexpr double kMaxContactStiffnessDt2 = 300.0;
constexpr double kMinContactStiffness = 1.0;

// Checks before the time loop (results/stability/grow.md): refuses a
// dt-scale beyond the bound set by the mesh's thinnest tet and node (every measured
// run there blew up); warns (first segment only) above the estimated stable
// dt-scale, for an unresolved cortex, for a contact stiffness outside its
// useful range, and for contact already active in the reference state.
struct StabilityReport {
  double min_altitude_over_a = 0, min_nodal_length_over_a = 0, estimate = 0, bound = 0;
};

StabilityReport check_stability(const State& s, bool first) {
  const ModelParams& p = s.params;
  const double a = s.mesh_spacing;
  const TetStability st = with_context(opt.input, [&] { return tet_stability(s.X, s.tets); });
  if (st.nonpositive > 0)
    throw Error(opt.input + ": " + std::to_string(st.nonpositive) +
                " tets have non-positive reference volume (tet " + std::to_string(st.worst_tet) +
                "); the state is not a valid reference mesh");
  const double cfl = cfl_dt_scale(st.min_nodal_length, a, p);
  const DtScaleBounds bound = dt_scale_bounds(st, a, p);
  char line[1024];
  std::snprintf(line, sizeof line,
                "mesh: thinnest tet %ld (altitude %.3g a), thinnest node %ld (nodal CFL length "
                "%.3g a, CFL dt-scale %.3g): stable dt-scale estimated at %.3g, refused above %.3g",
                static_cast<long>(st.worst_tet), st.min_altitude / a,
                static_cast<long>(st.worst_node), st.min_nodal_length / a, cfl, bound.estimate,
                bound.refuse);
  info(line);
  const StabilityReport rep{st.min_altitude / a, st.min_nodal_length / a, bound.estimate,
                            bound.refuse};
  if (p.dt_scale > bound.refuse) {
    std::snprintf(line, sizeof line,
                  "%s: --dt-scale %.4g is beyond the stability bound of this mesh, %.3g, set "
                  "by its thinnest tet %ld (altitude %.3g a) and node %ld (nodal CFL length "
                  "%.3g a): every measured run beyond the bound blew up (estimated stable: "
                  "%.3g); use a smaller --dt-scale, or remesh (mesh-prep removes slivers unless "
                  "--no-optimise)",
                  opt.input.c_str(), p.dt_scale, bound.refuse, static_cast<long>(st.worst_tet),
                  st.min_altitude / a, static_cast<long>(st.worst_node), st.min_nodal_length / a,
                  bound.estimate);
    throw Error(line);
  }
  if (!first) return rep;
  if (p.dt_scale > bound.estimate) {
    std::snprintf(line, sizeof line,
                  "--dt-scale %.4g is above the stable dt-scale estimated for this mesh (%.3g; "
                  "thinnest tet %ld, altitude %.3g a; thinnest node %ld, nodal CFL length %.3g "
                  "a); the run may blow up",
                  p.dt_scale, bound.estimate, static_cast<long>(st.worst_tet), st.min_altitude / a,
                  static_cast<long>(st.worst_node), st.min_nodal_length / a);
    warn(line);
  }
  const double ratio = p.thickness_initial / a;
  if (ratio < kMinThicknessOverSpacing) {
    std::snprintf(line, sizeof line,
                  "initial cortical thickness %.3g mm is %.2f mesh spacings (a = %.3g mm): "
                  "below %.1f the cortex is not resolved and may not fold; use a finer mesh "
                  "(mesh-prep --surface-spacing-mm %.2g or less)",
                  p.thickness_initial * kMmPerModelUnit, ratio, a * kMmPerModelUnit,
                  kMinThicknessOverSpacing,
                  p.thickness_initial * kMmPerModelUnit / kMinThicknessOverSpacing);
    warn(line);
  }
  if (p.contact && p.contact_stiffness * p.dt_scale * p.dt_scale > kMaxContactStiffnessDt2)
    warn("--contact-stiffness " + num(p.contact_stiffness) + " with --dt-scale " + num(p.dt_scale) +
         ": kc dt_scale^2 is above " + num(kMaxContactStiffnessDt2) +
         ", where the contact penalty's oscillation outruns the time step once folds touch "
         "(measured blow-ups above 450); the useful range is kc 10 to 100 at dt-scale 1");
  if (p.contact && p.contact_stiffness < kMinContactStiffness)
    warn("--contact-stiffness " + num(p.contact_stiffness) + " is below " +
         num(kMinContactStiffness) +
         ": too soft to stop folds from interpenetrating (measured: 50 intersecting triangle "
         "pairs at 40 GW with kc 0.1, none with 10)");
  if (p.contact) {
    // Surfaces closer than hc in the stress-free reference are pushed apart
    // at once by the full penalty: on small surface nodes that is a blow-up
    // at step 1 (brain_simp_red.mesh).
    Contact c(boundary_faces(s.tets), s.x.rows(), a, p.bulk, s.hemispheres, s.midplane_axis,
              s.midplane_offset, s.X, p.contact_stiffness);
    c.rebuild(s.x);
    const std::size_t n = c.active_pairs(s.x);
    if (n > 0)
      warn("contact is active in the initial state: " + std::to_string(n) +
           " surface node-triangle pairs are closer than hc = 0.2 a (" + num(c.hc()) +
           "), so the penalty pushes them apart from step 1 (a blow-up when the nodes are "
           "small); remesh with a spacing below the narrowest gap, or --no-contact");
  }
  return rep;
}

}  // namespace

ToolSpec spec() {
  return {
      "grow",
      "integrate the brain growth model from the state's GA to --to-ga",
      "Reads a state .vtu (from mesh-prep or an earlier grow) and writes the state at "
      "--to-ga. Model units are dimensionless (docs/design.md section 4); thicknesses are given in "
      "mm "
      "and converted with 59 mm per model unit (the BLL at 22 GW). Model parameters are set "
      "by the first segment and stored in the state; later segments must agree (or pass "
      "--override-params). Time runs on a global grid t_n = n dt, the output holds the step "
      "closest to t(--to-ga) and GA = --to-ga, so segments chain to exactly the bytes of one "
      "continuous run. Damping follows Tallinen's code: force gamma Vn0 v per node (rate "
      "gamma/density per unit t). Numerical failure (non-finite or runaway velocities, more "
      "than 1% inverted tets) stops with exit 1 and writes nothing. Before the loop the mesh is "
      "checked (results/stability/grow.md): a --dt-scale beyond which every measured run blew "
      "up, given the mesh's thinnest tet and node, is refused (exit 1, naming them); on the first "
      "segment grow warns for a dt-scale above the stable one estimated from the thinnest "
      "tet and node, for an initial thickness below 0.5 mesh spacings, for contact already "
      "active at the start, and for a contact stiffness below 1 or times dt-scale^2 above 300.",
      {kTallinen2016, kStudy}};
}

void usage(CLI::App& app) {
  app.add_option("STATE", opt.input, "input state .vtu ('-' = stdin)")->required();
  app.add_option("--to-ga", opt.to_ga, "target gestational age, weeks, in [22, 44]")
      ->required()
      ->check(CLI::Range(kGaMin, kGaMax));
  add_output(app, "-o,--output", opt.output, "output state .vtu ('-' = stdout)")->required();
  const ModelParams d;
  opt.given = d;
  opt.o_thick = app.add_option("--thickness-mm", opt.thickness_mm,
                               "initial cortical thickness Hi, mm (first segment)")
                    ->capture_default_str();
  opt.o_thicken =
      app.add_option("--thickening-mm", opt.thickening_mm,
                     "cortical thickening beta, mm per unit model time: H = Hi + beta t")
          ->capture_default_str();
  opt.o_alpha = app.add_option("--alpha", opt.given.alpha,
                               "tangential growth rate: g = 1 + alpha t gm (dimensionless)")
                    ->capture_default_str();
  opt.o_mug =
      app.add_option("--mu-grey", opt.given.mu_grey, "grey matter shear modulus, model units")
          ->capture_default_str();
  opt.o_muw =
      app.add_option("--mu-white", opt.given.mu_white, "white matter shear modulus, model units")
          ->capture_default_str();
  opt.o_bulk = app.add_option("--bulk", opt.given.bulk, "bulk modulus K, model units")
                   ->capture_default_str();
  opt.o_rho = app.add_option("--density", opt.given.density, "mass density rho, model units")
                  ->capture_default_str();
  opt.o_damp = app.add_option("--damping", opt.given.damping,
                              "damping gamma: nodal force gamma Vn0 v, model units")
                   ->capture_default_str();
  opt.o_dts = app.add_option("--dt-scale", opt.given.dt_scale,
                             "time step factor: dt = 0.05 dt_scale sqrt(rho a^2 / K)")
                  ->capture_default_str();
  opt.o_kc = app.add_option("--contact-stiffness", opt.given.contact_stiffness,
                            "contact penalty stiffness kc / K (force kc a^2 (hc - d) / hc)")
                 ->capture_default_str();
  opt.o_noc = app.add_flag("--no-contact", opt.no_contact,
                           "disable self-contact and the midplane constraint");
  opt.o_bll =
      app.add_option("--bll-model", opt.bll, "BLL model for the output zoom: wang or tallinen")
          ->check(CLI::IsMember({"wang", "tallinen"}))
          ->capture_default_str();
  app.add_flag("--override-params", opt.override_params,
               "allow options that differ from the parameters stored in the state");
  add_output(app, "--log", opt.log,
             "CSV of step, t, GA, kinetic and elastic energy, max displacement, inverted "
             "tets, contact pairs (written as the run goes)");
  add_output(app, "--report", opt.report,
             "JSON summary of the segment: GA and steps from/to, dt, tets, nodes, wall "
             "seconds, ns per tet-step, inverted tets, thinnest tet and node (over a), "
             "estimated stable dt-scale and refusal bound (written after the state)");
  app.add_option("--log-every", opt.log_every, "log every N global steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

void run() {
  State s = read_state(opt.input);
  const bool first = !s.params_set;
  apply_params(s);
  if (opt.to_ga < s.ga)
    throw Error("--to-ga " + num(opt.to_ga) + " is earlier than the state's GA " + num(s.ga) +
                " (" + opt.input + ")");
  const double dt = time_step(s.params, s.mesh_spacing);
  const StabilityReport stability = check_stability(s, first);
  long long n0 = s.step;
  if (static_cast<double>(n0) * dt != s.t) {
    const long long n = step_of_time(s.t, dt);
    if (!first || s.t != 0.0)
      warn("state step " + std::to_string(n0) +
           " is not on this time step's grid; continuing "
           "from step " +
           std::to_string(n) + " (t = " + num(s.t) + ")");
    n0 = n;
  }
  const long long n1 = std::max(n0, step_of_time(t_of_ga(opt.to_ga), dt));

  const double ga_from = s.ga;
  Simulation sim(s, n0);
  std::ofstream log;
  if (!opt.log.empty()) {
    log.open(opt.log);
    if (!log) throw Error("cannot open log file '" + opt.log + "'");
    log << "step,t,GA,kinetic_energy,elastic_energy,max_displacement,inverted_tets,contact_pairs\n";
  }
  const long long total = n1 - n0;
  info("GA " + num(s.ga) + " -> " + num(opt.to_ga) + ": steps " + std::to_string(n0) + " -> " +
       std::to_string(n1) + ", dt " + num(dt) + ", " + std::to_string(sim.num_tets()) + " tets, " +
       std::to_string(sim.num_points()) + " nodes" + (first ? " (parameters set)" : ""));
  Progress bar("grow", static_cast<double>(total), quiet());
  const auto start = std::chrono::steady_clock::now();
  StepLog row;
  char line[512];
  for (long long n = n0; n < n1; ++n) {
    const bool want_log = log.is_open() && n % opt.log_every == 0;
    sim.advance(want_log ? &row : nullptr);
    if (want_log) {
      std::snprintf(line, sizeof line, "%lld,%.17g,%.10g,%.10g,%.10g,%.10g,%ld,%zu\n", row.step,
                    row.t, row.ga, row.kinetic, row.elastic, row.max_displacement, row.inverted,
                    row.contact_pairs);
      log << line << std::flush;
    }
    const long long done = n + 1 - n0;
    if (done % 50 == 0 || n + 1 == n1) {
      const double el = bar.elapsed_seconds();
      std::snprintf(line, sizeof line, "GA %.2f, %.0f steps/s",
                    ga_of_t(std::min(sim.time(), t_of_ga(kGaMax))),
                    el > 0 ? static_cast<double>(done) / el : 0.0);
      bar.update(static_cast<double>(done), line);
    }
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long inverted = sim.inverted_now();
  sim.store(s);
  s.ga = opt.to_ga;
  write_state(s, opt.output);
  const double tet_steps = static_cast<double>(total) * static_cast<double>(sim.num_tets());
  std::snprintf(line, sizeof line,
                "%lld steps in %.2f s (%.0f steps/s, %.1f ns per tet-step), %ld inverted tets",
                total, secs, total > 0 ? total / secs : 0.0,
                tet_steps > 0 ? 1e9 * secs / tet_steps : 0.0, inverted);
  bar.finish(line);
  if (inverted > 0) warn(std::to_string(inverted) + " tets are inverted in the output state");
  if (!opt.report.empty()) {
    nlohmann::ordered_json j;
    j["input"] = opt.input;
    j["output"] = opt.output;
    j["GA_from"] = ga_from;
    j["GA_to"] = opt.to_ga;
    j["step_from"] = n0;
    j["step_to"] = n1;
    j["steps"] = total;
    j["dt"] = dt;
    j["mesh_spacing"] = s.mesh_spacing;
    j["tets"] = sim.num_tets();
    j["nodes"] = sim.num_points();
    j["wall_s"] = secs;
    j["ns_per_tet_step"] = tet_steps > 0 ? 1e9 * secs / tet_steps : 0.0;
    j["inverted_tets"] = inverted;
    j["min_altitude_over_a"] = stability.min_altitude_over_a;
    j["min_nodal_length_over_a"] = stability.min_nodal_length_over_a;
    j["dt_scale_estimate"] = stability.estimate;
    j["dt_scale_bound"] = stability.bound;
    write_file_atomic(opt.report, j.dump(2) + "\n");
  }
}

}  // namespace foldkit::cli

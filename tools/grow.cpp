// grow: one integration segment of the growth model, state at GA a -> state
// at GA b (docs/design.md section 4). Thin adapter over lib/model/simulation.hpp.
#include <sys/stat.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/format_number.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "io/checkpoint.hpp"
#include "io/state_io.hpp"
#include "model/grow_report.hpp"
#include "model/growth_schedule.hpp"
#include "model/param_merge.hpp"
#include "model/simulation.hpp"
#include "model/stability_check.hpp"
#include "model/state.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output, log, report, checkpoint;
  double to_ga = 0;
  int log_every = 100;
  long long checkpoint_every = 1000;
  int max_substep_level = kMaxSubstepLevel;
  bool override_params = false;
  // Option values in the units users type (mm for thicknesses).
  double thickness_mm = 2.48, thickening_mm = 0.3, contact_distance_mm = 0.0;
  ModelParams given;  // bound to the options (model units)
  bool no_contact = false;
  std::string bll = "wang";
  Option *o_thick = nullptr, *o_thicken = nullptr, *o_alpha = nullptr, *o_mug = nullptr,
         *o_muw = nullptr, *o_bulk = nullptr, *o_rho = nullptr, *o_damp = nullptr, *o_dts = nullptr,
         *o_noc = nullptr, *o_bll = nullptr, *o_kc = nullptr, *o_hc = nullptr;
} opt;

std::string num(double v) {
  return format_number(v, "%.10g");
}

// The parameter options as given (model units) and which were given.
ParamMergeInput param_input(const State& s) {
  ParamMergeInput in;
  in.values = opt.given;
  in.values.thickness_initial = mm_to_model(opt.thickness_mm);
  in.values.thickening = mm_to_model(opt.thickening_mm);
  in.values.contact_distance = mm_to_model(opt.contact_distance_mm);
  in.values.contact = !opt.no_contact;
  in.values.bll_model = parse_bll_model(opt.bll);
  ParamsGiven& g = in.given;
  g.thickness_initial = opt.o_thick->count() > 0;
  g.thickening = opt.o_thicken->count() > 0;
  g.alpha = opt.o_alpha->count() > 0;
  g.mu_grey = opt.o_mug->count() > 0;
  g.mu_white = opt.o_muw->count() > 0;
  g.bulk = opt.o_bulk->count() > 0;
  g.density = opt.o_rho->count() > 0;
  g.damping = opt.o_damp->count() > 0;
  g.dt_scale = opt.o_dts->count() > 0;
  g.contact_stiffness = opt.o_kc->count() > 0;
  g.contact_distance = opt.o_hc->count() > 0;
  g.contact = opt.o_noc->count() > 0;
  g.bll_model = opt.o_bll->count() > 0;
  in.stored = s.params_set ? &s.params : nullptr;
  in.override_params = opt.override_params;
  in.source = opt.input;
  return in;
}

// Global step n0 the segment starts from: the state's step when it lies on
// this time step's grid, else the step closest to its time.
long long start_step(const State& s, double dt, bool first) {
  const long long n0 = s.step;
  if (static_cast<double>(n0) * dt == s.t) return n0;
  const long long n = step_of_time(s.t, dt);
  if (!first || s.t != 0.0)
    warn("state step " + std::to_string(n0) +
         " is not on this time step's grid; continuing "
         "from step " +
         std::to_string(n) + " (t = " + num(s.t) + ")");
  return n;
}

// The --log file with its header row, or a closed stream without --log.
std::ofstream open_log() {
  std::ofstream log;
  if (opt.log.empty()) return log;
  log.open(opt.log);
  if (!log) throw Error("cannot open log file '" + opt.log + "'");
  log << csv_provenance_comment();
  log << "step,t,GA,kinetic_energy,elastic_energy,max_displacement,inverted_tets,contact_pairs,"
         "substep_level\n";
  return log;
}

// Steps n0 -> n1, writing --log rows (when log is open), the progress bar
// and, after every global step n, on_step(n); returns the wall seconds of
// the loop.
double integrate(Simulation& sim, long long n0, long long n1, std::ofstream& log, Progress& bar,
                 const std::function<void(long long)>& on_step) {
  const auto start = std::chrono::steady_clock::now();
  StepLog row;
  char line[512];
  for (long long n = n0; n < n1; ++n) {
    const bool want_log = log.is_open() && n % opt.log_every == 0;
    sim.advance(want_log ? &row : nullptr);
    if (want_log) {
      std::snprintf(line, sizeof line, "%lld,%.17g,%.10g,%.10g,%.10g,%.10g,%ld,%zu,%d\n", row.step,
                    row.t, row.ga, row.kinetic, row.elastic, row.max_displacement, row.inverted,
                    row.contact_pairs, row.substep_level);
      log << line << std::flush;
      if (!log) throw Error("writing log file '" + opt.log + "' failed (disk full?)");
    }
    on_step(n + 1);
    const long long done = n + 1 - n0;
    if (done % 50 == 0 || n + 1 == n1) {
      const double el = bar.elapsed_seconds();
      std::snprintf(line, sizeof line, "GA %.2f, %.0f steps/s",
                    ga_of_t(std::min(sim.time(), t_of_ga(kGaMax))),
                    el > 0 ? static_cast<double>(done) / el : 0.0);
      bar.update(static_cast<double>(done), line);
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
      "tet and node, for an initial thickness below 0.5 mesh spacings, and for a contact "
      "stiffness below 1 or times dt-scale^2 above 300. A base step whose nodes would move "
      "more than half the 0.1 a guard is split into 2^k sub-steps (decided from the state "
      "alone, so threads and segments keep the bytes; outputs stay on the base grid; at most "
      "--max-substep-level levels). Surface pairs already closer than "
      "the contact distance in the reference state (touching sulcal walls, fine patches of a "
      "coarse mesh) keep their rest gap as contact distance and exert no force at rest "
      "(docs/design.md section 4.7).",
      {kTallinen2016, kStudy}};
}

void usage(App& app) {
  app.add_option("STATE", opt.input, "input state .vtu ('-' = stdin)")->required();
  app.add_option("--to-ga", opt.to_ga, "target gestational age, weeks, in [22, 44]")
      ->required()
      ->check(Range(kGaMin, kGaMax));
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
  opt.o_hc = app.add_option("--contact-distance-mm", opt.contact_distance_mm,
                            "contact distance hc, mm (first segment); 0: 0.2 a, a length of the "
                            "mesh (Tallinen's); a fixed value makes the sulcal gap the model's")
                 ->capture_default_str();
  opt.o_noc = app.add_flag("--no-contact", opt.no_contact,
                           "disable self-contact and the midplane constraint");
  opt.o_bll =
      app.add_option("--bll-model", opt.bll, "BLL model for the output zoom: wang or tallinen")
          ->check(IsMember({"wang", "tallinen"}))
          ->capture_default_str();
  app.add_flag("--override-params", opt.override_params,
               "allow options that differ from the parameters stored in the state");
  add_output(app, "--log", opt.log,
             "CSV of step, t, GA, kinetic and elastic energy, max displacement, inverted "
             "tets, contact pairs, sub-step level (written as the run goes)");
  add_output(app, "--report", opt.report,
             "JSON summary of the segment: GA and steps from/to, dt, tets, nodes, wall "
             "seconds, ns per tet-step, inverted tets, thinnest tet and node (over a), "
             "estimated stable dt-scale and refusal bound, sub-stepping counts, contact-list "
             "rebuilds and partial updates (written after the "
             "state)");
  app.add_option("--max-substep-level", opt.max_substep_level,
                 "deepest sub-step level k (dt / 2^k) a fast base step may be split to; 0 "
                 "takes every step whole")
      ->check(Range(0, kMaxSubstepLevel))
      ->capture_default_str();
  app.add_option("--log-every", opt.log_every, "log every N global steps")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--checkpoint", opt.checkpoint,
                 "state file written every --checkpoint-every global steps (atomically); when "
                 "it exists and belongs to this segment (same input state, parameters and "
                 "--to-ga), the run resumes from it, with the bytes of an uninterrupted run; "
                 "removed when the output is written");
  app.add_option("--checkpoint-every", opt.checkpoint_every, "global steps between checkpoints")
      ->check(PositiveNumber)
      ->capture_default_str();
}

void run() {
  State s = read_state(opt.input);
  const bool first = !s.params_set;
  const ParamMerge merged = merge_params(param_input(s));
  if (!merged.changes.empty())
    warn("overriding stored parameters: " + join_changes(merged.changes));
  s.params = merged.params;
  s.params_set = true;
  if (opt.to_ga < s.ga)
    throw Error("--to-ga " + num(opt.to_ga) + " is earlier than the state's GA " + num(s.ga) +
                " (" + opt.input + ")");
  const double dt = time_step(s.params, s.mesh_spacing);
  const StabilityReport stability = check_stability(s, first, opt.input);
  info(stability.summary);
  if (!stability.refusal.empty()) throw Error(stability.refusal);
  for (const std::string& w : stability.warnings) warn(w);
  long long n0 = start_step(s, dt, first);
  const long long n1 = std::max(n0, step_of_time(t_of_ga(opt.to_ga), dt));

  const double ga_from = s.ga;
  const CheckpointTag tag{state_fingerprint(s), n1};
  if (!opt.checkpoint.empty()) {
    struct stat st;
    if (::stat(opt.checkpoint.c_str(), &st) != 0) check_output(opt.checkpoint);
    std::string why;
    if (std::optional<State> c = read_checkpoint(opt.checkpoint, tag, why)) {
      if (c->step < n0 || c->step > n1)
        throw Error("checkpoint '" + opt.checkpoint + "' is at step " + std::to_string(c->step) +
                    ", outside this segment's steps " + std::to_string(n0) + " -> " +
                    std::to_string(n1));
      info("resuming from checkpoint '" + opt.checkpoint + "' at step " + std::to_string(c->step));
      s = std::move(*c);
      n0 = s.step;
    } else if (!why.empty()) {
      warn(why + "; starting afresh and overwriting it");
    }
  }
  Simulation sim(s, n0);
  sim.set_max_substep_level(opt.max_substep_level);
  if (const std::size_t n = first ? sim.contact_pairs_now() : 0; n > 0)
    // On the first segment: surfaces closer than hc in the stress-free reference keep their rest
    // gap as contact distance (no force at rest, docs/design.md section
    // 4.7): told, since they change what contact does near them.
    info("contact: " + std::to_string(n) + " surface node-triangle pairs are closer than hc = " +
         (s.params.contact_distance > 0 ? "" : "0.2 a = ") + num(sim.contact_distance()) +
         " in the reference state: their rest gaps are their contact distance "
         "(docs/design.md section 4.7)");
  State scratch;  // the checkpoint's state, filled from sim at each checkpoint
  const auto on_step = [&](long long n) {
    if (opt.checkpoint.empty() || n % opt.checkpoint_every != 0 || n >= n1) return;
    if (scratch.tets.rows() == 0) scratch = s;
    sim.store(scratch);
    scratch.ga = ga_of_t(scratch.t);
    write_checkpoint(scratch, tag, opt.checkpoint);
  };
  std::ofstream log = open_log();
  const long long total = n1 - n0;
  info("GA " + num(s.ga) + " -> " + num(opt.to_ga) + ": steps " + std::to_string(n0) + " -> " +
       std::to_string(n1) + ", dt " + num(dt) + ", " + std::to_string(sim.num_tets()) + " tets, " +
       std::to_string(sim.num_points()) + " nodes" + (first ? " (parameters set)" : ""));
  Progress bar("grow", static_cast<double>(total), quiet());
  const double secs = integrate(sim, n0, n1, log, bar, on_step);
  const long inverted = sim.inverted_now();
  sim.store(s);
  s.ga = opt.to_ga;
  write_state(s, opt.output);
  char line[512];
  std::snprintf(line, sizeof line,
                "%lld steps in %.2f s (%.0f steps/s, %.1f ns per tet-step), %ld inverted tets",
                total, secs, total > 0 ? total / secs : 0.0,
                ns_per_tet_step(secs, total, sim.num_tets()), inverted);
  bar.finish(line);
  if (inverted > 0) warn(std::to_string(inverted) + " tets are inverted in the output state");
  const SubstepStats& sub = sim.substep_stats();
  if (sub.substepped_steps > 0)
    info(std::to_string(sub.substepped_steps) + " base steps sub-stepped (" +
         std::to_string(sub.substeps) + " sub-steps, deepest level " +
         std::to_string(sub.deepest_level) + ", dt/" + std::to_string(1 << sub.deepest_level) +
         ") between steps " + std::to_string(sub.first_step) + " and " +
         std::to_string(sub.last_step));
  if (!opt.report.empty()) {
    GrowSegment g{opt.input,
                  opt.output,
                  ga_from,
                  opt.to_ga,
                  n0,
                  n1,
                  dt,
                  s.mesh_spacing,
                  sim.num_tets(),
                  sim.num_points(),
                  secs,
                  inverted,
                  stability,
                  sub,
                  sim.contact_distance(),
                  sim.contact_counts()};
    write_file_atomic(opt.report, json_with_provenance(grow_report(g).dump(2) + "\n"));
  }
  // The output holds everything the checkpoint did; a kill before this line
  // leaves a checkpoint that a rerun with --force resumes from.
  if (!opt.checkpoint.empty()) std::remove(opt.checkpoint.c_str());
}

}  // namespace foldkit::cli

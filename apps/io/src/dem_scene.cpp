// SPDX-License-Identifier: MIT
// `gouge dem run` scene keys: one table gives the key, the engine field, the range and the help text.
#include "gouge/io/dem_scene.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <gouge/dem/errors.hpp>
#include <gouge/dem/steps.hpp>

#include "gouge/io/output.hpp"

namespace gouge::io {

namespace {

// A floating-point engine field exposed as a scene key. The ranges repeat dem::validate's where they
// depend on nothing else and print exactly (upper bounds like 0.74 are left to dem::validate, whose
// message is mapped to the key name); dem::validate still checks them all.
struct NumberKey {
  const char* key;
  double dem::Scene::*field;
  Range range;
  const char* meaning;
};

const std::vector<NumberKey>& number_keys() {
  static const std::vector<NumberKey> keys = {
      {"geometry.L", &dem::Scene::L, Range::at_least(3.0), "box edge in x and y (periodic) [d]"},
      {"geometry.H", &dem::Scene::H, Range::positive(), "target gouge thickness, sets the grain count if n_grains = 0 [d]"},
      {"geometry.packing_fraction", &dem::Scene::packing_fraction, Range::positive(),
       "packing fraction used to derive the grain count from H, also <= 0.74"},
      {"loading.P", &dem::Scene::P, Range::positive(), "normal pressure on the top wall [k/d]"},
      {"loading.V", &dem::Scene::V, Range::any(), "x velocity of the top wall during shear [d sqrt(k/m)]"},
      {"loading.wall_mass", &dem::Scene::wall_mass, Range::positive(), "mass M of the top wall, M H'' = F_z - P L^2 [m]"},
      {"contact.k", &dem::Scene::k, Range::positive(), "normal spring stiffness [k]"},
      {"contact.k_t", &dem::Scene::k_t, Range::non_negative(), "tangential spring stiffness [k]"},
      {"contact.mu_e", &dem::Scene::mu_e, Range::non_negative(), "grain-grain and grain-wall Coulomb coefficient"},
      {"contact.zeta", &dem::Scene::zeta, Range::non_negative(), "normal viscous damping [sqrt(k m)]"},
      {"contact.m", &dem::Scene::m, Range::positive(), "mass of every grain [m]"},
      {"numerics.dt", &dem::Scene::dt, Range::any(), "time step, 0 < dt <= 0.2 (collision time ~2.2) [sqrt(m/k)]"},
      {"numerics.skin", &dem::Scene::skin, Range::positive(), "Verlet-list skin, also < L/2 - 1 [d]"},
      {"numerics.max_overlap", &dem::Scene::max_overlap, Range::open(0.0, 1.0),
       "blow-up threshold: an overlap beyond this fraction of d stops the run (exit 3)"},
      {"numerics.wall_jitter", &dem::Scene::wall_jitter, {0.0, 0.5, false, true}, "random z offset of wall grains [d]"},
      {"preparation.insert_packing_fraction", &dem::Scene::insert_packing_fraction, Range::positive(),
       "packing fraction of the loose random insertion, also <= 0.4"},
      {"preparation.max_time", &dem::Scene::prepare_max_time, Range::positive(),
       "give up compressing after this time [sqrt(m/k)]"},
      {"preparation.settle_time", &dem::Scene::settle_time, Range::non_negative(),
       "settled = criteria hold continuously this long [sqrt(m/k)]"},
      {"preparation.settle_pressure_tol", &dem::Scene::settle_pressure_tol, Range::positive(),
       "settled needs |F_z/L^2 - P| < tol P"},
      {"preparation.settle_kinetic_energy", &dem::Scene::settle_kinetic_energy, Range::positive(),
       "settled needs kinetic energy per grain < this P d^3"},
      {"preparation.compress_speed_max", &dem::Scene::compress_speed_max, Range::positive(),
       "cap on the top-wall z speed while compressing [d sqrt(k/m)]"},
      {"preparation.compress_wall_mass", &dem::Scene::compress_wall_mass, Range::positive(),
       "top-wall mass while compressing (a light wall settles faster) [m]"},
  };
  return keys;
}

// Engine field name (as dem::validate spells it) -> scene key.
std::string key_of_field(const std::string& field) {
  if (field == "n_grains") return "geometry.n_grains";
  if (field == "seed") return "numerics.seed";
  if (field == "walls") return "(walls)";
  if (field == "prepare_max_time") return "preparation.max_time";
  for (const auto& k : number_keys()) {
    const std::string key = k.key;
    const auto dot = key.find('.');
    const std::string leaf = key.substr(dot + 1);
    if (leaf == field) return key;
  }
  return field;
}

std::string format_default(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The same for a scene read from cfg: a grain count derived from the box (geometry.n_grains = 0) is named as
// derived from the keys the user set, not as a key the user never wrote.
InputError scene_error(const dem::InvalidParameter& e, const dem::Scene& s, const Config& cfg) {
  if (e.field() != "n_grains" || s.n_grains != 0) return io::scene_error(e);
  std::string set, others;
  int n_set = 0;
  for (const char* key : {"geometry.L", "geometry.H", "geometry.packing_fraction"}) {
    const auto it = cfg.resolved().find(key);
    if (it == cfg.resolved().end()) continue;  // every one is read before validation
    const std::string shown = std::string(key) + " = " + shortest(it->second.value.get<double>());
    if (it->second.given) {
      set += (set.empty() ? "" : " and ") + ("'" + shown + "'");
      ++n_set;
    } else {
      others += (others.empty() ? "" : ", ") + shown;
    }
  }
  if (n_set == 0) std::swap(set, others), n_set = 3;
  return InputError((n_set == 1 ? "key " : "keys ") + set + " give" + (n_set == 1 ? "s" : "") + " " + e.value() +
                    " grains (geometry.n_grains = 0 derives the count as L^2 H packing_fraction / mean grain volume" +
                    (others.empty() ? "" : ", with " + others) + "): allowed " + e.allowed() +
                    "; lower the box or give geometry.n_grains");
}

// Among alternative keys present in cfg, the one overridden on the command line (if exactly one is)
// wins: the others are marked read and returned as superseded, so `--set run.steps=100` shortens a
// scene that gives run.strain.
std::set<std::string> supersede(Config& cfg, const std::vector<std::string>& alternatives,
                                const std::vector<std::string>& overrides) {
  std::vector<std::string> overridden;
  for (const auto& key : alternatives)
    for (const auto& o : overrides)
      if (o.rfind(key + "=", 0) == 0) {
        overridden.push_back(key);
        break;
      }
  std::set<std::string> gone;
  if (overridden.size() != 1) return gone;
  for (const auto& key : alternatives)
    if (key != overridden.front() && cfg.has(key)) {
      cfg.accept(key);
      gone.insert(key);
    }
  return gone;
}

}  // namespace

InputError scene_error(const dem::InvalidParameter& e) {
  if (e.field().empty()) return InputError(e.what());
  return from_invalid(e, key_of_field);
}

DemRunSpec read_dem_scene(Config& cfg, bool with_run, const std::vector<std::string>& overrides) {
  DemRunSpec spec;
  dem::Scene& s = spec.scene;
  for (const auto& k : number_keys()) s.*k.field = cfg.number(k.key, s.*k.field, k.range);
  s.n_grains = cfg.integer("geometry.n_grains", s.n_grains, Range::non_negative());
  s.sliding_rule = *dem::sliding_rule_named(
      cfg.choice("contact.sliding_rule", std::string(dem::name(s.sliding_rule)), {"paper", "linear_history"}));
  s.seed = static_cast<std::uint64_t>(
      cfg.integer("numerics.seed", static_cast<std::int64_t>(s.seed), Range::non_negative()));
  s.walls = true;  // a shear run needs both walls

  if (!with_run) {  // engine keys only (gouge dem step): [run] and [output] keys are unknown here
    try {
      dem::validate(s);
    } catch (const dem::InvalidParameter& e) {
      throw scene_error(e, s, cfg);
    }
    cfg.reject_unknown();
    return spec;
  }
  std::set<std::string> superseded = supersede(cfg, {"run.strain", "run.slip", "run.steps"}, overrides);
  superseded.merge(supersede(cfg, {"run.sample_every", "run.sample_interval"}, overrides));
  auto given = [&](const std::string& key) { return cfg.has(key) && !superseded.count(key); };
  // [run]: exactly one length.
  const bool has_strain = given("run.strain"), has_slip = given("run.slip"), has_steps = given("run.steps");
  const int lengths = int(has_strain) + int(has_slip) + int(has_steps);
  if (lengths != 1)
    throw InputError(std::string("[run] needs exactly one of strain (shear strain slip/H0), slip [d] or steps; ") +
                     (lengths == 0 ? "none is given" : "more than one is given"));
  if (has_strain) {
    spec.length_kind = RunLength::strain;
    spec.length = *cfg.number("run.strain", Range::positive());
  } else if (has_slip) {
    spec.length_kind = RunLength::slip;
    spec.length = *cfg.number("run.slip", Range::positive());
  } else {
    spec.length_kind = RunLength::steps;
    spec.length = static_cast<double>(*cfg.integer("run.steps", Range::at_least(1)));
  }
  if (spec.length_kind != RunLength::steps && s.V != 0.0) {
    // Estimated with the target H (H0 is known only after the preparation); keeps the step count an integer.
    const double estimate = spec.length * (has_strain ? s.H : 1.0) / (std::abs(s.V) * s.dt);
    if (!(estimate < 1e12))
      throw InputError("key 'run." + std::string(has_strain ? "strain" : "slip") + "' needs about " +
                       format_default(estimate) + " steps at loading.V and numerics.dt; allowed: fewer than 1e12");
  }
  if (spec.length_kind != RunLength::steps && s.V == 0.0)
    throw InputError("key 'loading.V' = 0 cannot reach a run length given as run." +
                     std::string(has_strain ? "strain" : "slip") + ": give run.steps instead, or V != 0");
  if (given("run.sample_every") && given("run.sample_interval"))
    throw InputError("[run] takes one of sample_every (steps) or sample_interval (time), not both");
  if (given("run.sample_interval")) {
    const double interval = *cfg.number("run.sample_interval", Range::positive());
    spec.sample_every = std::max<std::int64_t>(1, dem::steps_for(interval, s.dt));
  } else {
    spec.sample_every = cfg.integer("run.sample_every", spec.sample_every, Range::at_least(1));
  }
  spec.transient_strain = cfg.number("run.transient_strain", spec.transient_strain, Range::non_negative());

  // [output]
  spec.series = cfg.boolean("output.series", true);
  spec.profile = cfg.boolean("output.profile", false);
  if (spec.profile) {
    spec.profile_bins = cfg.integer("output.profile_bins", spec.profile_bins, Range::closed(1, 10000));
    spec.profile_every = cfg.integer("output.profile_every", spec.sample_every, Range::at_least(1));
  } else {
    cfg.accept("output.profile_bins");
    cfg.accept("output.profile_every");
  }
  spec.snapshots = cfg.boolean("output.snapshots", false);
  if (spec.snapshots) {
    spec.snapshot_every = cfg.integer("output.snapshot_every", 10 * spec.sample_every, Range::at_least(1));
    spec.snapshot_walls = cfg.boolean("output.snapshot_walls", true);
    spec.snapshot_format = cfg.choice("output.snapshot_format", "vtk", {"vtk", "xyz"});
  } else {
    cfg.accept("output.snapshot_every");
    cfg.accept("output.snapshot_walls");
    cfg.accept("output.snapshot_format");
  }

  try {
    dem::validate(s);
  } catch (const dem::InvalidParameter& e) {
    throw scene_error(e, s, cfg);
  }
  // Output size, with the target H for a strain length: series rows of 9 numbers, profile rows of 5 per bin,
  // snapshot lines of about 11 numbers per grain (the gouge and about one layer of wall grains per wall).
  const double steps = spec.length_kind == RunLength::steps
                           ? spec.length
                           : spec.length * (spec.length_kind == RunLength::strain ? s.H : 1.0) / (std::abs(s.V) * s.dt);
  const double grains = static_cast<double>(dem::grain_count(s)) + 2.0 * s.L * s.L;
  double bytes = 0.0;
  if (spec.series) bytes += csv_bytes(steps / static_cast<double>(spec.sample_every), 9);
  if (spec.profile)
    bytes += csv_bytes(steps / static_cast<double>(spec.profile_every) * static_cast<double>(spec.profile_bins), 5);
  if (spec.snapshots) bytes += csv_bytes(steps / static_cast<double>(spec.snapshot_every) * grains, 11);
  limit_output_size(cfg, bytes,
                    "series.csv, profile.csv and snapshots/ over about " + shortest(std::round(steps)) + " shear steps of " +
                        shortest(grains) + " grains");
  cfg.reject_unknown();
  return spec;
}

std::int64_t shear_steps(const DemRunSpec& spec, double H0) {
  const double dt = spec.scene.dt, V = std::abs(spec.scene.V);
  switch (spec.length_kind) {
    case RunLength::steps: return static_cast<std::int64_t>(spec.length);
    case RunLength::slip: return std::max<std::int64_t>(1, dem::steps_for(spec.length / V, dt));
    case RunLength::strain: return std::max<std::int64_t>(1, dem::steps_for(spec.length * H0 / V, dt));
  }
  return 0;
}

nlohmann::json scene_json(const dem::Scene& s) {
  nlohmann::json j;
  for (const auto& k : number_keys()) set_dotted(j, k.key, s.*k.field);
  set_dotted(j, "geometry.n_grains", s.n_grains);
  set_dotted(j, "contact.sliding_rule", std::string(dem::name(s.sliding_rule)));
  set_dotted(j, "geometry.n_grains_resolved", dem::grain_count(s));
  set_dotted(j, "numerics.seed", s.seed);
  return j;
}

nlohmann::json spec_json(const DemRunSpec& spec) {
  nlohmann::json j = scene_json(spec.scene);
  const char* kind = spec.length_kind == RunLength::strain ? "strain"
                     : spec.length_kind == RunLength::slip ? "slip"
                                                           : "steps";
  j["run"] = {{kind, spec.length_kind == RunLength::steps ? nlohmann::json(static_cast<std::int64_t>(spec.length))
                                                          : nlohmann::json(spec.length)},
              {"sample_every", spec.sample_every},
              {"sample_interval", static_cast<double>(spec.sample_every) * spec.scene.dt},
              {"transient_strain", spec.transient_strain}};
  j["output"] = {{"series", spec.series}, {"profile", spec.profile}, {"snapshots", spec.snapshots}};
  if (spec.profile) {
    j["output"]["profile_bins"] = spec.profile_bins;
    j["output"]["profile_every"] = spec.profile_every;
  }
  if (spec.snapshots) {
    j["output"]["snapshot_every"] = spec.snapshot_every;
    j["output"]["snapshot_walls"] = spec.snapshot_walls;
    j["output"]["snapshot_format"] = spec.snapshot_format;
  }
  return j;
}

std::string dem_keys_help() {
  const dem::Scene s;
  std::ostringstream os;
  os << "Scene keys (TOML tables; --set table.key=value overrides; units: d = k = m = 1):\n";
  for (const auto& k : number_keys()) {
    // A key whose whole range only dem::validate checks (numerics.dt) states it in its meaning.
    const bool ranged = k.range.lo > -1e307 || k.range.hi < 1e307;
    os << "  " << k.key << " = " << format_default(s.*k.field) << "    " << k.meaning
       << (ranged ? "; allowed " + k.range.text() : std::string()) << "\n";
    if (std::string(k.key) == "geometry.packing_fraction")
      os << "  geometry.n_grains = 0    number of gouge grains (half 0.7 d, half 1 d); 0 = derive from H; allowed >= 0\n";
  }
  os << "  contact.sliding_rule = \"paper\"    at the Coulomb cap: \"paper\" (Hatano 2009: the spring grows only while "
        "sticking, kept at the cap while sliding) or \"linear_history\" (LAMMPS gran/hooke/history: it always grows, then "
        "is shortened to the cap)\n"
        "  numerics.seed = 1    RNG seed (insertion, wall grains); allowed >= 0\n"
        "  run.strain | run.slip | run.steps    run length of the shear phase (exactly one): shear strain slip/H0\n"
        "      (H0 = thickness after preparation), slip [d], or time steps; the preparation always runs first\n"
        "  run.sample_every = 100    series row every this many steps (or run.sample_interval in time units)\n"
        "  run.transient_strain = 0    steady-state averages (mu_mean, H_mean, ...) skip slip/H0 below this\n"
        "  output.series = true    write series.csv\n"
        "  output.profile = false    write profile.csv (layer-resolved mean v_x); with output.profile_bins = 10,\n"
        "      output.profile_every = run.sample_every (steps)\n"
        "  output.snapshots = false    write snapshots/snap_NNNNNN.vtk (legacy VTK, OVITO/ParaView); with\n"
        "      output.snapshot_every = 10*run.sample_every (steps), output.snapshot_walls = true,\n"
        "      output.snapshot_format = \"vtk\" (or \"xyz\": extended XYZ, snap_NNNNNN.xyz)\n"
        "  output.max_bytes = 1e9    refuse a run whose outputs would take more (estimated before anything is written)\n"
        "Outputs in DIR: scene.toml + run.json (the inputs, for --resume), series.csv (t,slip,V,mu,H,...; streamed),\n"
        "  profile.csv, snapshots/, checkpoint.bin (with --checkpoint-every), summary.json.\n"
        "  summary.json is written last and atomically: its presence means the run is complete.\n"
        "Exit codes: 0 done, 2 bad input (nothing written), 3 blow-up or physics failure (the message names the step).\n"
        "Full reference: docs/dem-cli.md\n";
  return os.str();
}

std::string dem_key_note(const std::string& key) {
  for (const auto& k : number_keys())
    if (key == k.key) return k.meaning;
  static const std::map<std::string, std::string> others = {
      {"geometry.n_grains", "number of gouge grains (half 0.7 d, half 1 d); 0 = derive from H"},
      {"numerics.seed", "RNG seed (insertion, wall grains)"},
      {"contact.sliding_rule", "tangential spring while sliding: the paper's rule or LAMMPS's history truncation"},
      {"run.strain", "shear strain slip/H0 of the shear phase"},
      {"run.slip", "slip of the shear phase [d]"},
      {"run.steps", "time steps of the shear phase"},
      {"run.sample_every", "series row every this many steps"},
      {"run.sample_interval", "series row every this time [sqrt(m/k)]"},
      {"run.transient_strain", "steady-state averages skip slip/H0 below this"},
      {"output.series", "write series.csv"},
      {"output.profile", "write profile.csv"},
      {"output.profile_bins", "layers of profile.csv"},
      {"output.profile_every", "profile row every this many steps"},
      {"output.snapshots", "write snapshots/"},
      {"output.snapshot_every", "snapshot every this many steps"},
      {"output.snapshot_walls", "snapshots include the wall grains"},
      {"output.snapshot_format", "snapshot file format"},
      {"output.max_bytes", "refuse a run whose outputs would exceed this [bytes]"},
  };
  const auto it = others.find(key);
  return it == others.end() ? std::string() : it->second;
}

std::string step_keys_help() {
  return "Velocity-step keys (besides the `gouge dem run` scene keys below, except [run] and [output]):\n"
         "  step.V1               velocity before the step            default 1e-5, > 0\n"
         "  step.V2               velocity after the step             default 3e-3, > 0, != V1\n"
         "  step.V_prepare        preparation shear velocity          default 1e-3, > 0\n"
         "  step.prepare_strain   preparation shear strain            default 1.0, >= 0\n"
         "  step.wait_tau         wait at V1 before each step [tau]   default 5, >= 0\n"
         "  step.settle_slip      after the preparation, slip at V1 [d] default 0, >= 0\n"
         "  step.branch           each step on a copy; the layer stays at V1 (time origins on one V1 run)\n"
         "                                                            default false\n"
         "  step.ramp_tau         drops to V1 as log ramps [tau]      default 0 (a jump), >= 0\n"
         "  step.wait_slip        and at least this slip at V1 [d]    default 0, >= 0 (wait = max of both)\n"
         "  step.before_samples   means recorded over the wait        default 20, >= 2 (-> DIR/wait.csv)\n"
         "  step.tau_coefficient  c of tau_guess = c H sqrt(m/(P d))  default 1.0, > 0\n"
         "  step.record_tau       recording after the switch [tau]    default 6, > 0\n"
         "  step.samples          uniform samples per realization     default 120, >= 10\n"
         "  step.log_samples      plus log-spaced sample edges        default 0, >= 0\n"
         "  step.first_slip       first log-spaced sample width [d]   default 0.005, > 0\n"
         "  step.realizations     ensemble size                       default 4, >= 1\n"
         "  step.independent_seeds  fresh layer (seed + r) per realization instead of successive\n"
         "                        steps on one layer                  default false\n"
         "  step.profile_bins     velocity-profile bins (0 = none)    default 0, in [0, 1000]\n"
         "  step.momentum_balance also record the bottom-wall traction and the grains' mean x velocity\n"
         "                        (the layer's momentum balance)      default false\n"
         "Outputs: DIR/step.csv (x,mu,mu_err,H,H_err: ensemble means and standard errors against the slip\n"
         "after the switch; with step.momentum_balance also mu_bottom,mu_bottom_err,v_mean,v_mean_err: the\n"
         "bottom-wall traction and the grains' mean x velocity / V2), DIR/fit.json (D_c and tau from mu and\n"
         "from H, and with step.momentum_balance from mu_bottom and v_mean, with standard errors, the fits'\n"
         "chi2), DIR/profile.csv (x,z,vx_over_V2) when step.profile_bins > 0. DIR/fit.json appears last: its\n"
         "presence means the run is complete. DIR/step.checkpoint is written atomically after the\n"
         "preparation and after every realization; `gouge dem step --resume DIR` continues from it.\n";
}

experiments::StepOptions read_step_options(Config& cfg) {
  experiments::StepOptions o;
  o.V1 = cfg.number("step.V1", o.V1, Range::positive());
  o.V2 = cfg.number("step.V2", o.V2, Range::positive());
  o.V_prepare = cfg.number("step.V_prepare", o.V_prepare, Range::positive());
  o.prepare_strain = cfg.number("step.prepare_strain", o.prepare_strain, Range::non_negative());
  o.wait_tau = cfg.number("step.wait_tau", o.wait_tau, Range::non_negative());
  o.tau_coefficient = cfg.number("step.tau_coefficient", o.tau_coefficient, Range::positive());
  o.record_tau = cfg.number("step.record_tau", o.record_tau, Range::positive());
  o.samples = static_cast<int>(cfg.integer("step.samples", o.samples, Range::closed(10, 1e6)));
  o.settle_slip = cfg.number("step.settle_slip", o.settle_slip, Range::non_negative());
  o.branch = cfg.boolean("step.branch", o.branch);
  o.ramp_tau = cfg.number("step.ramp_tau", o.ramp_tau, Range::non_negative());
  o.wait_slip = cfg.number("step.wait_slip", o.wait_slip, Range::non_negative());
  o.before_samples = static_cast<int>(cfg.integer("step.before_samples", o.before_samples, Range::closed(2, 1e6)));
  o.log_samples = static_cast<int>(cfg.integer("step.log_samples", o.log_samples, Range::closed(0, 1e5)));
  o.first_slip = cfg.number("step.first_slip", o.first_slip, Range::positive());
  o.realizations = static_cast<int>(cfg.integer("step.realizations", o.realizations, Range::closed(1, 1e5)));
  o.independent_seeds = cfg.boolean("step.independent_seeds", o.independent_seeds);
  o.profile_bins = static_cast<int>(cfg.integer("step.profile_bins", o.profile_bins, Range::closed(0, 1000)));
  o.momentum_balance = cfg.boolean("step.momentum_balance", o.momentum_balance);
  try {
    experiments::validate(o);
  } catch (const dem::InvalidParameter& e) {
    throw from_invalid(e, [](const std::string& field) { return "step." + field; });
  }
  return o;
}

ResolvedStep resolve_step_scene(const std::optional<std::filesystem::path>& scene,
                                const std::vector<std::string>& overrides) {
  if (scene && std::filesystem::exists(*scene) && !std::filesystem::is_regular_file(*scene))
    throw InputError("scene file '" + scene->string() + "' is not a file (a directory?): allowed a scene TOML file");
  ResolvedStep r{Config::load(scene, overrides), {}, {}};
  r.options = read_step_options(r.cfg);
  r.spec = read_dem_scene(r.cfg, /*with_run=*/false);  // also rejects unknown keys
  return r;
}

}  // namespace gouge::io

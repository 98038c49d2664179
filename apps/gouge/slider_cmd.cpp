// SPDX-License-Identifier: MIT
// `gouge slider`: one slip of the spring-block (Hatano 2009 eqs. 8-10) from a scene; trajectory.csv and summary.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "config.hpp"
#include "errors.hpp"
#include "gouge/friction/any_law.hpp"
#include "gouge/friction/granular.hpp"
#include "gouge/slider/slider.hpp"
#include "gouge_version.hpp"
#include "output.hpp"
#include "slider_params.hpp"
#include "slider_vstep.hpp"

namespace gouge::cli {

namespace {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

// The key table of `gouge slider --help` (CLI11 footer). Keep in step with read_scene() and docs/slider.md.
// Ranges are those of the libraries' validate() (gouge::slider), which checks every value once.
constexpr const char* key_help = R"(Scene keys (TOML tables; each can also be given as --set KEY=VALUE):
  slider.C               Omega*tau, relaxation time over the spring's time 1/Omega   default 1      > 0
  slider.mu_s            static friction = mu(0); the spring starts at x = -mu_s   default 0.6    >= 0
  slider.v_init          speed at the start, unit N/(M Omega)        default 0 (1e-3 if mu cannot evolve at rest)
  slider.mode            "single" (one slip) | "cycles" (driven stick-slip)         default "single"
  slider.v0              cycles: load-point velocity, x' = v - v0                   default 0.01   > 0
  slider.events          cycles: slip events to run (DIR/events.csv)                default 10     >= 1
  friction.preset        "paper": Hatano 2009's law, the length-free evolution (eq. 8) with c = 1.0 (eq. 6) and
                         Fig. 4's mu_ss = 0.3 + 0.2 I^0.3 (eq. 14); fixes friction.law, .evolution, .mu0, .s,
                         .phi and layer.c (slider.C stays the scene's: 1 in Fig. 4)
  friction.law           "constant" | "power" | "midi"                              default "constant"
  friction.mu_d          constant law: mu_ss = mu_d                                 default 0.3    >= 0
  friction.mu0           power law mu_ss = mu0 + s I^phi (eq. 14): mu0              default 0.3    >= 0
  friction.s             power law: prefactor s                                     default 0.2    >= 0
  friction.phi           power law: exponent phi                                    default 0.3    > 0
  friction.mu_1          midi law mu_1 + (mu_2 - mu_1) I/(I + I0): mu_1             default 0.38   >= 0
  friction.mu_2          midi law: mu_2                                             default 0.64   >= mu_1
  friction.I0            midi law: I0                                               default 0.279  > 0
  friction.kappa         I = kappa v, kappa = sqrt(N m/d)/(M Omega)                 default 1      > 0
  friction.evolution     "length-free" mu' = -(mu - mu_ss)/C (eq. 8)                default "length-free"
                         "slip-controlled" mu' = -(|v|/D_c)(mu - mu_ss)
                         "mixed" mu' = -(|v|/(D_c + |v| C))(mu - mu_ss)
                         "aging" | "slip" (rate-and-state, below)
  friction.D_c           slip-controlled, mixed: relaxation slip, unit N/(M Omega^2) (no default)
                         slip-controlled > 0; mixed >= 0 (D_c = 0 is the length-free law)
  rate-and-state (aging: theta' = 1 - v theta/D_c; slip: theta' = -(v theta/D_c) ln(v theta/D_c)),
  mu = a asinh(v/(2 V*) exp((mu* + b ln(V* theta/D_c))/a)); replaces slider.C, friction.law, friction.kappa:
  friction.a             direct effect                                              default 0.01   > 0
  friction.b             evolution effect                                           default 0.015  >= 0
  friction.D_c           characteristic slip, unit N/(M Omega^2)                    default 1e-3   > 0
  friction.V_star        reference velocity V*, unit N/(M Omega)                    default 1      > 0
  friction.mu_star       mu at steady sliding at V*                                 default 0.6
  slider.v_init          creep speed at the start (mu = mu_s there) and the stop    default 1e-3   > 0
  solver.method          "analytic" (constant law, length-free, from rest: eqs. 11-12) | "cvode-bdf" |
                         "cvode-adams" | "gsl-rk8pd" | "gsl-rkf45" | "gsl-msbdf"    default "cvode-bdf"
  solver.rtol            relative tolerance                                         default 1e-8   in (0, 1)
  solver.atol            absolute tolerance                                         default 1e-12  > 0
  solver.max_steps       accepted steps allowed (else exit 3)                       default 1000000 >= 1
  solver.max_time        give up (exit 3) if not stopped by s = max_time            default 1000   > 0
  solver.jacobian_I_eps  Jacobian takes dmu_ss/dI at max(I, I_eps): bounds I^phi's
                         infinite slope at I = 0 (the rhs stays exact)              default 1e-6   >= 0
  output.trajectory      write DIR/trajectory.csv (t,x,v,mu,mu_ss)                  default true
  output.summary         write DIR/summary.json                                     default true
  output.samples         trajectory rows, uniform in s from 0 to the stop          default 2001   >= 2
  output.max_bytes       refuse a scene whose trajectory would take more bytes     default 1e9    > 0
Physical scene (instead of slider.C, friction.D_c and friction.kappa; SI units written out, e.g. M = "2 kg"):
  block.M                block mass                        "kg" "g"                               > 0
  block.stiffness        spring stiffness M Omega^2        "N/m" "kN/m" "MN/m"   (or block.Omega)  > 0
  block.Omega            spring angular frequency          "rad/s" "1/s"         (or block.stiffness) > 0
  block.N                normal load                       "N" "kN" "MN"                          > 0
  layer.d                grain diameter                    "m" "mm" "um"                          > 0
  layer.m                grain mass                        "kg" "g" "mg"                          > 0
  layer.tau              relaxation time                   "s" "ms" "us"   (or layer.H and layer.P) > 0
  layer.H                layer thickness (tau = c (H/d) sqrt(m/(P d)), eq. 6)  "m" "cm" "mm" "um"  > 0
  layer.P                pressure on the layer             "Pa" "kPa" "MPa" "GPa"                 > 0
  layer.c                the number c of eq. 6 (plain number)              default 1 (paper: 1.0 +- 0.1) > 0
  layer.D_c              slip-controlled, mixed: relaxation slip  "m" "mm" "um"   (or layer.k)     > 0
  layer.k                D_c = k H (plain number; needs layer.H)                                  > 0
  C = Omega tau, D_c M Omega^2/N and kappa = sqrt(N m/d)/(M Omega) are derived and reported in summary.json.
--params FILE (a params.json of the DEM analysis) sets friction.evolution, layer.c and/or layer.k and the power
law from the file's "relaxation" object ("model": "time-controlled" | "slip-controlled" | "mixed", "c", "k",
"why"), or from its top-level "c" (legacy: time-controlled), and says which law it built and why.
Outputs appear only when complete (written as DIR/.NAME.partial, renamed at the end).
Exit codes: 0 done, 2 bad input (key, value, allowed range), 3 solver failure (time reached, method's message).)";

constexpr std::array<const char*, 4> rate_state_only{"friction.a", "friction.b", "friction.V_star", "friction.mu_star"};

struct Scene {
  fr::AnyLaw law;            // in the slider's units: tau as C, D_c in N/(M Omega^2)
  double mu_s = 0.6, kappa = 1.0, v_init = 0.0;
  std::string evolution = "length-free";  // an AnyEvolution name, or "aging" / "slip" (rate-and-state)
  bool rate_state = false;
  fr::RateStateParams rs{0.01, 0.015, 1e-3, 1.0, 0.6};
  sl::Method method = sl::Method::cvode_bdf;
  sl::Tolerances tol;
  bool trajectory = true, summary = true;
  std::size_t samples = 2001;
  bool cycles = false;
  double v0 = 0.0;
  long events = 0;
  std::string preset;       // "" or "paper"
  nlohmann::json physical;  // empty unless the scene is physical
};

double required(Config& cfg, const std::string& key, const std::map<std::string, double>& units, const char* what) {
  const auto v = cfg.quantity(key, units, Range::positive());
  if (!v) {
    std::string allowed;
    for (const auto& [u, f] : units) allowed += (allowed.empty() ? "\"" : ", \"") + u + "\"";
    throw InputError("key '" + key + "' is missing: a physical scene needs the " + what + " (units " + allowed + ")");
  }
  return *v;
}

void forbid_with_physical(const Config& cfg, const std::string& key) {
  if (cfg.has(key))
    throw InputError("key '" + key + "' cannot be given in a physical scene (block.* / layer.*): it is derived there");
}

const std::map<std::string, double> metre{{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}};

// A physical scene: the block, the load and the grains in SI; the evolution law's time and length parameters
// in the slider's units follow from layer.* (tau, D_c) with the time unit 1/Omega and the length unit
// N/(M Omega^2) (friction/granular.hpp).
struct Physical {
  double M = 0, Omega = 0, N = 0, d = 0, m = 0;
  std::optional<double> H;
  nlohmann::json record;
};

Physical read_block(Config& cfg) {
  forbid_with_physical(cfg, "slider.C");
  forbid_with_physical(cfg, "friction.kappa");
  forbid_with_physical(cfg, "friction.D_c");
  const std::map<std::string, double> kg{{"kg", 1.0}, {"g", 1e-3}}, grain_kg{{"kg", 1.0}, {"g", 1e-3}, {"mg", 1e-6}},
      newton{{"N", 1.0}, {"kN", 1e3}, {"MN", 1e6}}, stiff{{"N/m", 1.0}, {"kN/m", 1e3}, {"MN/m", 1e6}},
      omega{{"rad/s", 1.0}, {"1/s", 1.0}};
  Physical ph;
  ph.M = required(cfg, "block.M", kg, "block mass");
  const auto k = cfg.quantity("block.stiffness", stiff, Range::positive());
  const auto W = cfg.quantity("block.Omega", omega, Range::positive());
  if (k && W) throw InputError("keys 'block.stiffness' and 'block.Omega' are both given: give one (Omega = sqrt(stiffness / M))");
  if (!k && !W)
    throw InputError("key 'block.stiffness' (e.g. \"1e4 N/m\") or 'block.Omega' (e.g. \"70 rad/s\") is missing: a physical scene needs one");
  ph.Omega = W ? *W : std::sqrt(*k / ph.M);
  ph.N = required(cfg, "block.N", newton, "normal load");
  ph.d = required(cfg, "layer.d", metre, "grain diameter");
  ph.m = required(cfg, "layer.m", grain_kg, "grain mass");
  ph.H = cfg.quantity("layer.H", metre, Range::positive());
  ph.record = {{"M_kg", ph.M},   {"Omega_rad_per_s", ph.Omega}, {"stiffness_N_per_m", ph.M * ph.Omega * ph.Omega},
               {"N_N", ph.N},    {"d_m", ph.d},                 {"m_kg", ph.m}};
  if (ph.H) ph.record["H_m"] = *ph.H;
  return ph;
}

// tau [s] of a physical scene: layer.tau, or eq. 6 from layer.c, layer.H and layer.P.
double physical_tau(Config& cfg, Physical& ph, double c_default) {
  const std::map<std::string, double> second{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}},
      pascal{{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}};
  if (const auto tau = cfg.quantity("layer.tau", second, Range::positive())) {
    for (const char* key : {"layer.P", "layer.c"})
      if (cfg.has(key))
        throw InputError(std::string("key '") + key + "' cannot be given with 'layer.tau': tau is given directly");
    ph.record["tau_source"] = "layer.tau";
    return *tau;
  }
  if (!ph.H) throw InputError("key 'layer.H' is missing: a physical scene needs the layer thickness (or layer.tau) for tau");
  const double P = required(cfg, "layer.P", pascal, "pressure on the layer (or layer.tau)");
  const double c = cfg.number("layer.c", c_default, Range::positive());
  ph.record["tau_source"] = "eq. 6: tau = c (H/d) sqrt(m/(P d))";
  ph.record["c"] = c;
  return fr::relaxation_time(c, *ph.H, ph.d, ph.m, P);
}

// D_c [m] of a physical scene: layer.D_c, or D_c = k H from layer.k.
double physical_D_c(Config& cfg, Physical& ph, const std::string& evolution) {
  const auto D = cfg.quantity("layer.D_c", metre, Range::positive());
  const auto k = cfg.number("layer.k", Range::positive());
  if (D && k) throw InputError("keys 'layer.D_c' and 'layer.k' are both given: give one (D_c = k H)");
  if (D) {
    ph.record["D_c_source"] = "layer.D_c";
    return *D;
  }
  if (!k)
    throw InputError("key 'layer.D_c' (e.g. \"0.5 mm\") or 'layer.k' (D_c = k H) is missing: friction.evolution = \"" +
                     evolution + "\" needs the relaxation slip");
  if (!ph.H) throw InputError("key 'layer.H' is missing: layer.k gives D_c = k H, which needs the layer thickness");
  ph.record["D_c_source"] = "D_c = k H";
  ph.record["k"] = *k;
  return *k * *ph.H;
}

// Keys of the other steady laws are a mistake (a typo of the law, usually): named with the law they belong to.
void reject_other_steady_keys(const Config& cfg, const fr::AnySteady& chosen) {
  std::vector<std::string> own;
  fr::for_each_parameter(chosen, [&](std::string_view n, fr::Dimension, std::string_view, double) { own.emplace_back(n); });
  for (std::string_view other : fr::law_names<fr::AnySteady>()) {
    if (other == fr::law_name(chosen)) continue;
    const fr::AnySteady law = *fr::make_law<fr::AnySteady>(other);
    fr::for_each_parameter(law, [&](std::string_view n, fr::Dimension, std::string_view, double) {
      const std::string key = "friction." + std::string(n);
      if (std::find(own.begin(), own.end(), std::string(n)) == own.end() && cfg.has(key))
        throw InputError("key '" + key + "' is not a parameter of friction.law = \"" + std::string(fr::law_name(chosen)) +
                         "\" (it belongs to \"" + std::string(other) + "\")");
    });
  }
}

// The steady law: its name, then each parameter of its table as friction.NAME (default: the law's own).
fr::AnySteady read_steady(Config& cfg) {
  std::vector<std::string> names;
  for (std::string_view n : fr::law_names<fr::AnySteady>()) names.emplace_back(n);
  fr::AnySteady law = *fr::make_law<fr::AnySteady>(cfg.choice("friction.law", "constant", names));
  reject_other_steady_keys(cfg, law);
  fr::for_each_parameter(law, [&](std::string_view n, fr::Dimension, std::string_view, double& v) {
    v = cfg.number("friction." + std::string(n), v);
  });
  return law;
}

// The evolution law in the slider's units. Its time parameter tau is C = Omega tau (slider.C, or layer.* in a
// physical scene); its length parameter D_c is in N/(M Omega^2) (friction.D_c, or layer.D_c / layer.k); any
// other parameter is friction.NAME in the slider's units.
fr::AnyEvolution read_evolution(Config& cfg, const std::string& name, Physical* ph, double c_default) {
  fr::AnyEvolution law = *fr::make_law<fr::AnyEvolution>(name);
  bool has_time = false, has_length = false;
  fr::for_each_parameter(law, [&](std::string_view n, fr::Dimension dim, std::string_view, double& v) {
    if (dim == fr::Dimension::time && n == "tau") {
      has_time = true;
      if (ph) {
        v = physical_tau(cfg, *ph, c_default) * ph->Omega;
        ph->record["tau_s"] = v / ph->Omega;
        ph->record["C"] = v;
      } else {
        v = cfg.number("slider.C", 1.0);
      }
    } else if (dim == fr::Dimension::length && n == "D_c") {
      has_length = true;
      if (ph) {
        const double unit = ph->N / (ph->M * ph->Omega * ph->Omega);
        v = physical_D_c(cfg, *ph, name) / unit;
        ph->record["D_c_m"] = v * unit;
        ph->record["D_c"] = v;
      } else {
        const auto D = cfg.number("friction.D_c");
        if (!D)
          throw InputError("key 'friction.D_c' is missing: friction.evolution = \"" + name +
                           "\" needs the relaxation slip in the slider's length unit N/(M Omega^2)");
        v = *D;
      }
    } else {
      v = cfg.number("friction." + std::string(n), v);
    }
  });
  if (!has_time) {
    for (const char* k : {"slider.C", "layer.tau", "layer.c"})
      if (cfg.has(k))
        throw InputError(std::string("key '") + k + "' is not a parameter of friction.evolution = \"" + name +
                         "\" (it has no relaxation time)");
    cfg.accept("layer.P");  // the layer's pressure describes the scene even where no tau is derived from it
  }
  if (!has_length)
    for (const char* k : {"friction.D_c", "layer.D_c", "layer.k"})
      if (cfg.has(k))
        throw InputError(std::string("key '") + k + "' is not a parameter of friction.evolution = \"" + name +
                         "\" (use \"slip-controlled\" or \"mixed\" for a relaxation slip)");
  return law;
}

// friction.preset = "paper": the keys the preset fixes may not be given beside it (one source only).
void check_preset(const Config& cfg, const std::string& preset) {
  for (const char* k : {"friction.law", "friction.evolution", "friction.mu0", "friction.s", "friction.phi", "layer.c"})
    if (cfg.has(k))
      throw InputError(std::string("key '") + k + "' cannot be given with friction.preset = \"" + preset +
                       "\": the preset fixes friction.law, friction.evolution, friction.mu0, friction.s, friction.phi "
                       "and layer.c (drop the preset to set them)");
}

Scene read_scene(Config& cfg) {
  Scene sc;
  sc.preset = cfg.choice("friction.preset", "", {"", "paper"});
  if (!sc.preset.empty()) check_preset(cfg, sc.preset);
  std::vector<std::string> evolutions;
  for (std::string_view n : fr::law_names<fr::AnyEvolution>()) evolutions.emplace_back(n);
  evolutions.insert(evolutions.end(), {"aging", "slip"});
  sc.evolution = sc.preset.empty() ? cfg.choice("friction.evolution", "length-free", evolutions) : "length-free";
  sc.rate_state = sc.evolution == "aging" || sc.evolution == "slip";
  if (sc.rate_state) {
    for (const char* k : {"slider.C", "friction.kappa", "friction.law", "block", "layer", "solver.jacobian_I_eps"})
      if (cfg.has(k))
        throw InputError(std::string("key '") + k + "' is not a parameter of friction.evolution = \"" + sc.evolution +
                         "\" (rate-and-state takes friction.a, friction.b, friction.D_c, friction.V_star, "
                         "friction.mu_star and slider.v_init)");
    sc.rs.a = cfg.number("friction.a", sc.rs.a);
    sc.rs.b = cfg.number("friction.b", sc.rs.b);
    sc.rs.D_c = cfg.number("friction.D_c", sc.rs.D_c);
    sc.rs.V_star = cfg.number("friction.V_star", sc.rs.V_star);
    sc.rs.mu_star = cfg.number("friction.mu_star", sc.rs.mu_star);
    sc.v_init = cfg.number("slider.v_init", 1e-3);
  } else {
    for (const char* k : rate_state_only)
      if (cfg.has(k))
        throw InputError(std::string("key '") + k + "' needs friction.evolution = \"aging\" or \"slip\"");
    const bool physical = cfg.has("block") || cfg.has("layer");
    Physical ph;
    if (physical) ph = read_block(cfg);
    sc.law.steady = sc.preset.empty() ? read_steady(cfg) : fr::paper_law(1.0).steady;
    sc.law.evolution = read_evolution(cfg, sc.evolution, physical ? &ph : nullptr, fr::paper_c);
    if (physical) {
      // tau enters only C = Omega tau, which the evolution law already holds (read_evolution).
      const fr::SliderNumbers n = fr::slider_numbers(ph.M, ph.Omega, ph.N, 0.0, ph.m, ph.d);
      sc.kappa = n.kappa;
      ph.record["kappa"] = n.kappa;
      ph.record["length_unit_m"] = n.length_unit;
      ph.record["time_unit_s"] = n.time_unit;
      sc.physical = ph.record;
    } else {
      sc.kappa = cfg.number("friction.kappa", 1.0);
    }
    // A law that cannot evolve at rest starts from a small speed unless the scene gives one.
    const bool at_rest = std::visit([](const auto& e) { return e.drate_dmu(0.0) != 0.0; }, sc.law.evolution);
    sc.v_init = cfg.number("slider.v_init", at_rest ? 0.0 : 1e-3);
  }
  sc.mu_s = cfg.number("slider.mu_s", 0.6);
  sc.cycles = cfg.choice("slider.mode", "single", {"single", "cycles"}) == "cycles";
  if (sc.cycles) {
    sc.v0 = cfg.number("slider.v0", 0.01, Range::positive());
    sc.events = cfg.integer("slider.events", 10, Range::closed(1, 1e6));
  } else {
    for (const char* k : {"slider.v0", "slider.events"})
      if (cfg.has(k)) throw InputError(std::string("key '") + k + "' needs slider.mode = \"cycles\"");
  }
  std::vector<std::string> names;
  for (auto m : sl::all_methods) names.emplace_back(sl::name(m));
  sc.method = *sl::parse_method(cfg.choice("solver.method", "cvode-bdf", names));
  if (sc.rate_state && sc.cycles)
    throw InputError("key 'slider.mode' = \"cycles\" is not allowed with friction.evolution = \"" + sc.evolution +
                     "\": driven cycles run on the laws of mu (length-free, slip-controlled, mixed) only");
  if (sc.rate_state && sc.method == sl::Method::analytic)
    throw InputError("key 'solver.method' = \"analytic\" is not allowed with friction.evolution = \"" + sc.evolution +
                     "\": the closed form (eqs. 11-12) needs the length-free law with friction.law = \"constant\"");
  if (!sc.rate_state && sc.method == sl::Method::analytic && fr::law_name(sc.law.steady) != "constant")
    throw InputError("key 'solver.method' = \"analytic\" is not allowed with friction.law = \"" +
                     std::string(fr::law_name(sc.law.steady)) +
                     "\": the closed form (eqs. 11-12) needs friction.law = \"constant\"; use one of the numerical methods "
                     "(\"cvode-bdf\", \"cvode-adams\", \"gsl-rk8pd\", \"gsl-rkf45\", \"gsl-msbdf\")");
  if (sc.cycles && sc.method == sl::Method::analytic)
    throw InputError("key 'solver.method' = \"analytic\" is not allowed with slider.mode = \"cycles\": the closed form "
                     "(eqs. 11-12) has no load-point drive; use a numerical method (\"cvode-bdf\", ...)");
  sc.tol.rtol = cfg.number("solver.rtol", sc.tol.rtol);
  sc.tol.atol = cfg.number("solver.atol", sc.tol.atol);
  sc.tol.max_steps = cfg.integer("solver.max_steps", sc.tol.max_steps);
  sc.tol.max_time = cfg.number("solver.max_time", sc.tol.max_time);
  sc.tol.jacobian_I_eps = cfg.number("solver.jacobian_I_eps", sc.tol.jacobian_I_eps);
  sc.trajectory = cfg.boolean("output.trajectory", true);
  sc.summary = cfg.boolean("output.summary", true);
  sc.samples = static_cast<std::size_t>(cfg.integer("output.samples", 2001, Range::closed(2, 1e8)));
  limit_output_size(cfg, sc.trajectory ? csv_bytes(static_cast<double>(std::max<long>(long(sc.samples), 50 * sc.events)), 6) : 0.0,
                    "trajectory.csv of output.samples rows");
  cfg.reject_unknown();
  return sc;
}

// A law as JSON: its name and each parameter of its table.
template <class Variant>
nlohmann::json law_json(const Variant& law) {
  nlohmann::json j{{"name", std::string(fr::law_name(law))}};
  fr::for_each_parameter(law, [&](std::string_view n, fr::Dimension, std::string_view, double v) { j[std::string(n)] = v; });
  return j;
}

struct Options {
  std::string scene;
  std::vector<std::string> sets;
  std::string out = "out/slider";
  std::string params;  // --params params.json of the DEM analysis
};

// What every summary records of its inputs: scene, overrides, parameters file, every key used, version.
void add_provenance(nlohmann::json& j, const Options& o, const Config& cfg, const nlohmann::json& law_source) {
  j["scene"] = o.scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.scene);
  j["overrides"] = o.sets;
  if (!o.params.empty()) j["params_file"] = o.params;
  if (!law_source.is_null()) j["law_source"] = law_source;
  j["parameters"] = cfg.used();
  j["gouge_version"] = gouge::version;
  j["git_revision"] = gouge::git_revision;
}

// --params FILE: the law of the file as scene keys. The scene may not set the same keys itself (one source
// only), and it must be physical: c and k enter through tau = c (H/d) sqrt(m/(P d)) and D_c = k H.
ParamsLaw params_law(const Options& o) {
  ParamsLaw pl = read_params_law(o.params);
  const Config scene = Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), {});
  const Config sets = Config::load(std::nullopt, o.sets);
  for (const char* k : {"layer.c", "layer.k", "layer.D_c", "layer.tau", "friction.law", "friction.evolution",
                        "friction.preset", "friction.mu0", "friction.s", "friction.phi", "friction.D_c"}) {
    if (scene.has(k)) throw InputError(std::string("key '") + k + "' is given both by the scene and by --params '" + o.params + "': keep one");
    if (sets.has(k)) throw InputError(std::string("key '") + k + "' is given both by --set and by --params '" + o.params + "': keep one");
  }
  if (!scene.has("block.M") || !scene.has("layer.H"))
    throw InputError("--params needs a physical scene (block.M, block.N, block.stiffness or block.Omega, layer.H, layer.P, "
                     "layer.d, layer.m): c and k enter through tau = c (H/d) sqrt(m/(P d)) and D_c = k H");
  return pl;
}

// The library's parameter errors, formatted from their fields.
template <class F>
void with_slider_errors(F&& f) {
  try {
    f();
  } catch (const sl::InvalidParameter& e) {
    throw from_invalid(e);
  } catch (const sl::SolverFailure& e) {
    throw RunFailure(e.what());
  }
}

// The law of the summary: the steady law (name, parameters) under "law", the evolution law under "evolution_law"
// (name, parameters in the slider's units), and C = Omega tau where the evolution law has a relaxation time.
void add_law(nlohmann::json& j, const Scene& sc) {
  j["law"] = law_json(sc.law.steady);
  j["evolution_law"] = law_json(sc.law.evolution);
  const nlohmann::json& e = j["evolution_law"];
  j["C"] = e.contains("tau") ? e["tau"] : nlohmann::json(nullptr);
  if (sc.preset.size()) j["preset"] = sc.preset;
}

// Driven stick-slip cycles: each slip runs from the static threshold (x = -mu_s, v = 0, mu = mu_s) under the
// evolution law until v = 0 (root finding); the block then sticks while the load point reloads the spring,
// x' = -v0, until -x = mu_s again (at rest the friction is reactive: mu = -x <= mu_s).
void run_cycles(const Options& o, const Config& cfg, const Scene& sc, const nlohmann::json& law_source) {
  struct Event {
    double t_start, t_end, slip, duration, v_max, stress_drop, mu_min;
  };
  std::vector<Event> events;
  std::vector<std::pair<sl::Sample, bool>> rows;  // sample, slipping
  const std::size_t per_event = std::max<std::size_t>(50, sc.samples / static_cast<std::size_t>(sc.events));
  const double mu_s = sc.mu_s;
  bool no_slip = false;
  with_slider_errors([&] {
    fr::visit(
        [&](const auto& law, const auto& evo) {
          using L = std::decay_t<decltype(law)>;
          using E = std::decay_t<decltype(evo)>;
          const sl::DrivenBlock<L, E> d{{evo, mu_s, sc.kappa, law, sc.v_init}, sc.v0};
          double t0 = 0.0;
          for (long k = 0; k < sc.events; ++k) {
            const sl::Result r = sl::solve(d, sc.method, sc.tol);
            if (r.status == sl::Status::no_slip) {
              no_slip = true;
              return;
            }
            if (r.x_stop <= -mu_s)
              throw RunFailure("slider.v0 = " + shortest(sc.v0) + " is too fast for stick-slip: at the stop (s = " +
                               shortest(r.stop_time) + ") the spring force " + shortest(-r.x_stop) +
                               " is not below mu_s = " + shortest(mu_s) + ", so the block would re-slip at once");
            if (r.x_stop >= mu_s)
              throw RunFailure("slider.v0 = " + shortest(sc.v0) + " is too fast for stick-slip: at the stop (s = " +
                               shortest(r.stop_time) + ") the overshoot leaves the spring pushing back with " +
                               shortest(r.x_stop) + " >= mu_s = " + shortest(mu_s) +
                               ", so the block would slip backwards (not modelled); lower slider.v0");
            events.push_back({t0, t0 + r.stop_time, r.slip, r.stop_time, r.v_max, r.x_stop + mu_s, r.mu_min});
            if (sc.trajectory) {
              std::vector<double> times;
              for (std::size_t j = 0; j + 1 < per_event; ++j)
                times.push_back(r.stop_time * static_cast<double>(j) / static_cast<double>(per_event - 1));
              sl::sample_at(d, sc.method, sc.tol, times, [&](const sl::Sample& s) {
                sl::Sample a = s;
                a.t += t0;
                rows.emplace_back(a, true);
              });
              rows.emplace_back(sl::Sample{t0 + r.stop_time, r.x_stop, 0.0, -r.x_stop, law.mu_ss(0.0), r.work}, false);
            }
            t0 += r.stop_time + (r.x_stop + mu_s) / sc.v0;
          }
        },
        sc.law);
  });
  if (no_slip)
    std::cerr << "gouge slider: the block never starts: mu_s = " << shortest(mu_s)
              << " <= mu_ss(0), the friction at rest; zero slip, no events\n";
  OutputSet out(o.out);
  auto& ev = out.open("events.csv");
  ev << "event,t_start,t_end,slip,duration,v_max,stress_drop,mu_min\n";
  for (std::size_t k = 0; k < events.size(); ++k) {
    const auto& e = events[k];
    ev << k << ',' << shortest(e.t_start) << ',' << shortest(e.t_end) << ',' << shortest(e.slip) << ','
       << shortest(e.duration) << ',' << shortest(e.v_max) << ',' << shortest(e.stress_drop) << ',' << shortest(e.mu_min)
       << '\n';
  }
  if (sc.trajectory) {
    auto& os = out.open("trajectory.csv");
    os << "t,x,v,mu,mu_ss,slipping\n";
    for (const auto& [s, slipping] : rows)
      os << shortest(s.t) << ',' << shortest(s.x) << ',' << shortest(s.v) << ',' << shortest(s.mu) << ','
         << shortest(s.mu_ss) << ',' << (slipping ? 1 : 0) << '\n';
  }
  if (sc.summary) {
    nlohmann::json j;
    j["mode"] = "cycles";
    j["status"] = no_slip ? "no_slip" : "cycles";
    if (no_slip) j["status_reason"] = "mu_s <= mu_ss(0): the spring force at rest does not exceed the friction at rest";
    j["events"] = events.size();
    j["v0"] = sc.v0;
    if (!events.empty()) {
      j["slip"] = events[0].slip;
      j["duration"] = events[0].duration;
      j["stress_drop"] = events[0].stress_drop;
      j["recurrence"] = events.size() > 1 ? nlohmann::json(events[1].t_start - events[0].t_start) : nlohmann::json(nullptr);
    } else {
      j["slip"] = 0.0;
    }
    j["mu_s"] = sc.mu_s;
    j["kappa"] = sc.kappa;
    add_law(j, sc);
    j["method"] = std::string(sl::name(sc.method));
    j["rtol"] = sc.tol.rtol;
    j["atol"] = sc.tol.atol;
    j["stick_rule"] = "stick while -x < mu_s (x' = -v0, friction reactive mu = -x); re-slip at -x = mu_s with mu = mu_s";
    j["units"] = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";
    add_provenance(j, o, cfg, law_source);
    out.write_json("summary.json", j);
  }
  out.commit();
}

void run(const Options& o) {
  std::vector<std::string> sets;
  nlohmann::json law_source;
  std::string law_message;
  if (!o.params.empty()) {
    ParamsLaw pl = params_law(o);
    sets = pl.overrides;
    law_source = pl.source;
    law_message = pl.message;
  }
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  Config cfg = Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), sets);
  Scene sc = read_scene(cfg);
  if (!sc.preset.empty())
    law_source = {{"preset", sc.preset},
                  {"why", "friction.preset = \"paper\": Hatano 2009, the length-free law (eq. 8) with c = 1.0 (eq. 6, "
                          "Fig. 3a) and Fig. 4's mu_ss = 0.3 + 0.2 I^0.3 (eq. 14)"}};
  if (!law_message.empty()) std::cout << law_message << "\n";
  if (sc.cycles) {
    if (sc.physical.is_object())
      throw InputError("slider.mode = \"cycles\" takes a dimensionless scene (slider.C, friction.kappa), not block.* / layer.*");
    run_cycles(o, cfg, sc, law_source);
    return;
  }

  std::vector<sl::Sample> samples;
  sl::Result r;
  const auto t0 = std::chrono::steady_clock::now();
  with_slider_errors([&] {
    if (sc.rate_state) {
      auto one = [&](auto evo) {
        const sl::RateStateBlock<decltype(evo)> block{sc.rs, sc.mu_s, sc.v_init, evo};
        r = sl::solve(block, sc.method, sc.tol);
        if (sc.trajectory) {
          const sl::State y0 = block.initial();
          std::vector<double> times;
          if (r.status == sl::Status::stopped)
            for (std::size_t k = 1; k + 1 < sc.samples; ++k)
              times.push_back(r.stop_time * static_cast<double>(k) / static_cast<double>(sc.samples - 1));
          samples.push_back({0.0, y0[sl::ix], y0[sl::iv], block.friction(y0.data()), block.mu_ss(y0.data()), 0.0});
          sl::sample_at(block, sc.method, sc.tol, times, [&](const sl::Sample& s) { samples.push_back(s); });
          if (r.status == sl::Status::stopped)
            samples.push_back({r.stop_time, r.x_stop, sc.v_init, r.mu_stop, sc.rs.mu_ss(sc.v_init), r.work});
        }
      };
      if (sc.evolution == "aging")
        one(fr::Aging{});
      else
        one(fr::Slip{});
    } else {
      fr::visit(
        [&](const auto& law, const auto& evo) {
          const sl::SpringBlock<std::decay_t<decltype(law)>, std::decay_t<decltype(evo)>> block{evo, sc.mu_s, sc.kappa,
                                                                                                 law, sc.v_init};
          if (sc.trajectory) {
            samples.reserve(sc.samples);
            r = sl::solve(block, sc.method, sc.tol, [&](const sl::Sample& s) { samples.push_back(s); }, sc.samples);
          } else {
            r = sl::solve(block, sc.method, sc.tol);
          }
        },
        sc.law);
    }
  });
  const double wall_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string at_rest = sc.rate_state ? "mu_ss(v_init), the steady friction at the creep speed"
                             : sc.v_init == 0.0 ? "mu_ss(0), the friction at rest"
                                                : "mu_ss(kappa v_init), the steady friction at the start speed";
  if (r.status == sl::Status::no_slip)
    std::cerr << "gouge slider: the block never starts: mu_s = " << shortest(sc.mu_s) << " <= " << at_rest
              << "; zero slip (summary.json status \"no_slip\")\n";

  OutputSet out(o.out);
  if (sc.trajectory) {
    auto& os = out.open("trajectory.csv");
    os << "t,x,v,mu,mu_ss\n";
    for (const auto& s : samples)
      os << shortest(s.t) << ',' << shortest(s.x) << ',' << shortest(s.v) << ',' << shortest(s.mu) << ','
         << shortest(s.mu_ss) << '\n';
  }
  if (sc.summary) {
    nlohmann::json j;
    j["mode"] = "single";
    j["evolution"] = sc.evolution;
    j["status"] = r.status == sl::Status::stopped ? "stopped" : "no_slip";
    if (r.status == sl::Status::no_slip)
      j["status_reason"] = "mu_s <= " + at_rest + ": the spring force at the start does not exceed it";
    j["stop_time"] = r.stop_time;
    j["slip"] = r.slip;
    j["v_max"] = r.v_max;
    j["t_v_max"] = r.t_v_max;
    j["v_max_source"] = "root of v' = -x - mu (refined event), not the sample grid";
    j["mu_stop"] = r.mu_stop;
    j["mu_min"] = r.mu_min;
    j["t_mu_min"] = r.t_mu_min;
    j["x0"] = r.x0;
    j["x_stop"] = r.x_stop;
    j["work"] = r.work;
    j["energy_released"] = r.energy_released;
    j["steps"] = r.steps;
    j["failed_steps"] = r.failed_steps;
    j["rhs_evals"] = r.rhs_evals;
    j["jac_evals"] = r.jac_evals;
    j["newton_iters"] = r.newton_iters;
    j["wall_seconds"] = r.wall_seconds;
    j["wall_seconds_with_sampling"] = wall_total;
    j["mu_s"] = sc.mu_s;
    j["kappa"] = sc.kappa;
    j["v_init"] = sc.v_init;
    if (!sc.rate_state) {
      add_law(j, sc);
    } else {
      j["law"] = {{"name", sc.evolution}, {"a", sc.rs.a}, {"b", sc.rs.b}, {"D_c", sc.rs.D_c}, {"V_star", sc.rs.V_star},
                  {"mu_star", sc.rs.mu_star}, {"v_init", sc.v_init},
                  {"form", "mu = a asinh(v/(2 V*) exp((mu* + b ln(V* theta/D_c))/a)); start: creep at v_init with "
                           "mu = mu_s; stop: v falls through v_init"}};
      j["C"] = nullptr;
      j["kappa"] = nullptr;
    }
    j["method"] = std::string(sl::name(sc.method));
    j["rtol"] = sc.tol.rtol;
    j["atol"] = sc.tol.atol;
    j["max_steps"] = sc.tol.max_steps;
    j["max_time"] = sc.tol.max_time;
    j["jacobian_I_eps"] = sc.tol.jacobian_I_eps;
    j["samples"] = sc.trajectory ? static_cast<long>(samples.size()) : 0L;
    j["units"] = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";
    if (!sc.physical.is_null()) {
      nlohmann::json p = sc.physical;
      const double L = p["length_unit_m"], T = p["time_unit_s"];
      p["stop_time_s"] = r.stop_time * T;
      p["slip_m"] = r.slip * L;
      p["v_max_m_per_s"] = r.v_max * L / T;
      j["physical"] = p;
    }
    add_provenance(j, o, cfg, law_source);
    out.write_json("summary.json", j);
  }
  out.commit();
}

}  // namespace

void read_slider_scene(Config& cfg) { read_scene(cfg); }

void add_slider_command(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "slider",
      "One slip of the spring-block (Hatano 2009 eqs. 8-10): x'' = -x - mu, mu' = the evolution law towards "
      "mu_ss(kappa x') (length-free -(mu - mu_ss)/C, slip-controlled, mixed, or rate-and-state), from x = -mu_s "
      "until the block stops. Writes DIR/trajectory.csv and DIR/summary.json (`gouge slider --help` lists every "
      "scene key; friction.preset = \"paper\" is the paper's law).");
  sub->add_option("scene", opts->scene, "scene file (TOML); without it every key takes its default")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", opts->sets, "override a scene key, KEY=VALUE (VALUE in TOML syntax), repeatable")
      ->allow_extra_args(false);
  sub->add_option("--out", opts->out, "output directory (created if missing)")->capture_default_str();
  sub->add_option("--params", opts->params,
                  "params.json of the DEM analysis: builds the law it names (relaxation.model time-controlled, "
                  "slip-controlled or mixed, with c and/or k; legacy files: c, time-controlled) and the power law mu0, "
                  "s, phi, and prints which and why; needs a physical scene that does not set these keys itself")
      ->check(CLI::ExistingFile);
  sub->footer(key_help);
  add_velocity_step_command(*sub);
  sub->callback([opts, sub] {
    if (sub->get_subcommands().empty()) run(*opts);
  });
}

}  // namespace gouge::cli

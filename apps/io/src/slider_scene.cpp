// SPDX-License-Identifier: MIT
// The scene of `gouge slider` and `gouge slider scan` (slider_scene.hpp): keys to the library's structs.
#include "gouge/io/slider_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "gouge/friction/granular.hpp"
#include "gouge_version.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge/io/params.hpp"

namespace gouge::io {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

// Ranges are those of the libraries' validate() (gouge::slider), which checks every value once.
std::string slider_keys_help() {
  return R"(Scene keys (TOML tables; each can also be given as --set KEY=VALUE):
  slider.C               Omega*tau, relaxation time over the spring's time 1/Omega   default 1      > 0
  slider.mu_s            static friction = mu(0); the spring starts at x = -mu_s   default 0.6    >= 0
  slider.v_init          speed at the start, unit N/(M Omega)        default 0 (1e-3 if mu cannot evolve at rest)
  slider.mode            "single" (one slip) | "cycles" (driven stick-slip) | "quasi-static" (below)
                                                                                    default "single"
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
Quasi-static slider (slider.mode = "quasi-static"; no inertia: mu' = k (V_lp(t) - v), v from the law, any units):
  slider.k               spring stiffness over normal load, 1/length                default 1e-3   > 0
  slider.v_init          steady sliding at the start (theta = D_c/v_init)           default 1      > 0
  friction.evolution     "aging" | "slip" (rate-and-state) | "length-free" (eq. 8)  default "aging"
  friction.form          "logarithmic" mu = psi + a ln(v/V*) (rsfmodel) | "regularized" a asinh(v/(2V*) e^(psi/a))
                         psi = mu* + b ln(V* theta/D_c) [+ b2 ln(V* theta2/D_c2)]   default "logarithmic"
  friction.a, .b, .D_c, .V_star, .mu_star                                           default 0.005, 0.01, 10, 1, 0.6
  friction.b2, .D_c2     a second state variable (both given), its law friction.evolution2 (default: the first's)
  length-free: friction.law and its keys, friction.tau (relaxation time, > 0), friction.kappa (I = kappa v, > 0)
  load_point.steps       "t0:V0, t1:V1, ...": V_lp = Vi from ti on (t0 = 0)         default "0:1"
  load_point.table       "t0:V0, t1:V1, ...": V_lp linear between the points (instead of steps)
  load_point.holds       "h1, h2, ...": slide-hold-slide at load_point.V for load_point.slide, hold (V_lp = 0)
                         for each hi, slide again (instead of steps)
  output.t_end           last output time                                           default 40     > 0
  output.dt              output interval                                            default 0.01   > 0
  Writes DIR/trajectory.csv (t,V_lp,load_point,slip,mu,v,theta,theta2) and DIR/summary.json.
Outputs appear only when complete (written as DIR/.NAME.partial, renamed at the end).
Exit codes: 0 done, 2 bad input (key, value, allowed range), 3 solver failure (time reached, method's message).)";
}

namespace {

constexpr std::array<const char*, 4> rate_state_only{"friction.a", "friction.b", "friction.V_star", "friction.mu_star"};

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
  if (k && W)
    throw InputError("keys 'block.stiffness' and 'block.Omega' are both given: give one (Omega = sqrt(stiffness / M))");
  if (!k && !W)
    throw InputError(
        "key 'block.stiffness' (e.g. \"1e4 N/m\") or 'block.Omega' (e.g. \"70 rad/s\") is missing: a physical scene needs "
        "one");
  ph.Omega = W ? *W : std::sqrt(*k / ph.M);
  ph.N = required(cfg, "block.N", newton, "normal load");
  ph.d = required(cfg, "layer.d", metre, "grain diameter");
  ph.m = required(cfg, "layer.m", grain_kg, "grain mass");
  ph.H = cfg.quantity("layer.H", metre, Range::positive());
  ph.record = {{"M_kg", ph.M},
               {"Omega_rad_per_s", ph.Omega},
               {"stiffness_N_per_m", ph.M * ph.Omega * ph.Omega},
               {"N_N", ph.N},
               {"d_m", ph.d},
               {"m_kg", ph.m}};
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

sl::Method read_method(Config& cfg) {
  std::vector<std::string> names;
  for (auto m : sl::all_methods) names.emplace_back(sl::name(m));
  return *sl::parse_method(cfg.choice("solver.method", "cvode-bdf", names));
}

void read_tolerances(Config& cfg, sl::Tolerances& tol, bool spring_block) {
  tol.rtol = cfg.number("solver.rtol", tol.rtol);
  tol.atol = cfg.number("solver.atol", tol.atol);
  tol.max_steps = cfg.integer("solver.max_steps", tol.max_steps);
  if (!spring_block) return;
  tol.max_time = cfg.number("solver.max_time", tol.max_time);
  tol.jacobian_I_eps = cfg.number("solver.jacobian_I_eps", tol.jacobian_I_eps);
}

// "t0:V0, t1:V1, ..." (a load-point history) or "h1, h2" (holds): the numbers, with the key in messages.
std::vector<std::pair<double, double>> read_pairs(const std::string& key, const std::string& text) {
  std::vector<std::pair<double, double>> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      std::size_t n1 = 0, n2 = 0;
      const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
      const double t = std::stod(a, &n1), v = std::stod(b, &n2);
      if (a.find_first_not_of(" \t", n1) != std::string::npos || b.find_first_not_of(" \t", n2) != std::string::npos)
        throw std::invalid_argument("trailing text");
      out.emplace_back(t, v);
    } catch (const std::exception&) {
      throw InputError("key '" + key + "' = \"" + text +
                           "\" is not allowed: allowed \"t0:V0, t1:V1, ...\" (times and "
                           "velocities as numbers; \"" +
                           item + "\" is not)",
                       key, "\"" + text + "\"", "\"t0:V0, t1:V1, ...\" with numbers");
    }
  }
  if (out.empty())
    throw InputError("key '" + key + "' is empty: allowed \"t0:V0, t1:V1, ...\"", key, "\"\"", "\"t0:V0, t1:V1, ...\"");
  return out;
}

std::vector<double> read_list(const std::string& key, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t n = 0;
    try {
      out.push_back(std::stod(item, &n));
    } catch (const std::exception&) {
      n = 0;
    }
    if (n == 0 || item.find_first_not_of(" \t", n) != std::string::npos)
      throw InputError("key '" + key + "' = \"" + text + "\" is not allowed: allowed \"x1, x2, ...\" (numbers; \"" + item +
                       "\" is not)");
  }
  return out;
}

sl::LoadPoint read_load_point(Config& cfg) {
  const bool steps = cfg.has("load_point.steps"), table = cfg.has("load_point.table"), holds = cfg.has("load_point.holds");
  if (steps + table + holds > 1)
    throw InputError("keys 'load_point.steps', 'load_point.table' and 'load_point.holds' are alternatives: give one");
  if (holds) {
    const double V = cfg.number("load_point.V", 1.0, Range::positive());
    const double slide = cfg.number("load_point.slide", 1.0, Range::positive());
    return sl::slide_hold_slide(V, slide, read_list("load_point.holds", *cfg.string("load_point.holds")));
  }
  const std::string key = table ? "load_point.table" : "load_point.steps";
  const auto pairs = read_pairs(key, cfg.string(key, "0:1"));
  sl::LoadPoint lp;
  lp.kind = table ? sl::LoadPoint::Kind::table : sl::LoadPoint::Kind::steps;
  lp.t.clear();
  lp.V.clear();
  for (const auto& [t, V] : pairs) {
    lp.t.push_back(t);
    lp.V.push_back(V);
  }
  return lp;
}

// slider.mode = "quasi-static": the law (rate-and-state with one or two states, or the length-free law), the
// spring, the load point and the output times.
void read_quasi_static(Config& cfg, SliderScene& sc) {
  sc.mode = SliderScene::Mode::quasi_static;
  sl::QuasiStatic& q = sc.quasi_static;
  sc.evolution = cfg.choice("friction.evolution", "aging", {"aging", "slip", "length-free"});
  if (sc.evolution == "length-free") {
    sl::LengthFreeLaw lf;
    lf.steady = read_steady(cfg);
    lf.tau = cfg.number("friction.tau", 1.0);
    lf.kappa = cfg.number("friction.kappa", 1.0);
    q.law = lf;
  } else {
    sl::RateStateLaw rs;
    const std::vector<std::string> forms{std::string(fr::rate_state_form_names[0]),
                                         std::string(fr::rate_state_form_names[1])};
    rs.form = cfg.choice("friction.form", "logarithmic", forms) == "logarithmic" ? fr::RateStateForm::logarithmic
                                                                                 : fr::RateStateForm::regularized;
    rs.a = cfg.number("friction.a", rs.a);
    rs.mu_star = cfg.number("friction.mu_star", rs.mu_star);
    rs.V_star = cfg.number("friction.V_star", rs.V_star);
    rs.states[0].law = *fr::make_state_evolution(sc.evolution);
    rs.states[0].b = cfg.number("friction.b", rs.states[0].b);
    rs.states[0].D_c = cfg.number("friction.D_c", rs.states[0].D_c);
    if (cfg.has("friction.b2") || cfg.has("friction.D_c2") || cfg.has("friction.evolution2")) {
      sl::StateVariable s2;
      s2.law = *fr::make_state_evolution(cfg.choice("friction.evolution2", sc.evolution, {"aging", "slip"}));
      const auto b2 = cfg.number("friction.b2");
      const auto D2 = cfg.number("friction.D_c2");
      if (!b2 || !D2)
        throw InputError("keys 'friction.b2' and 'friction.D_c2' go together: a second state variable needs both");
      s2.b = *b2;
      s2.D_c = *D2;
      rs.states.push_back(s2);
    }
    q.law = rs;
  }
  q.k = cfg.number("slider.k", q.k);
  q.v_init = cfg.number("slider.v_init", q.v_init);
  q.load = read_load_point(cfg);
  sc.method = read_method(cfg);
  read_tolerances(cfg, sc.tol, false);
  const double t_end = cfg.number("output.t_end", 40.0, Range::positive());
  const double dt = cfg.number("output.dt", 0.01, Range::positive());
  if (t_end / dt > 1e7)
    throw InputError("keys 'output.t_end' / 'output.dt' = " + shortest(t_end / dt) + " rows is not allowed: allowed <= 1e7");
  sc.times = sl::uniform_times(t_end, dt);
  sc.trajectory = cfg.boolean("output.trajectory", true);
  sc.summary = cfg.boolean("output.summary", true);
  cfg.reject_unknown();
}

}  // namespace

SliderScene read_slider_scene(Config& cfg) {
  SliderScene sc;
  const std::string mode = cfg.choice("slider.mode", "single", {"single", "cycles", "quasi-static"});
  if (mode == "quasi-static") {
    read_quasi_static(cfg, sc);
    return sc;
  }
  sc.mode = mode == "cycles" ? SliderScene::Mode::cycles : SliderScene::Mode::single;
  const bool cycles = sc.mode == SliderScene::Mode::cycles;
  sc.preset = cfg.choice("friction.preset", "", {"", "paper"});
  if (!sc.preset.empty()) check_preset(cfg, sc.preset);
  sc.evolution = sc.preset.empty() ? cfg.choice("friction.evolution", "length-free", fr::evolution_names()) : "length-free";
  sc.rate_state = fr::make_state_evolution(sc.evolution).has_value();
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
      if (cfg.has(k)) throw InputError(std::string("key '") + k + "' needs friction.evolution = \"aging\" or \"slip\"");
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
  if (cycles) {
    sc.v0 = cfg.number("slider.v0", 0.01, Range::positive());
    sc.events = cfg.integer("slider.events", 10, Range::closed(1, 1e6));
  } else {
    for (const char* k : {"slider.v0", "slider.events"})
      if (cfg.has(k)) throw InputError(std::string("key '") + k + "' needs slider.mode = \"cycles\"");
  }
  sc.method = read_method(cfg);
  if (sc.rate_state && cycles)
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
  if (cycles && sc.method == sl::Method::analytic)
    throw InputError(
        "key 'solver.method' = \"analytic\" is not allowed with slider.mode = \"cycles\": the closed form "
        "(eqs. 11-12) has no load-point drive; use a numerical method (\"cvode-bdf\", ...)");
  read_tolerances(cfg, sc.tol, true);
  sc.trajectory = cfg.boolean("output.trajectory", true);
  sc.summary = cfg.boolean("output.summary", true);
  sc.samples = static_cast<std::size_t>(cfg.integer("output.samples", 2001, Range::closed(2, 1e8)));
  const double rows = static_cast<double>(std::max<long>(static_cast<long>(sc.samples), cycles ? 50 * sc.events : 0));
  limit_output_size(cfg, sc.trajectory ? csv_bytes(rows, 6) : 0.0, "trajectory.csv of output.samples rows");
  cfg.reject_unknown();
  return sc;
}

namespace {
// A law as JSON: its name and each parameter of its table.
template <class Variant>
nlohmann::json law_json(const Variant& law) {
  nlohmann::json j{{"name", std::string(fr::law_name(law))}};
  fr::for_each_parameter(law, [&](std::string_view n, fr::Dimension, std::string_view, double v) { j[std::string(n)] = v; });
  return j;
}
}  // namespace

// What every summary records of its inputs: scene, overrides, parameters file, every key used, version.
void add_provenance(nlohmann::json& j, const SliderInputs& o, const Config& cfg, const nlohmann::json& law_source) {
  j["scene"] = o.scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.scene);
  j["overrides"] = o.sets;
  if (!o.params.empty()) j["params_file"] = o.params;
  if (!law_source.is_null()) j["law_source"] = law_source;
  j["parameters"] = cfg.used();
  j["gouge_version"] = gouge::version;
  j["git_revision"] = gouge::git_revision;
}

namespace {
// --params FILE: the law of the file as scene keys. The scene may not set the same keys itself (one source
// only), and it must be physical: c and k enter through tau = c (H/d) sqrt(m/(P d)) and D_c = k H.
ParamsLaw params_law(const SliderInputs& o) {
  ParamsLaw pl = read_params_law(o.params);
  const Config scene = Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), {});
  const Config sets = Config::load(std::nullopt, o.sets);
  for (const char* k : {"layer.c", "layer.k", "layer.D_c", "layer.tau", "friction.law", "friction.evolution",
                        "friction.preset", "friction.mu0", "friction.s", "friction.phi", "friction.D_c"}) {
    if (scene.has(k))
      throw InputError(std::string("key '") + k + "' is given both by the scene and by --params '" + o.params +
                       "': keep one");
    if (sets.has(k))
      throw InputError(std::string("key '") + k + "' is given both by --set and by --params '" + o.params + "': keep one");
  }
  if (!scene.has("block.M") || !scene.has("layer.H"))
    throw InputError(
        "--params needs a physical scene (block.M, block.N, block.stiffness or block.Omega, layer.H, layer.P, "
        "layer.d, layer.m): c and k enter through tau = c (H/d) sqrt(m/(P d)) and D_c = k H");
  return pl;
}

}  // namespace

Config load_slider_config(const SliderInputs& o, const std::vector<std::string>& extra_sets, nlohmann::json& law_source,
                          std::string& message) {
  std::vector<std::string> sets;
  if (!o.params.empty()) {
    ParamsLaw pl = params_law(o);
    sets = pl.overrides;
    law_source = pl.source;
    message = pl.message;
  }
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
  return Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), sets);
}

// The law of the summary: the steady law (name, parameters) under "law", the evolution law under "evolution_law"
// (name, parameters in the slider's units), and C = Omega tau where the evolution law has a relaxation time.
void add_law(nlohmann::json& j, const SliderScene& sc) {
  j["law"] = law_json(sc.law.steady);
  j["evolution_law"] = law_json(sc.law.evolution);
  const nlohmann::json& e = j["evolution_law"];
  j["C"] = e.contains("tau") ? e["tau"] : nlohmann::json(nullptr);
  if (sc.preset.size()) j["preset"] = sc.preset;
}

void add_result(nlohmann::json& j, const sl::Result& r) {
  j["status"] = std::string(sl::status_name(r.status));
  for (const auto& f : sl::result_fields) {
    const double v = f.value(r);
    if (f.name == "steps" || f.name == "failed_steps" || f.name == "rhs_evals" || f.name == "jac_evals" ||
        f.name == "newton_iters")
      j[std::string(f.name)] = static_cast<long>(v);
    else
      j[std::string(f.name)] = v;
  }
}

}  // namespace gouge::io

// SPDX-License-Identifier: MIT
// `gouge slider`: one slip of the spring-block (Hatano 2009 eq. 14) from a scene; trajectory.csv and summary.json.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "config.hpp"
#include "errors.hpp"
#include "gouge/friction/granular.hpp"
#include "gouge/slider/slider.hpp"
#include "gouge_version.hpp"
#include "output.hpp"
#include "slider_vstep.hpp"

namespace gouge::cli {

namespace {

namespace fr = gouge::friction;
namespace sl = gouge::slider;
using Law = std::variant<fr::Constant, fr::Power, fr::Midi>;

// The key table of `gouge slider --help` (CLI11 footer). Keep in step with read_scene() and docs/slider.md.
constexpr const char* key_help = R"(Scene keys (TOML tables; each can also be given as --set KEY=VALUE):
  slider.C               Omega*tau, relaxation time over the spring's time 1/Omega   default 1      > 0
  slider.mu_s            static friction = mu(0); the spring starts at x = -mu_s   default 0.6    >= 0
  slider.mode            "single" (one slip) | "cycles" (driven stick-slip)         default "single"
  slider.v0              cycles: load-point velocity, x' = v - v0                   default 0.01   > 0
  slider.events          cycles: slip events to run (DIR/events.csv)                default 10     >= 1
  friction.law           "constant" | "power" | "midi"                              default "constant"
  friction.mu_d          constant law: mu_ss = mu_d                                 default 0.3    >= 0
  friction.mu0           power law mu_ss = mu0 + s I^phi (eq. 15): mu0              default 0.3    >= 0
  friction.s             power law: prefactor s                                     default 0.2    >= 0
  friction.phi           power law: exponent phi                                    default 0.3    > 0
  friction.mu_1          midi law mu_1 + (mu_2 - mu_1) I/(I + I0): mu_1             default 0.38   >= 0
  friction.mu_2          midi law: mu_2                                             default 0.64   >= mu_1
  friction.I0            midi law: I0                                               default 0.279  > 0
  friction.kappa         I = kappa v, kappa = sqrt(N m/d)/(M Omega)                 default 1      > 0
  friction.evolution     "length-free" (the laws above) | "aging" | "slip"          default "length-free"
  rate-and-state (aging: theta' = 1 - v theta/D_c; slip: theta' = -(v theta/D_c) ln(v theta/D_c)),
  mu = a asinh(v/(2 V*) exp((mu* + b ln(V* theta/D_c))/a)); replaces slider.C, friction.law, friction.kappa:
  friction.a             direct effect                                              default 0.01   > 0
  friction.b             evolution effect                                           default 0.015  >= 0
  friction.D_c           characteristic slip, unit N/(M Omega^2)                    default 1e-3   > 0
  friction.V_star        reference velocity V*, unit N/(M Omega)                    default 1      > 0
  friction.mu_star       mu at steady sliding at V*                                 default 0.6
  slider.v_init          creep speed at the start (mu = mu_s there) and the stop    default 1e-3   > 0
  solver.method          "analytic" (constant law only, eqs. 11-12) | "cvode-bdf" | "cvode-adams" |
                         "gsl-rk8pd" | "gsl-rkf45" | "gsl-msbdf"                    default "cvode-bdf"
  solver.rtol            relative tolerance                                         default 1e-8   in (0, 1)
  solver.atol            absolute tolerance                                         default 1e-12  > 0
  solver.max_steps       accepted steps allowed (else exit 3)                       default 1000000 >= 1
  solver.max_time        give up (exit 3) if not stopped by s = max_time            default 1000   > 0
  solver.jacobian_I_eps  Jacobian takes dmu_ss/dI at max(I, I_eps): bounds I^phi's
                         infinite slope at I = 0 (the rhs stays exact)              default 1e-6   >= 0
  output.trajectory      write DIR/trajectory.csv (t,x,v,mu,mu_ss)                  default true
  output.summary         write DIR/summary.json                                     default true
  output.samples         trajectory rows, uniform in s from 0 to the stop          default 2001   >= 2
Physical scene (instead of slider.C and friction.kappa; SI units written out, e.g. M = "2 kg"):
  block.M                block mass                        "kg" "g"                               > 0
  block.stiffness        spring stiffness M Omega^2        "N/m" "kN/m" "MN/m"   (or block.Omega)  > 0
  block.Omega            spring angular frequency          "rad/s" "1/s"         (or block.stiffness) > 0
  block.N                normal load                       "N" "kN" "MN"                          > 0
  layer.d                grain diameter                    "m" "mm" "um"                          > 0
  layer.m                grain mass                        "kg" "g" "mg"                          > 0
  layer.tau              relaxation time                   "s" "ms" "us"   (or layer.H and layer.P) > 0
  layer.H                layer thickness (tau = c (H/d) sqrt(m/(P d)), eq. 7)  "m" "cm" "mm" "um"  > 0
  layer.P                pressure on the layer             "Pa" "kPa" "MPa" "GPa"                 > 0
  layer.c                the number c of eq. 7 (plain number)              default 1 (paper: 1.0 +- 0.1) > 0
  C = Omega tau and kappa = sqrt(N m/d)/(M Omega) are derived and reported in summary.json.
Outputs appear only when complete (written as DIR/.NAME.partial, renamed at the end).
Exit codes: 0 done, 2 bad input (key, value, allowed range), 3 solver failure (time reached, method's message).)";

struct Scene {
  sl::SpringBlock<fr::Constant> block;  // C, mu_s, kappa (law filled from `law`)
  Law law;
  sl::Method method = sl::Method::cvode_bdf;
  sl::Tolerances tol;
  bool trajectory = true, summary = true;
  std::size_t samples = 2001;
  bool cycles = false;
  std::string evolution = "length-free";
  fr::RateStateParams rs{0.01, 0.015, 1e-3, 1.0, 0.6};
  double v_init = 1e-3;
  double v0 = 0.0;
  long events = 0;
  nlohmann::json physical;  // empty unless the scene is physical
};

const std::map<std::string, std::vector<std::string>> law_keys{
    {"constant", {"mu_d"}}, {"power", {"mu0", "s", "phi"}}, {"midi", {"mu_1", "mu_2", "I0"}}};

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

void read_physical(Config& cfg, Scene& sc) {
  forbid_with_physical(cfg, "slider.C");
  forbid_with_physical(cfg, "friction.kappa");
  const std::map<std::string, double> kg{{"kg", 1.0}, {"g", 1e-3}}, grain_kg{{"kg", 1.0}, {"g", 1e-3}, {"mg", 1e-6}},
      newton{{"N", 1.0}, {"kN", 1e3}, {"MN", 1e6}}, stiff{{"N/m", 1.0}, {"kN/m", 1e3}, {"MN/m", 1e6}},
      omega{{"rad/s", 1.0}, {"1/s", 1.0}}, metre{{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}},
      second{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}}, pascal{{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}};
  const double M = required(cfg, "block.M", kg, "block mass");
  const auto k = cfg.quantity("block.stiffness", stiff, Range::positive());
  const auto W = cfg.quantity("block.Omega", omega, Range::positive());
  if (k && W) throw InputError("keys 'block.stiffness' and 'block.Omega' are both given: give one (Omega = sqrt(stiffness / M))");
  if (!k && !W)
    throw InputError("key 'block.stiffness' (e.g. \"1e4 N/m\") or 'block.Omega' (e.g. \"70 rad/s\") is missing: a physical scene needs one");
  const double Omega = W ? *W : std::sqrt(*k / M);
  const double N = required(cfg, "block.N", newton, "normal load");
  const double d = required(cfg, "layer.d", metre, "grain diameter");
  const double m = required(cfg, "layer.m", grain_kg, "grain mass");
  const auto tau_given = cfg.quantity("layer.tau", second, Range::positive());
  double tau = 0.0;
  nlohmann::json layer;
  if (tau_given) {
    for (const char* key : {"layer.H", "layer.P", "layer.c"})
      if (cfg.has(key))
        throw InputError(std::string("key '") + key + "' cannot be given with 'layer.tau': tau is given directly");
    tau = *tau_given;
    layer["tau_source"] = "layer.tau";
  } else {
    const double H = required(cfg, "layer.H", metre, "layer thickness (or layer.tau)");
    const double P = required(cfg, "layer.P", pascal, "pressure on the layer (or layer.tau)");
    const double c = cfg.number("layer.c", 1.0, Range::positive());
    tau = fr::relaxation_time(c, H, d, m, P);
    layer["tau_source"] = "eq. 7: tau = c (H/d) sqrt(m/(P d))";
  }
  const fr::SliderNumbers n = fr::slider_numbers(M, Omega, N, tau, m, d);
  sc.block.evolution.tau = n.C;
  sc.block.kappa = n.kappa;
  sc.physical = {{"M_kg", M},
                 {"Omega_rad_per_s", Omega},
                 {"stiffness_N_per_m", M * Omega * Omega},
                 {"N_N", N},
                 {"d_m", d},
                 {"m_kg", m},
                 {"tau_s", tau},
                 {"tau_source", layer["tau_source"]},
                 {"C", n.C},
                 {"kappa", n.kappa},
                 {"length_unit_m", n.length_unit},
                 {"time_unit_s", n.time_unit}};
}

Scene read_scene(Config& cfg) {
  Scene sc;
  sc.evolution = cfg.choice("friction.evolution", "length-free", {"length-free", "aging", "slip"});
  const bool rs = sc.evolution != "length-free";
  if (rs) {
    for (const char* k : {"slider.C", "friction.kappa", "friction.law", "block", "layer", "solver.jacobian_I_eps"})
      if (cfg.has(k))
        throw InputError(std::string("key '") + k + "' is not a parameter of friction.evolution = \"" + sc.evolution +
                         "\" (rate-and-state takes friction.a, friction.b, friction.D_c, friction.V_star, "
                         "friction.mu_star and slider.v_init)");
    sc.rs.a = cfg.number("friction.a", 0.01, Range::positive());
    sc.rs.b = cfg.number("friction.b", 0.015, Range::non_negative());
    sc.rs.D_c = cfg.number("friction.D_c", 1e-3, Range::positive());
    sc.rs.V_star = cfg.number("friction.V_star", 1.0, Range::positive());
    sc.rs.mu_star = cfg.number("friction.mu_star", 0.6);
    sc.v_init = cfg.number("slider.v_init", 1e-3, Range::positive());
  } else {
    for (const char* k : {"friction.a", "friction.b", "friction.D_c", "friction.V_star", "friction.mu_star", "slider.v_init"})
      if (cfg.has(k))
        throw InputError(std::string("key '") + k + "' needs friction.evolution = \"aging\" or \"slip\"");
  }
  const bool physical = !rs && (cfg.has("block") || cfg.has("layer"));
  if (physical) {
    read_physical(cfg, sc);
  } else if (!rs) {
    sc.block.evolution.tau = cfg.number("slider.C", 1.0, Range::positive());
    sc.block.kappa = cfg.number("friction.kappa", 1.0, Range::positive());
  }
  sc.block.mu_s = cfg.number("slider.mu_s", 0.6, Range::non_negative());
  sc.cycles = cfg.choice("slider.mode", "single", {"single", "cycles"}) == "cycles";
  if (sc.cycles) {
    sc.v0 = cfg.number("slider.v0", 0.01, Range::positive());
    sc.events = cfg.integer("slider.events", 10, Range::closed(1, 1e6));
  } else {
    for (const char* k : {"slider.v0", "slider.events"})
      if (cfg.has(k)) throw InputError(std::string("key '") + k + "' needs slider.mode = \"cycles\"");
  }
  const std::string law = rs ? std::string("constant") : cfg.choice("friction.law", "constant", {"constant", "power", "midi"});
  for (const auto& [other, keys] : law_keys) {
    if (other == law) continue;
    for (const auto& k : keys) {
      const auto& own = law_keys.at(law);
      if (std::find(own.begin(), own.end(), k) == own.end() && cfg.has("friction." + k))
        throw InputError("key 'friction." + k + "' is not a parameter of friction.law = \"" + law + "\" (it belongs to \"" +
                         other + "\")");
    }
  }
  if (rs) {
  } else if (law == "constant") {
    sc.law = fr::Constant{cfg.number("friction.mu_d", 0.3, Range::non_negative())};
  } else if (law == "power") {
    fr::Power p;
    p.mu0 = cfg.number("friction.mu0", 0.3, Range::non_negative());
    p.s = cfg.number("friction.s", 0.2, Range::non_negative());
    p.phi = cfg.number("friction.phi", 0.3, Range::positive());
    sc.law = p;
  } else {
    fr::Midi p;
    p.mu_1 = cfg.number("friction.mu_1", 0.38, Range::non_negative());
    p.mu_2 = cfg.number("friction.mu_2", 0.64, Range::at_least(p.mu_1));
    p.I0 = cfg.number("friction.I0", 0.279, Range::positive());
    sc.law = p;
  }
  std::vector<std::string> names;
  for (auto m : sl::all_methods) names.emplace_back(sl::name(m));
  const std::string method = cfg.choice("solver.method", "cvode-bdf", names);
  sc.method = *sl::parse_method(method);
  if (rs && sc.cycles)
    throw InputError("key 'slider.mode' = \"cycles\" is not allowed with friction.evolution = \"" + sc.evolution +
                     "\": driven cycles run on the length-free law only");
  if (rs && sc.method == sl::Method::analytic)
    throw InputError("key 'solver.method' = \"analytic\" is not allowed with friction.evolution = \"" + sc.evolution +
                     "\": the closed form (eqs. 11-12) needs the length-free law with friction.law = \"constant\"");
  if (sc.method == sl::Method::analytic && law != "constant")
    throw InputError("key 'solver.method' = \"analytic\" is not allowed with friction.law = \"" + law +
                     "\": the closed form (eqs. 11-12) needs friction.law = \"constant\"; use one of the numerical methods "
                     "(\"cvode-bdf\", \"cvode-adams\", \"gsl-rk8pd\", \"gsl-rkf45\", \"gsl-msbdf\")");
  if (sc.cycles && sc.method == sl::Method::analytic)
    throw InputError("key 'solver.method' = \"analytic\" is not allowed with slider.mode = \"cycles\": the closed form "
                     "(eqs. 11-12) has no load-point drive; use a numerical method (\"cvode-bdf\", ...)");
  sc.tol.rtol = cfg.number("solver.rtol", 1e-8, Range::open(0.0, 1.0));
  sc.tol.atol = cfg.number("solver.atol", 1e-12, Range::positive());
  sc.tol.max_steps = cfg.integer("solver.max_steps", 1'000'000, Range::at_least(1));
  sc.tol.max_time = cfg.number("solver.max_time", 1e3, Range::positive());
  sc.tol.jacobian_I_eps = cfg.number("solver.jacobian_I_eps", 1e-6, Range::non_negative());
  sc.trajectory = cfg.boolean("output.trajectory", true);
  sc.summary = cfg.boolean("output.summary", true);
  sc.samples = static_cast<std::size_t>(cfg.integer("output.samples", 2001, Range::closed(2, 1e8)));
  cfg.reject_unknown();
  return sc;
}

nlohmann::json law_json(const Law& law) {
  return std::visit(
      [](const auto& l) -> nlohmann::json {
        using L = std::decay_t<decltype(l)>;
        nlohmann::json j{{"name", std::string(L::name)}};
        if constexpr (std::is_same_v<L, fr::Constant>) j["mu_d"] = l.mu_d;
        if constexpr (std::is_same_v<L, fr::Power>) j.update({{"mu0", l.mu0}, {"s", l.s}, {"phi", l.phi}});
        if constexpr (std::is_same_v<L, fr::Midi>) j.update({{"mu_1", l.mu_1}, {"mu_2", l.mu_2}, {"I0", l.I0}});
        return j;
      },
      law);
}

// The shortest decimal that reads back to the same double.
std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

struct Options {
  std::string scene;
  std::vector<std::string> sets;
  std::string out = "out/slider";
  std::string params;  // --params params.json from `gouge fit`
};

// What every summary records of its inputs: scene, overrides, parameters file, every key used, version.
void add_provenance(nlohmann::json& j, const Options& o, const Config& cfg) {
  j["scene"] = o.scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.scene);
  j["overrides"] = o.sets;
  if (!o.params.empty()) j["params_file"] = o.params;
  j["parameters"] = cfg.used();
  j["gouge_version"] = gouge::version;
  j["git_revision"] = gouge::git_revision;
}

// --params FILE: the fitted c, mu0, s, phi of `gouge fit` become layer.c and the power law. They are
// refused if missing or ill-determined, and if the scene sets the same keys itself (one source only).
std::vector<std::string> params_overrides(const Options& o) {
  std::ifstream is(o.params);
  if (!is) throw InputError("--params '" + o.params + "' cannot be read");
  nlohmann::json p;
  try {
    p = nlohmann::json::parse(is);
  } catch (const std::exception& e) {
    throw InputError("--params '" + o.params + "' is not JSON: " + e.what());
  }
  for (const char* k : {"c", "mu0", "s", "phi"})
    if (!p.contains(k) || !p[k].is_number())
      throw InputError("--params '" + o.params + "': key '" + k + "' is missing or null (a gouge fit params.json has c, mu0, s, phi)");
  if (p.contains("power_fit") && p["power_fit"].value("well_determined", true) == false)
    throw InputError("--params '" + o.params + "': the mu_ss(I) power-law fit is not well determined (power_fit.well_determined = false: mu0 = " +
                     std::to_string(p["mu0"].get<double>()) + ", s = " + std::to_string(p["s"].get<double>()) +
                     ", phi = " + std::to_string(p["phi"].get<double>()) + "); give friction.* in the scene instead");
  if (!(p["c"].get<double>() > 0.0) || !(p["phi"].get<double>() > 0.0))
    throw InputError("--params '" + o.params + "': c = " + std::to_string(p["c"].get<double>()) + " and phi = " +
                     std::to_string(p["phi"].get<double>()) + " must both be > 0");
  Config scene = Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), {});
  for (const char* k : {"layer.c", "friction.law", "friction.mu0", "friction.s", "friction.phi"})
    if (scene.has(k)) throw InputError(std::string("key '") + k + "' is given both by the scene and by --params '" + o.params + "': keep one");
  if (!scene.has("block.M") || !scene.has("layer.H"))
    throw InputError("--params needs a physical scene (block.M, block.N, block.stiffness or block.Omega, layer.H, layer.P, layer.d, layer.m): c enters through tau = c (H/d) sqrt(m/(P d))");
  auto num = [&](const char* k) {
    std::ostringstream os;
    os.precision(17);
    os << p[k].get<double>();
    return os.str();
  };
  return {std::string("layer.c=") + num("c"), "friction.law=\"power\"", std::string("friction.mu0=") + num("mu0"),
          std::string("friction.s=") + num("s"), std::string("friction.phi=") + num("phi")};
}

// Driven stick-slip cycles: each slip runs from the static threshold (x = -mu_s, v = 0, mu = mu_s) under the
// evolution law until v = 0 (root finding); the block then sticks while the load point reloads the spring,
// x' = -v0, until -x = mu_s again (at rest the friction is reactive: mu = -x <= mu_s).
void run_cycles(const Options& o, const Config& cfg, const Scene& sc) {
  struct Event {
    double t_start, t_end, slip, duration, v_max, stress_drop, mu_min;
  };
  std::vector<Event> events;
  std::vector<std::pair<sl::Sample, bool>> rows;  // sample, slipping
  const std::size_t per_event = std::max<std::size_t>(50, sc.samples / static_cast<std::size_t>(sc.events));
  const double mu_s = sc.block.mu_s;
  bool no_slip = false;
  try {
    std::visit(
        [&](const auto& law) {
          using L = std::decay_t<decltype(law)>;
          const sl::DrivenBlock<L> d{{sc.block.evolution.tau, mu_s, sc.block.kappa, law}, sc.v0};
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
  } catch (const sl::InvalidParameter& e) {
    throw InputError(std::string("key ") + e.what());
  } catch (const sl::SolverFailure& e) {
    throw RunFailure(e.what());
  }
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
    j["C"] = sc.block.evolution.tau;
    j["mu_s"] = sc.block.mu_s;
    j["kappa"] = sc.block.kappa;
    j["law"] = law_json(sc.law);
    j["method"] = std::string(sl::name(sc.method));
    j["rtol"] = sc.tol.rtol;
    j["atol"] = sc.tol.atol;
    j["stick_rule"] = "stick while -x < mu_s (x' = -v0, friction reactive mu = -x); re-slip at -x = mu_s with mu = mu_s";
    j["units"] = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";
    add_provenance(j, o, cfg);
    out.write_json("summary.json", j);
  }
  out.commit();
}

void run(const Options& o) {
  std::vector<std::string> sets = o.params.empty() ? std::vector<std::string>{} : params_overrides(o);
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  Config cfg = Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), sets);
  Scene sc = read_scene(cfg);
  if (sc.cycles) {
    if (sc.physical.is_object())
      throw InputError("slider.mode = \"cycles\" takes a dimensionless scene (slider.C, friction.kappa), not block.* / layer.*");
    run_cycles(o, cfg, sc);
    return;
  }

  std::vector<sl::Sample> samples;
  sl::Result r;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (sc.evolution != "length-free") {
      auto one = [&](auto evo) {
        const sl::RateStateBlock<decltype(evo)> block{sc.rs, sc.block.mu_s, sc.v_init, evo};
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
    } else
    std::visit(
        [&](const auto& law) {
          const sl::SpringBlock<std::decay_t<decltype(law)>> block{sc.block.evolution.tau, sc.block.mu_s, sc.block.kappa, law};
          if (sc.trajectory) {
            samples.reserve(sc.samples);
            r = sl::solve(block, sc.method, sc.tol, [&](const sl::Sample& s) { samples.push_back(s); }, sc.samples);
          } else {
            r = sl::solve(block, sc.method, sc.tol);
          }
        },
        sc.law);
  } catch (const sl::InvalidParameter& e) {
    throw InputError(std::string("key ") + e.what());
  } catch (const sl::SolverFailure& e) {
    throw RunFailure(e.what());
  }
  const double wall_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string at_rest = sc.evolution == "length-free" ? "mu_ss(0), the friction at rest"
                                                             : "mu_ss(v_init), the steady friction at the creep speed";
  if (r.status == sl::Status::no_slip)
    std::cerr << "gouge slider: the block never starts: mu_s = " << shortest(sc.block.mu_s) << " <= " << at_rest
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
    j["C"] = sc.block.evolution.tau;
    j["mu_s"] = sc.block.mu_s;
    j["kappa"] = sc.block.kappa;
    if (sc.evolution == "length-free") {
      j["law"] = law_json(sc.law);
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
    add_provenance(j, o, cfg);
    out.write_json("summary.json", j);
  }
  out.commit();
}

}  // namespace

void add_slider_command(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "slider",
      "One slip of the spring-block on the length-free law (Hatano 2009 eq. 14): x'' = -x - mu, "
      "mu' = -(mu - mu_ss(kappa x'))/C, from x = -mu_s at rest until the block stops. Writes DIR/trajectory.csv "
      "and DIR/summary.json (`gouge slider --help` lists every scene key).");
  sub->add_option("scene", opts->scene, "scene file (TOML); without it every key takes its default")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", opts->sets, "override a scene key, KEY=VALUE (VALUE in TOML syntax), repeatable")
      ->allow_extra_args(false);
  sub->add_option("--out", opts->out, "output directory (created if missing)")->capture_default_str();
  sub->add_option("--params", opts->params,
                  "params.json of `gouge fit`: takes c (into layer.c) and mu0, s, phi (the power law) from it; needs a "
                  "physical scene that does not set these keys itself")
      ->check(CLI::ExistingFile);
  sub->footer(key_help);
  add_velocity_step_command(*sub);
  sub->callback([opts, sub] {
    if (sub->get_subcommands().empty()) run(*opts);
  });
}

}  // namespace gouge::cli

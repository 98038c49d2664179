// SPDX-License-Identifier: MIT
// The scene and outputs of `gouge slider velocity-step` (slider_velocity_step.hpp).
#include "gouge/io/slider_velocity_step.hpp"

#include "gouge/friction/any_law.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge/slider/spring_block.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

std::string velocity_step_keys_help() {
  return R"(Scene keys (TOML tables, or --set KEY=VALUE):
  friction.evolution  "length-free" | "slip-controlled" | "mixed" | "aging" | "slip"   default "length-free"
  laws of mu: mu' = rate(mu, mu_ss(kappa V), V) towards the power law mu_ss = mu0 + s I^phi:
    length-free mu' = -(mu - mu_ss)/tau, slip-controlled -(V/D_c)(mu - mu_ss), mixed -(V/(D_c + V tau))(mu - mu_ss)
  friction.tau        relaxation time (length-free, mixed)                 default 1      > 0 (mixed >= 0)
  friction.D_c        relaxation slip (slip-controlled, mixed; aging, slip) default 1     > 0 (mixed >= 0)
  friction.mu0, friction.s, friction.phi, friction.kappa                   default 0.3, 0.2, 0.3, 1
  aging / slip: mu = a asinh(V/(2 V*) exp((mu* + b ln(V* theta/D_c))/a)) (regularized rate-and-state)
  friction.a          direct effect                                        default 0.01   > 0
  friction.b          evolution effect                                     default 0.015  >= 0
  friction.V_star     reference slip rate V*                               default 1      > 0
  friction.mu_star    mu at steady sliding at V*                           default 0.6
  step.ratio          V2 / V1 (the step)                                   default 10     > 0, != 1
  step.V2_min         smallest V2 of the sweep                             default 0.01   > 0
  step.V2_max         largest V2 of the sweep                              default 100    >= V2_min
  step.points         V2 values, log-spaced                                default 9      >= 1
  step.samples        points of each relaxation curve fitted               default 400    >= 10
--compare runs every evolution law (each with the keys above) into one table.
Writes DIR/velocity_step.csv (evolution,V1,V2,D_fit,D_fit_err,D_expected,D_fit_over_expected,r_squared)
and DIR/relaxation.csv (evolution,V2,slip,t,mu), DIR/velocity_step.json (every key used, --compare, version and
git revision), DIR/velocity_step.png if --plot.)";
}

namespace {

// One law's parameters from friction.NAME; the ranges of a law of mu are checked by validate_law (gouge::slider).
sl::StepLaw read_law(Config& cfg, const std::string& which) {
  if (auto evo = fr::make_law<fr::AnyEvolution>(which)) {
    sl::MuRelaxation s;
    s.evolution = *evo;
    fr::for_each_parameter(s.evolution, [&](std::string_view n, fr::Dimension, std::string_view, double& v) {
      v = cfg.number("friction." + std::string(n), v);
    });
    s.steady.mu0 = cfg.number("friction.mu0", s.steady.mu0);
    s.steady.s = cfg.number("friction.s", s.steady.s);
    s.steady.phi = cfg.number("friction.phi", s.steady.phi);
    s.kappa = cfg.number("friction.kappa", s.kappa, Range::positive());
    try {
      sl::validate_law(s.steady);
      std::visit([](const auto& e) { sl::validate_law(e); }, s.evolution);
    } catch (const sl::InvalidParameter& e) {
      // validate_law names the slider's keys (slider.C for tau); here tau is friction.tau.
      throw from_invalid(e, [](const std::string& f) { return f == "slider.C" ? std::string("friction.tau") : f; });
    }
    return s;
  }
  sl::RateStateRelaxation s;
  s.p.a = cfg.number("friction.a", 0.01, Range::positive());
  s.p.b = cfg.number("friction.b", 0.015, Range::non_negative());
  s.p.D_c = cfg.number("friction.D_c", 1.0, Range::positive());
  s.p.V_star = cfg.number("friction.V_star", 1.0, Range::positive());
  s.p.mu_star = cfg.number("friction.mu_star", 0.6);
  s.evolution = *fr::make_state_evolution(which);
  return s;
}

}  // namespace

VelocityStepScene read_velocity_step_scene(Config& cfg, bool compare) {
  const std::vector<std::string> all = fr::evolution_names();
  const std::string chosen = cfg.choice("friction.evolution", "length-free", all);
  // Every key any of the chosen laws uses (with compare: all of them); a key of another law is unknown.
  VelocityStepScene sc;
  for (const auto& n : compare ? all : std::vector<std::string>{chosen}) sc.laws.push_back(read_law(cfg, n));
  sl::StepSweep& sw = sc.sweep;
  sw.ratio = cfg.number("step.ratio", 10.0, Range::positive());
  if (sw.ratio == 1.0) throw InputError("key 'step.ratio' = 1 is not allowed: allowed > 0 and != 1 (no step)");
  sw.V2_min = cfg.number("step.V2_min", 0.01, Range::positive());
  sw.V2_max = cfg.number("step.V2_max", 100.0, Range::at_least(sw.V2_min));
  sw.points = static_cast<int>(cfg.integer("step.points", 9, Range::closed(1, 1000)));
  sw.samples = static_cast<int>(cfg.integer("step.samples", 400, Range::closed(10, 1e6)));
  cfg.reject_unknown();
  return sc;
}

void write_velocity_step(const std::filesystem::path& dir, const std::vector<VelocityStepRow>& rows, const Config& cfg,
                         bool compare) {
  OutputSet out(dir);
  auto& table = out.open("velocity_step.csv");
  table << "evolution,V1,V2,D_fit,D_fit_err,D_expected,D_fit_over_expected,r_squared\n";
  auto& curves = out.open("relaxation.csv");
  curves << "evolution,V2,slip,t,mu\n";
  table.precision(10);
  curves.precision(10);
  for (const auto& r : rows) {
    const sl::StepPoint& p = r.point;
    table << r.law << ',' << p.V1 << ',' << p.V2 << ',' << r.fit.D_c << ',' << r.fit.D_c_err << ',' << p.D_expected << ','
          << r.fit.D_c / p.D_expected << ',' << r.fit.quality.r_squared << '\n';
    for (std::size_t i = 0; i < p.curve.t.size(); i += 4)
      curves << r.law << ',' << p.V2 << ',' << p.curve.slip[i] << ',' << p.curve.t[i] << ',' << p.curve.mu[i] << '\n';
  }
  const nlohmann::json j{{"command", "gouge slider velocity-step"},
                         {"compare", compare},
                         {"parameters", cfg.used()},
                         {"gouge_version", gouge::version},
                         {"git_revision", gouge::git_revision}};
  out.write_json("velocity_step.json", j);
  out.commit();
}

}  // namespace gouge::io

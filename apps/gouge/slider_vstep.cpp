// SPDX-License-Identifier: MIT
// `gouge slider velocity-step`: an imposed slip-rate step V1 -> V2 (no spring) on a law of mu (length-free,
// slip-controlled, mixed) or a rate-and-state law (aging / slip), the relaxation distance fitted
// (gouge::analysis::fit_relaxation) for a range of V2. The paper's contrast: the length-free law gives
// D_c = tau V2, the slip-controlled and classical laws a fixed D_c, the mixed law D_c + tau V2.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/analysis/fits.hpp>
#include <nlohmann/json.hpp>

#include <gouge/io/config.hpp>
#include "errors.hpp"
#include "gouge/friction/friction.hpp"
#include "gouge/slider/spring_block.hpp"
#include "gouge/slider/velocity_step.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>
#include "scripts.hpp"
#include <gouge/io/slider_scene.hpp>
#include "slider_vstep.hpp"

namespace gouge::cli {

namespace {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

constexpr const char* vstep_help = R"(Scene keys (TOML tables, or --set KEY=VALUE):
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

// A law of mu (AnyEvolution) relaxing towards the power law.
struct MuStep {
  fr::Power law{0.3, 0.2, 0.3};
  double kappa = 1.0;
  fr::AnyEvolution evolution;
};
template <class E>
struct RateStateStep {
  E evolution{};
  fr::RateStateParams p{0.01, 0.015, 1.0, 1.0, 0.6};
};
using Evolution = std::variant<MuStep, RateStateStep<fr::Aging>, RateStateStep<fr::Slip>>;
using Curve = sl::RelaxationCurve;

Curve relax(const MuStep& s, double V1, double V2, int samples) {
  return std::visit([&](const auto& e) { return sl::relaxation_curve(s.law, s.kappa, e, V1, V2, samples); }, s.evolution);
}
template <class E>
Curve relax(const RateStateStep<E>& s, double V1, double V2, int samples) {
  return sl::relaxation_curve(s.p, s.evolution, V1, V2, samples);
}

// The relaxation slip the law predicts: tau V2 (length-free, eq. 3), D_c (slip-controlled), D_c + V2 tau (mixed).
double expected(const MuStep& s, double V2) {
  return std::visit([&](const auto& e) { return e.relaxation_slip(V2); }, s.evolution);
}
template <class E>
double expected(const RateStateStep<E>& s, double /*V2*/) {
  return s.p.D_c;
}
std::string evo_name(const MuStep& s) { return std::string(fr::law_name(s.evolution)); }
template <class E>
std::string evo_name(const RateStateStep<E>&) {
  return std::string(E::name);
}

struct Sweep {
  double ratio = 10, V2_min = 0.01, V2_max = 100;
  int points = 9, samples = 400;
};

// Every law's parameters from friction.NAME; the ranges are checked by validate_law (gouge::slider).
Evolution read_evolution(io::Config& cfg, const std::string& which) {
  if (auto evo = fr::make_law<fr::AnyEvolution>(which)) {
    MuStep s;
    s.evolution = *evo;
    fr::for_each_parameter(s.evolution, [&](std::string_view n, fr::Dimension, std::string_view, double& v) {
      v = cfg.number("friction." + std::string(n), v);
    });
    s.law.mu0 = cfg.number("friction.mu0", s.law.mu0);
    s.law.s = cfg.number("friction.s", s.law.s);
    s.law.phi = cfg.number("friction.phi", s.law.phi);
    s.kappa = cfg.number("friction.kappa", s.kappa, io::Range::positive());
    try {
      sl::validate_law(s.law);
      std::visit([](const auto& e) { sl::validate_law(e); }, s.evolution);
    } catch (const sl::InvalidParameter& e) {
      // validate_law names the slider's keys (slider.C for tau); here tau is friction.tau.
      throw from_invalid(e, [](const std::string& f) { return f == "slider.C" ? std::string("friction.tau") : f; });
    }
    return s;
  }
  fr::RateStateParams p;
  p.a = cfg.number("friction.a", 0.01, io::Range::positive());
  p.b = cfg.number("friction.b", 0.015, io::Range::non_negative());
  p.D_c = cfg.number("friction.D_c", 1.0, io::Range::positive());
  p.V_star = cfg.number("friction.V_star", 1.0, io::Range::positive());
  p.mu_star = cfg.number("friction.mu_star", 0.6);
  if (which == "aging") return RateStateStep<fr::Aging>{{}, p};
  return RateStateStep<fr::Slip>{{}, p};
}

struct VOptions {
  std::string scene;
  std::vector<std::string> sets;
  std::string out = "out/velocity_step";
  bool compare = false, plot = false;
};

void run_vstep(const VOptions& o) {
  io::Config cfg = io::Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene), o.sets);
  std::vector<std::string> all;
  for (std::string_view n : fr::law_names<fr::AnyEvolution>()) all.emplace_back(n);
  all.insert(all.end(), {"aging", "slip"});
  const std::string chosen = cfg.choice("friction.evolution", "length-free", all);
  const std::vector<std::string> names = o.compare ? all : std::vector<std::string>{chosen};
  // Read every key any of the chosen laws uses (with --compare: all of them); a key of another law is unknown.
  std::vector<Evolution> evos;
  for (const auto& n : names) evos.push_back(read_evolution(cfg, n));
  Sweep sw;
  sw.ratio = cfg.number("step.ratio", 10.0, io::Range::positive());
  if (sw.ratio == 1.0) throw InputError("key 'step.ratio' = 1 is not allowed: allowed > 0 and != 1 (no step)");
  sw.V2_min = cfg.number("step.V2_min", 0.01, io::Range::positive());
  sw.V2_max = cfg.number("step.V2_max", 100.0, io::Range::at_least(sw.V2_min));
  sw.points = static_cast<int>(cfg.integer("step.points", 9, io::Range::closed(1, 1000)));
  sw.samples = static_cast<int>(cfg.integer("step.samples", 400, io::Range::closed(10, 1e6)));
  cfg.reject_unknown();

  io::check_out_dir(o.out);
  with_output_errors(o.out, [&] {
    io::OutputSet out(o.out);
    auto& table = out.open("velocity_step.csv");
    table << "evolution,V1,V2,D_fit,D_fit_err,D_expected,D_fit_over_expected,r_squared\n";
    auto& curves = out.open("relaxation.csv");
    curves << "evolution,V2,slip,t,mu\n";
    table.precision(10);
    curves.precision(10);
    for (const auto& evo : evos) {
      std::visit(
          [&](const auto& s) {
            for (int k = 0; k < sw.points; ++k) {
              const double V2 = sw.points == 1 ? sw.V2_min
                                               : sw.V2_min * std::pow(sw.V2_max / sw.V2_min, double(k) / (sw.points - 1));
              const double V1 = V2 / sw.ratio;
              const Curve c = relax(s, V1, V2, sw.samples);
              analysis::RelaxationFit f;
              try {
                f = analysis::fit_relaxation(c.slip, c.mu);
              } catch (const analysis::FitError& e) {
                throw RunFailure(evo_name(s) + " at V2 = " + std::to_string(V2) + ": " + e.what());
              }
              const double D = expected(s, V2);
              table << evo_name(s) << ',' << V1 << ',' << V2 << ',' << f.D_c << ',' << f.D_c_err << ',' << D << ','
                    << f.D_c / D << ',' << f.quality.r_squared << '\n';
              for (std::size_t i = 0; i < c.t.size(); i += 4)
                curves << evo_name(s) << ',' << V2 << ',' << c.slip[i] << ',' << c.t[i] << ',' << c.mu[i] << '\n';
            }
          },
          evo);
    }
    nlohmann::json j{{"command", "gouge slider velocity-step"},
                     {"compare", o.compare},
                     {"parameters", cfg.used()},
                     {"gouge_version", gouge::version},
                     {"git_revision", gouge::git_revision}};
    out.write_json("velocity_step.json", j);
    out.commit();
  });
  if (o.plot) {
    const std::string script = example_script("plot_velocity_step.py");
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + std::filesystem::path(o.out).string() + "'";
    if (std::system(cmd.c_str()) != 0) std::cerr << "velocity-step: the plot failed (" << cmd << ")\n";
  }
}

}  // namespace

CLI::App* add_velocity_step_command(CLI::App& slider) {
  auto opts = std::make_shared<VOptions>();
  CLI::App* sub = slider.add_subcommand(
      "velocity-step",
      "Imposed slip-rate step V1 -> V2 (no spring): fits the relaxation distance of mu against slip for V2 over a "
      "range; D_c = tau V2 for the length-free law, D_c + tau V2 for the mixed law, D_c fixed for the "
      "slip-controlled, aging and slip laws.");
  sub->add_option("scene", opts->scene, "scene file (TOML)")->check(CLI::ExistingFile);
  sub->add_option("--set", opts->sets, "override a key, KEY=VALUE, repeatable")->allow_extra_args(false);
  sub->add_option("--out", opts->out, "output directory")->capture_default_str();
  sub->add_flag("--compare", opts->compare,
                "run every evolution law (length-free, slip-controlled, mixed, aging, slip) into one table");
  sub->add_flag("--plot", opts->plot, "draw DIR/velocity_step.png (examples/plot_velocity_step.py, needs matplotlib)");
  sub->footer(vstep_help);
  sub->callback([opts] { run_vstep(*opts); });
  return sub;
}

}  // namespace gouge::cli

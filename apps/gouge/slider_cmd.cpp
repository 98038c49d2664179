// SPDX-License-Identifier: MIT
// `gouge slider`: one slip of the spring-block (Hatano 2009 eqs. 8-10), driven cycles or the quasi-static
// slider from a scene (slider_scene.cpp); writes trajectory.csv (events.csv) and summary.json.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "commands.hpp"
#include <gouge/io/output.hpp>
#include <gouge/io/slider_scene.hpp>
#include "slider_vstep.hpp"

namespace gouge::cli {

namespace {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

constexpr const char* units_note = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";

void add_solver(nlohmann::json& j, const io::SliderScene& sc) {
  j["method"] = std::string(sl::name(sc.method));
  j["rtol"] = sc.tol.rtol;
  j["atol"] = sc.tol.atol;
  j["max_steps"] = sc.tol.max_steps;
}

void run_cycles(const SliderOptions& o, const io::Config& cfg, const io::SliderScene& sc, const nlohmann::json& law_source) {
  if (sc.physical.is_object())
    throw InputError("slider.mode = \"cycles\" takes a dimensionless scene (slider.C, friction.kappa), not block.* / layer.*");
  const std::size_t per_event =
      sc.trajectory ? std::max<std::size_t>(50, sc.samples / static_cast<std::size_t>(sc.events)) : 0;
  sl::CyclesResult c;
  with_errors("", [&] {
    fr::visit(
        [&](const auto& law, const auto& evo) {
          const sl::DrivenBlock<std::decay_t<decltype(law)>, std::decay_t<decltype(evo)>> d{{evo, sc.mu_s, sc.kappa, law, sc.v_init},
                                                                                              sc.v0};
          c = sl::run_cycles(d, sc.events, sc.method, sc.tol, per_event);
        },
        sc.law);
  });
  if (c.no_slip)
    std::cerr << "gouge slider: the block never starts: mu_s = " << io::shortest(sc.mu_s)
              << " <= mu_ss(0), the friction at rest; zero slip, no events\n";
  with_output_errors(o.out, [&] {
    io::OutputSet out(o.out);
    auto& ev = out.open("events.csv");
    ev << "event,t_start,t_end,slip,duration,v_max,stress_drop,mu_min\n";
    for (std::size_t k = 0; k < c.events.size(); ++k) {
      const auto& e = c.events[k];
      ev << k << ',' << io::shortest(e.t_start) << ',' << io::shortest(e.t_end) << ',' << io::shortest(e.slip) << ','
         << io::shortest(e.duration) << ',' << io::shortest(e.v_max) << ',' << io::shortest(e.stress_drop) << ',' << io::shortest(e.mu_min) << '\n';
    }
    if (sc.trajectory) {
      auto& os = out.open("trajectory.csv");
      os << "t,x,v,mu,mu_ss,slipping\n";
      for (std::size_t i = 0; i < c.trajectory.size(); ++i) {
        const auto& s = c.trajectory[i];
        os << io::shortest(s.t) << ',' << io::shortest(s.x) << ',' << io::shortest(s.v) << ',' << io::shortest(s.mu) << ','
           << io::shortest(s.mu_ss) << ',' << (c.slipping[i] ? 1 : 0) << '\n';
      }
    }
    if (sc.summary) {
      nlohmann::json j{{"mode", "cycles"}, {"status", c.no_slip ? "no_slip" : "cycles"}, {"events", c.events.size()}, {"v0", sc.v0}};
      if (c.no_slip) j["status_reason"] = "mu_s <= mu_ss(0): the spring force at rest does not exceed the friction at rest";
      j["slip"] = c.events.empty() ? 0.0 : c.events[0].slip;
      if (!c.events.empty()) {
        j["duration"] = c.events[0].duration;
        j["stress_drop"] = c.events[0].stress_drop;
        j["recurrence"] = c.events.size() > 1 ? nlohmann::json(c.events[1].t_start - c.events[0].t_start) : nlohmann::json(nullptr);
      }
      j["mu_s"] = sc.mu_s;
      j["kappa"] = sc.kappa;
      io::add_law(j, sc);
      add_solver(j, sc);
      j["stick_rule"] = "stick while -x < mu_s (x' = -v0, friction reactive mu = -x); re-slip at -x = mu_s with mu = mu_s";
      j["units"] = units_note;
      io::add_provenance(j, o, cfg, law_source);
      out.write_json("summary.json", j);
    }
    out.commit();
  });
  std::cout << "gouge slider: " << c.events.size() << " slip events"
            << (c.events.empty() ? std::string() : ", first slip " + io::shortest(c.events[0].slip)) << " -> " << o.out << "\n";
}

void run_quasi_static(const SliderOptions& o, const io::Config& cfg, const io::SliderScene& sc) {
  sl::QuasiStaticResult r;
  with_errors("", [&] { r = sl::solve(sc.quasi_static, sc.times, sc.method, sc.tol); });
  with_output_errors(o.out, [&] {
    io::OutputSet out(o.out);
    if (sc.trajectory) {
      auto& os = out.open("trajectory.csv");
      os << "t,V_lp,load_point,slip,mu,v,theta,theta2\n";
      for (const auto& s : r.samples)
        os << io::shortest(s.t) << ',' << io::shortest(s.V_lp) << ',' << io::shortest(s.load_point) << ',' << io::shortest(s.slip) << ','
           << io::shortest(s.mu) << ',' << io::shortest(s.v) << ',' << io::shortest(s.theta[0]) << ',' << io::shortest(s.theta[1]) << '\n';
    }
    if (sc.summary) {
      const auto& last = r.samples.back();
      nlohmann::json j{{"mode", "quasi-static"}, {"evolution", sc.evolution}, {"status", "done"},
                       {"t_end", last.t}, {"mu_end", last.mu}, {"v_end", last.v}, {"slip", last.slip},
                       {"steps", r.steps}, {"failed_steps", r.failed_steps}, {"rhs_evals", r.rhs_evals},
                       {"restarts", r.restarts}, {"wall_seconds", r.wall_seconds}, {"samples", r.samples.size()}};
      double mu_max = r.samples[0].mu, mu_min = r.samples[0].mu, v_max = r.samples[0].v;
      for (const auto& s : r.samples) {
        mu_max = std::max(mu_max, s.mu);
        mu_min = std::min(mu_min, s.mu);
        v_max = std::max(v_max, s.v);
      }
      j.update({{"mu_max", mu_max}, {"mu_min", mu_min}, {"v_max", v_max}});
      add_solver(j, sc);
      j["units"] = "the scene's: time, length (D_c, slip), velocity = length/time, slider.k in 1/length";
      io::add_provenance(j, o, cfg, nullptr);
      out.write_json("summary.json", j);
    }
    out.commit();
  });
  const auto& last = r.samples.back();
  std::cout << "gouge slider: quasi-static, " << r.samples.size() << " samples to t = " << io::shortest(last.t)
            << ": mu = " << io::shortest(last.mu) << ", v = " << io::shortest(last.v) << " (" << r.steps << " steps) -> " << o.out << "\n";
}

void run(const SliderOptions& o) {
  nlohmann::json law_source;
  std::string law_message;
  io::Config cfg = io::load_slider_config(o, {}, law_source, law_message);
  const io::SliderScene sc = io::read_slider_scene(cfg);
  io::check_out_dir(o.out);
  if (!sc.preset.empty())
    law_source = {{"preset", sc.preset},
                  {"why", "friction.preset = \"paper\": Hatano 2009, the length-free law (eq. 8) with c = 1.0 (eq. 6, "
                          "Fig. 3a) and Fig. 4's mu_ss = 0.3 + 0.2 I^0.3 (eq. 14)"}};
  if (!law_message.empty()) std::cout << law_message << "\n";
  if (sc.mode == io::SliderScene::Mode::cycles) return run_cycles(o, cfg, sc, law_source);
  if (sc.mode == io::SliderScene::Mode::quasi_static) return run_quasi_static(o, cfg, sc);

  std::vector<sl::Sample> samples;
  sl::Result r;
  const auto t0 = std::chrono::steady_clock::now();
  auto keep = [&](const sl::Sample& s) { samples.push_back(s); };
  with_errors("", [&] {
    if (sc.rate_state) {
      auto one = [&](auto evo) {
        const sl::RateStateBlock<decltype(evo)> block{sc.rs, sc.mu_s, sc.v_init, evo};
        r = sc.trajectory ? sl::solve(block, sc.method, sc.tol, keep, sc.samples) : sl::solve(block, sc.method, sc.tol);
      };
      if (sc.evolution == "aging")
        one(fr::Aging{});
      else
        one(fr::Slip{});
    } else {
      fr::visit(
          [&](const auto& law, const auto& evo) {
            const sl::SpringBlock<std::decay_t<decltype(law)>, std::decay_t<decltype(evo)>> block{evo, sc.mu_s, sc.kappa, law,
                                                                                                   sc.v_init};
            samples.reserve(sc.trajectory ? sc.samples : 0);
            r = sc.trajectory ? sl::solve(block, sc.method, sc.tol, keep, sc.samples) : sl::solve(block, sc.method, sc.tol);
          },
          sc.law);
    }
  });
  const double wall_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string at_rest = sc.rate_state ? "mu_ss(v_init), the steady friction at the creep speed"
                              : sc.v_init == 0.0 ? "mu_ss(0), the friction at rest"
                                                 : "mu_ss(kappa v_init), the steady friction at the start speed";
  if (r.status == sl::Status::no_slip)
    std::cerr << "gouge slider: the block never starts: mu_s = " << io::shortest(sc.mu_s) << " <= " << at_rest
              << "; zero slip (summary.json status \"no_slip\")\n";

  with_output_errors(o.out, [&] {
    io::OutputSet out(o.out);
    if (sc.trajectory) {
      auto& os = out.open("trajectory.csv");
      os << "t,x,v,mu,mu_ss\n";
      for (const auto& s : samples)
        os << io::shortest(s.t) << ',' << io::shortest(s.x) << ',' << io::shortest(s.v) << ',' << io::shortest(s.mu) << ',' << io::shortest(s.mu_ss)
           << '\n';
    }
    if (sc.summary) {
      nlohmann::json j{{"mode", "single"}, {"evolution", sc.evolution}};
      io::add_result(j, r);
      if (r.status == sl::Status::no_slip)
        j["status_reason"] = "mu_s <= " + at_rest + ": the spring force at the start does not exceed it";
      j["v_max_source"] = "root of v' = -x - mu (refined event), not the sample grid";
      j["wall_seconds_with_sampling"] = wall_total;
      j["mu_s"] = sc.mu_s;
      j["kappa"] = sc.kappa;
      j["v_init"] = sc.v_init;
      if (!sc.rate_state) {
        io::add_law(j, sc);
      } else {
        j["law"] = {{"name", sc.evolution}, {"a", sc.rs.a}, {"b", sc.rs.b}, {"D_c", sc.rs.D_c}, {"V_star", sc.rs.V_star},
                    {"mu_star", sc.rs.mu_star}, {"v_init", sc.v_init},
                    {"form", "mu = a asinh(v/(2 V*) exp((mu* + b ln(V* theta/D_c))/a)); start: creep at v_init with "
                             "mu = mu_s; stop: v falls through v_init"}};
        j["C"] = nullptr;
        j["kappa"] = nullptr;
      }
      add_solver(j, sc);
      j["max_time"] = sc.tol.max_time;
      j["jacobian_I_eps"] = sc.tol.jacobian_I_eps;
      j["samples"] = sc.trajectory ? static_cast<long>(samples.size()) : 0L;
      j["units"] = units_note;
      if (!sc.physical.is_null()) {
        nlohmann::json p = sc.physical;
        const double L = p["length_unit_m"], T = p["time_unit_s"];
        p["stop_time_s"] = r.stop_time * T;
        p["slip_m"] = r.slip * L;
        p["v_max_m_per_s"] = r.v_max * L / T;
        j["physical"] = p;
      }
      io::add_provenance(j, o, cfg, law_source);
      out.write_json("summary.json", j);
    }
    out.commit();
  });
  std::cout << "gouge slider: " << sl::status_name(r.status) << ", slip " << io::shortest(r.slip) << " in s = "
            << io::shortest(r.stop_time) << ", v_max " << io::shortest(r.v_max) << " (" << sl::name(sc.method) << ", " << r.steps
            << " steps) -> " << o.out << "\n";
}

}  // namespace

void add_slider_command(CLI::App& app) {
  auto opts = std::make_shared<SliderOptions>();
  CLI::App* sub = app.add_subcommand(
      "slider",
      "One slip of the spring-block (Hatano 2009 eqs. 8-10): x'' = -x - mu, mu' = the evolution law towards "
      "mu_ss(kappa x') (length-free -(mu - mu_ss)/C, slip-controlled, mixed, or rate-and-state), from x = -mu_s "
      "until the block stops; driven cycles; or the quasi-static slider of the friction lab (slider.mode). Writes "
      "DIR/trajectory.csv and DIR/summary.json (`gouge slider --help` lists every scene key; friction.preset = "
      "\"paper\" is the paper's law).");
  sub->add_option("scene", opts->scene, "scene file (TOML); without it every key takes its default")->check(CLI::ExistingFile);
  sub->add_option("--set", opts->sets, "override a scene key, KEY=VALUE (VALUE in TOML syntax), repeatable")->allow_extra_args(false);
  sub->add_option("--out", opts->out, "output directory (created if missing)")->capture_default_str();
  sub->add_option("--params", opts->params,
                  "params.json of the DEM analysis: builds the law it names (relaxation.model time-controlled, "
                  "slip-controlled or mixed, with c and/or k; legacy files: c, time-controlled) and the power law mu0, "
                  "s, phi, and prints which and why; needs a physical scene that does not set these keys itself")
      ->check(CLI::ExistingFile);
  sub->footer(io::slider_keys_help());
  add_velocity_step_command(*sub);
  add_slider_scan_command(*sub);
  sub->callback([opts, sub] {
    if (sub->get_subcommands().empty()) run(*opts);
  });
}

}  // namespace gouge::cli

// SPDX-License-Identifier: MIT
// The outputs of `gouge slider` and `gouge slider scan` (slider_outputs.hpp).
#include "gouge/io/slider_outputs.hpp"

#include <algorithm>
#include <initializer_list>
#include <set>
#include <sstream>

#include "gouge/io/errors.hpp"

namespace gouge::io {

namespace fr = gouge::friction;
namespace sl = gouge::slider;
using nlohmann::json;

namespace {

// The units of a summary's numbers: the spring-block's (single slips, cycles) and the scene's (quasi-static).
constexpr const char* units_note = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";
constexpr const char* scene_units_note =
    "the scene's: time, length (D_c, slip), velocity = length/time, slider.k in 1/length";

// One CSV row of numbers as shortest round-trip decimals (without its line end).
std::ostream& row(std::ostream& os, std::initializer_list<double> values) {
  const char* sep = "";
  for (double v : values) {
    os << sep << shortest(v);
    sep = ",";
  }
  return os;
}

// summary.json: j with what every summary records, the solver (method and tolerances), the units of its numbers
// and the inputs.
void write_summary(OutputSet& out, json& j, const SliderScene& sc, const char* units, const SliderProvenance& from,
                   const json& law_source) {
  j["method"] = std::string(sl::name(sc.method));
  j["rtol"] = sc.tol.rtol;
  j["atol"] = sc.tol.atol;
  j["max_steps"] = sc.tol.max_steps;
  j["units"] = units;
  add_provenance(j, from.inputs, from.cfg, law_source);
  out.write_json("summary.json", j);
}

}  // namespace

sl::AnyBlock block_of(const SliderScene& sc) { return {sc.law, sc.mu_s, sc.kappa, sc.v_init}; }

sl::AnyRateStateBlock rate_state_block_of(const SliderScene& sc) {
  const auto evolution = fr::make_state_evolution(sc.evolution);
  if (!evolution)
    throw InputError(
        "key 'friction.evolution' = \"" + sc.evolution + "\" is not a rate-and-state law: allowed \"aging\", \"slip\"",
        "friction.evolution", "\"" + sc.evolution + "\"", "\"aging\", \"slip\"");
  return {sc.rs, sc.mu_s, sc.v_init, *evolution};
}

std::size_t samples_per_event(const SliderScene& sc) {
  return sc.trajectory ? std::max<std::size_t>(50, sc.samples / static_cast<std::size_t>(sc.events)) : 0;
}

std::string at_rest_text(const SliderScene& sc) {
  return sc.rate_state      ? "mu_ss(v_init), the steady friction at the creep speed"
         : sc.v_init == 0.0 ? "mu_ss(0), the friction at rest"
                            : "mu_ss(kappa v_init), the steady friction at the start speed";
}

json law_source_of(const SliderScene& sc, const json& params_source) {
  if (sc.preset.empty()) return params_source;
  return {{"preset", sc.preset},
          {"why",
           "friction.preset = \"paper\": Hatano 2009, the length-free law (eq. 8) with c = 1.0 (eq. 6, "
           "Fig. 3a) and Fig. 4's mu_ss = 0.3 + 0.2 I^0.3 (eq. 14)"}};
}

void write_single(const std::filesystem::path& dir, const SliderScene& sc, const sl::Result& r,
                  const std::vector<sl::Sample>& trajectory, double wall_total, const SliderProvenance& from) {
  OutputSet out(dir);
  if (sc.trajectory) {
    auto& os = out.open("trajectory.csv");
    os << "t,x,v,mu,mu_ss\n";
    for (const auto& s : trajectory) row(os, {s.t, s.x, s.v, s.mu, s.mu_ss}) << '\n';
  }
  if (sc.summary) {
    json j{{"mode", "single"}, {"evolution", sc.evolution}};
    add_result(j, r);
    if (r.status == sl::Status::no_slip)
      j["status_reason"] = "mu_s <= " + at_rest_text(sc) + ": the spring force at the start does not exceed it";
    j["v_max_source"] = "root of v' = -x - mu (refined event), not the sample grid";
    j["wall_seconds_with_sampling"] = wall_total;
    j.update({{"mu_s", sc.mu_s}, {"kappa", sc.kappa}, {"v_init", sc.v_init}});
    if (!sc.rate_state) {
      add_law(j, sc);
    } else {
      j["law"] = {{"name", sc.evolution},
                  {"a", sc.rs.a},
                  {"b", sc.rs.b},
                  {"D_c", sc.rs.D_c},
                  {"V_star", sc.rs.V_star},
                  {"mu_star", sc.rs.mu_star},
                  {"v_init", sc.v_init},
                  {"form",
                   "mu = a asinh(v/(2 V*) exp((mu* + b ln(V* theta/D_c))/a)); start: creep at v_init with "
                   "mu = mu_s; stop: v falls through v_init"}};
      j["C"] = nullptr;
      j["kappa"] = nullptr;
    }
    j["max_time"] = sc.tol.max_time;
    j["jacobian_I_eps"] = sc.tol.jacobian_I_eps;
    j["samples"] = sc.trajectory ? static_cast<long>(trajectory.size()) : 0L;
    if (!sc.physical.is_null()) {
      json p = sc.physical;
      const double L = p["length_unit_m"], T = p["time_unit_s"];
      p["stop_time_s"] = r.stop_time * T;
      p["slip_m"] = r.slip * L;
      p["v_max_m_per_s"] = r.v_max * L / T;
      j["physical"] = p;
    }
    write_summary(out, j, sc, units_note, from, from.law_source);
  }
  out.commit();
}

void write_cycles(const std::filesystem::path& dir, const SliderScene& sc, const sl::CyclesResult& c,
                  const SliderProvenance& from) {
  OutputSet out(dir);
  auto& ev = out.open("events.csv");
  ev << "event,t_start,t_end,slip,duration,v_max,stress_drop,mu_min\n";
  for (std::size_t k = 0; k < c.events.size(); ++k) {
    const auto& e = c.events[k];
    row(ev << k << ',', {e.t_start, e.t_end, e.slip, e.duration, e.v_max, e.stress_drop, e.mu_min}) << '\n';
  }
  if (sc.trajectory) {
    auto& os = out.open("trajectory.csv");
    os << "t,x,v,mu,mu_ss,slipping\n";
    for (std::size_t i = 0; i < c.trajectory.size(); ++i) {
      const auto& s = c.trajectory[i];
      row(os, {s.t, s.x, s.v, s.mu, s.mu_ss}) << ',' << (c.slipping[i] ? 1 : 0) << '\n';
    }
  }
  if (sc.summary) {
    json j{{"mode", "cycles"}, {"status", c.no_slip ? "no_slip" : "cycles"}, {"events", c.events.size()}, {"v0", sc.v0}};
    if (c.no_slip) j["status_reason"] = "mu_s <= mu_ss(0): the spring force at rest does not exceed the friction at rest";
    j["slip"] = c.events.empty() ? 0.0 : c.events[0].slip;
    if (!c.events.empty()) {
      j["duration"] = c.events[0].duration;
      j["stress_drop"] = c.events[0].stress_drop;
      j["recurrence"] = c.events.size() > 1 ? json(c.events[1].t_start - c.events[0].t_start) : json(nullptr);
    }
    j["mu_s"] = sc.mu_s;
    j["kappa"] = sc.kappa;
    add_law(j, sc);
    j["stick_rule"] = "stick while -x < mu_s (x' = -v0, friction reactive mu = -x); re-slip at -x = mu_s with mu = mu_s";
    write_summary(out, j, sc, units_note, from, from.law_source);
  }
  out.commit();
}

void write_quasi_static(const std::filesystem::path& dir, const SliderScene& sc, const sl::QuasiStaticResult& r,
                        const SliderProvenance& from) {
  OutputSet out(dir);
  if (sc.trajectory) {
    auto& os = out.open("trajectory.csv");
    os << "t,V_lp,load_point,slip,mu,v,theta,theta2\n";
    for (const auto& s : r.samples) row(os, {s.t, s.V_lp, s.load_point, s.slip, s.mu, s.v, s.theta[0], s.theta[1]}) << '\n';
  }
  if (sc.summary) {
    const auto& last = r.samples.back();
    json j{{"mode", "quasi-static"},
           {"evolution", sc.evolution},
           {"status", "done"},
           {"t_end", last.t},
           {"mu_end", last.mu},
           {"v_end", last.v},
           {"slip", last.slip},
           {"steps", r.steps},
           {"failed_steps", r.failed_steps},
           {"rhs_evals", r.rhs_evals},
           {"restarts", r.restarts},
           {"wall_seconds", r.wall_seconds},
           {"samples", r.samples.size()}};
    double mu_max = r.samples[0].mu, mu_min = r.samples[0].mu, v_max = r.samples[0].v;
    for (const auto& s : r.samples) {
      mu_max = std::max(mu_max, s.mu);
      mu_min = std::min(mu_min, s.mu);
      v_max = std::max(v_max, s.v);
    }
    j.update({{"mu_max", mu_max}, {"mu_min", mu_min}, {"v_max", v_max}});
    write_summary(out, j, sc, scene_units_note, from, nullptr);
  }
  out.commit();
}

std::vector<sl::ScanAxis> read_scan_axes(const std::vector<std::string>& grid, const std::vector<std::string>& sets) {
  std::vector<sl::ScanAxis> axes;
  std::set<std::string> seen;
  for (const auto& g : grid) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == g.size())
      throw InputError("--grid '" + g + "' is not of the form KEY=v1,v2,... (e.g. --grid slider.C=0.1,1,10)");
    sl::ScanAxis a{g.substr(0, eq), {}};
    std::stringstream ss(g.substr(eq + 1));
    std::string item;
    while (std::getline(ss, item, ',')) {
      std::size_t n = 0;
      try {
        a.values.push_back(std::stod(item, &n));
      } catch (const std::exception&) {
        n = 0;
      }
      if (n == 0 || n != item.size())
        throw InputError("--grid '" + g + "': '" + item + "' is not a number: allowed KEY=v1,v2,... with numbers");
    }
    if (!seen.insert(a.key).second) throw InputError("--grid key '" + a.key + "' is given twice: give one --grid per key");
    for (const auto& s : sets)
      if (s.rfind(a.key + "=", 0) == 0)
        throw InputError("key '" + a.key + "' is given both by --grid and by --set: keep one");
    if (a.key.rfind("solver.", 0) == 0 || a.key.rfind("output.", 0) == 0 || a.key == "slider.mode")
      throw InputError("--grid key '" + a.key +
                       "' cannot be scanned: a scan keeps one method, one set of tolerances "
                       "and one mode for every solve (one integrator); scan the block's and the law's keys");
    axes.push_back(std::move(a));
  }
  if (axes.empty()) throw InputError("gouge slider scan needs at least one --grid KEY=v1,v2,...");
  return axes;
}

ScanScenes read_scan_scenes(const SliderInputs& inputs, const std::vector<sl::ScanAxis>& axes) {
  ScanScenes s;
  try {
    s.points = sl::grid(axes);
  } catch (const sl::InvalidParameter& e) {
    throw from_invalid(e);
  }
  if (s.points.size() > 10'000'000)
    throw InputError("the grid has " + std::to_string(s.points.size()) + " points: allowed <= 1e7");
  s.blocks.reserve(s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    std::vector<std::string> sets;
    for (std::size_t k = 0; k < axes.size(); ++k) sets.push_back(axes[k].key + "=" + shortest(s.points[i][k]));
    std::string message;
    Config cfg = load_slider_config(inputs, sets, s.law_source, message);
    SliderScene sc = read_slider_scene(cfg);
    if (sc.mode != SliderScene::Mode::single || sc.rate_state)
      throw InputError(
          "gouge slider scan solves single slips of the laws of mu (slider.mode = \"single\", friction.evolution "
          "\"length-free\", \"slip-controlled\" or \"mixed\")");
    s.blocks.push_back(block_of(sc));
    try {
      sl::validate(s.blocks.back(), sc.method);
    } catch (const sl::InvalidParameter& e) {
      throw from_invalid(e);
    }
    if (i == 0) {
      s.first = std::move(sc);
      s.first_cfg = std::move(cfg);
    }
  }
  return s;
}

void write_scan(const std::filesystem::path& dir, const std::vector<sl::ScanAxis>& axes, const sl::ScanResult& r,
                const ScanScenes& scenes, const SliderInputs& inputs) {
  OutputSet out(dir);
  auto& csv = out.open("scan.csv");
  for (const auto& a : axes) csv << a.key << ',';
  csv << "status";
  for (const auto& f : sl::result_fields) csv << ',' << f.name;
  csv << ",failure\n";
  long failed = 0;
  for (const auto& rw : r.rows) {
    const bool ok = rw.failure.empty();
    failed += ok ? 0 : 1;
    for (double v : rw.point) csv << shortest(v) << ',';
    csv << (ok ? sl::status_name(rw.result.status) : "failed");
    for (const auto& f : sl::result_fields) csv << ',' << (ok ? shortest(f.value(rw.result)) : "");
    std::string why = rw.failure;
    std::replace(why.begin(), why.end(), '"', '\'');
    csv << ",\"" << why << "\"\n";
  }
  json j{{"command", "gouge slider scan"},
         {"solves", r.rows.size()},
         {"failed", failed},
         {"wall_seconds", r.wall_seconds},
         {"solves_per_second", r.solves_per_second()},
         {"timing", "the solve loop alone, one integrator reinitialised per solve (scenes read before)"}};
  json grid = json::object();
  for (const auto& a : axes) grid[a.key] = a.values;
  j["grid"] = grid;
  j["method"] = std::string(sl::name(scenes.first.method));
  j["rtol"] = scenes.first.tol.rtol;
  j["atol"] = scenes.first.tol.atol;
  add_provenance(j, inputs, scenes.first_cfg, scenes.law_source);
  out.write_json("scan.json", j);
  out.commit();
}

}  // namespace gouge::io

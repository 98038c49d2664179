// SPDX-License-Identifier: MIT
// gouge.slider: the spring-block blocks (free, driven, rate-and-state), solve() with every method and its
// tolerances, the trajectory on a uniform grid or at given times, and the closed form of eqs. 11-12.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "gouge/friction/friction.hpp"
#include "gouge/slider/slider.hpp"
#include "gouge/slider/velocity_step.hpp"
#include "laws.hpp"
#include "slider_common.hpp"

namespace gouge::python {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

std::vector<std::string> method_names() {
  std::vector<std::string> out;
  for (auto m : sl::all_methods) out.emplace_back(sl::name(m));
  return out;
}

sl::Method parse_method(const std::string& text) {
  if (auto m = sl::parse_method(text)) return *m;
  std::string allowed;
  for (const auto& n : method_names()) allowed += (allowed.empty() ? "\"" : ", \"") + n + "\"";
  invalid("solver.method", "\"" + text + "\"", allowed, "slider");
}

// Every field of the Result under the names of `gouge slider`'s summary.json.
py::dict result_dict(const sl::Result& r) {
  py::dict d;
  d["status"] = r.status == sl::Status::stopped ? "stopped" : "no_slip";
  d["method"] = r.method;
  d["x0"] = r.x0;
  d["stop_time"] = r.stop_time;
  d["x_stop"] = r.x_stop;
  d["mu_stop"] = r.mu_stop;
  d["slip"] = r.slip;
  d["v_max"] = r.v_max;
  d["t_v_max"] = r.t_v_max;
  d["mu_min"] = r.mu_min;
  d["t_mu_min"] = r.t_mu_min;
  d["work"] = r.work;
  d["energy_released"] = r.energy_released;
  d["steps"] = r.steps;
  d["failed_steps"] = r.failed_steps;
  d["rhs_evals"] = r.rhs_evals;
  d["jac_evals"] = r.jac_evals;
  d["newton_iters"] = r.newton_iters;
  d["wall_seconds"] = r.wall_seconds;
  return d;
}

void add_solver(py::dict& d, const sl::Tolerances& tol) {
  d["rtol"] = tol.rtol;
  d["atol"] = tol.atol;
  d["max_steps"] = tol.max_steps;
}

void add_tolerances(py::dict& d, const sl::Tolerances& tol) {
  add_solver(d, tol);
  d["max_time"] = tol.max_time;
  d["jacobian_I_eps"] = tol.jacobian_I_eps;
  d["units"] = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";
}

namespace {

// The blocks as Python holds them: the law chosen at run time, entering the templated solver by one visit.
struct Block {
  fr::AnyLaw law;
  double mu_s = 0.6, kappa = 1.0, v_init = 0.0;
};
struct Driven {
  Block block;
  double v0 = 0.0;
};
using StateLaw = std::variant<fr::Aging, fr::Slip>;
struct RateState {
  fr::RateStateParams p{0.01, 0.015, 1e-3, 1.0, 0.6};
  double mu_s = 0.7, v_init = 1e-3;
  StateLaw evolution{fr::Aging{}};
};

template <class F>
decltype(auto) with_block(const Block& b, F&& f) {
  return fr::visit(
      [&](const auto& law, const auto& evo) {
        const sl::SpringBlock<std::decay_t<decltype(law)>, std::decay_t<decltype(evo)>> blk{evo, b.mu_s, b.kappa, law,
                                                                                            b.v_init};
        return f(blk);
      },
      b.law);
}
template <class F>
decltype(auto) with_block(const Driven& d, F&& f) {
  return with_block(d.block, [&](const auto& blk) {
    const sl::DrivenBlock<typename std::decay_t<decltype(blk)>::law_type,
                          typename std::decay_t<decltype(blk)>::evolution_type>
        driven{blk, d.v0};
    return f(driven);
  });
}
template <class F>
decltype(auto) with_block(const RateState& r, F&& f) {
  return std::visit(
      [&](const auto& evo) {
        const sl::RateStateBlock<std::decay_t<decltype(evo)>> blk{r.p, r.mu_s, r.v_init, evo};
        return f(blk);
      },
      r.evolution);
}

void add_block(py::dict& d, const Block& b) {
  d["mu_s"] = b.mu_s;
  d["kappa"] = b.kappa;
  d["v_init"] = b.v_init;
  d["evolution"] = std::string(fr::law_name(b.law.evolution));
  d["law"] = variant_dict(b.law.steady);
  py::dict e = variant_dict(b.law.evolution);
  d["evolution_law"] = e;
  d["C"] = e.contains("tau") ? py::object(e["tau"]) : py::object(py::none());
}

void add_block(py::dict& d, const Driven& dr) {
  add_block(d, dr.block);
  d["mode"] = "driven";
  d["v0"] = dr.v0;
}

void add_block(py::dict& d, const RateState& r) {
  d["mu_s"] = r.mu_s;
  d["v_init"] = r.v_init;
  d["evolution"] = std::visit([](const auto& e) { return std::string(e.name); }, r.evolution);
  d["law"] = py::dict(py::arg("name") = d["evolution"], py::arg("a") = r.p.a, py::arg("b") = r.p.b, py::arg("D_c") = r.p.D_c,
                      py::arg("V_star") = r.p.V_star, py::arg("mu_star") = r.p.mu_star, py::arg("v_init") = r.v_init);
  d["C"] = py::none();
  d["kappa"] = py::none();
}

// Samples as columns: {"t", "x", "v", "mu", "mu_ss", "w"}.
py::dict columns(const std::vector<sl::Sample>& samples) {
  using S = sl::Sample;
  return columns_of(samples, {{"t", &S::t}, {"x", &S::x}, {"v", &S::v}, {"mu", &S::mu}, {"mu_ss", &S::mu_ss}, {"w", &S::w}});
}

// The uniform grid k stop / (samples - 1), k = 1 .. samples - 2 (the start and the stop are added by the caller).
std::vector<double> inner_grid(const sl::Result& r, std::size_t samples) {
  std::vector<double> times;
  if (r.status == sl::Status::stopped)
    for (std::size_t k = 1; k + 1 < samples; ++k)
      times.push_back(r.stop_time * static_cast<double>(k) / static_cast<double>(samples - 1));
  return times;
}

void check_samples(std::size_t samples) {
  if (samples == 1) invalid("output.samples", "1", "0 (no trajectory) or >= 2", "slider");
}

// One slip with its trajectory as `gouge slider` writes it, for each kind of block (blk: the concrete block).
template <class Blk>
sl::Result run(const Block&, const Blk& blk, sl::Method m, const sl::Tolerances& tol, std::size_t samples,
               std::vector<sl::Sample>& rows) {
  if (samples == 0) return sl::solve(blk, m, tol);
  return sl::solve(
      blk, m, tol, [&](const sl::Sample& s) { rows.push_back(s); }, samples);
}
template <class Blk>
sl::Result run(const Driven&, const Blk& blk, sl::Method m, const sl::Tolerances& tol, std::size_t samples,
               std::vector<sl::Sample>& rows) {
  const sl::Result r = sl::solve(blk, m, tol);
  if (samples == 0) return r;
  std::vector<double> times{0.0};
  const auto inner = inner_grid(r, samples);
  times.insert(times.end(), inner.begin(), inner.end());
  sl::sample_at(blk, m, tol, times, [&](const sl::Sample& s) { rows.push_back(s); });
  if (r.status == sl::Status::stopped)
    rows.push_back({r.stop_time, r.x_stop, 0.0, r.mu_stop, blk.block.law.mu_ss(0.0), r.work});
  return r;
}
template <class Blk>
sl::Result run(const RateState& rs, const Blk& blk, sl::Method m, const sl::Tolerances& tol, std::size_t samples,
               std::vector<sl::Sample>& rows) {
  const sl::Result r = sl::solve(blk, m, tol);
  if (samples == 0) return r;
  const sl::State y0 = blk.initial();
  rows.push_back({0.0, y0[sl::ix], y0[sl::iv], blk.friction(y0.data()), blk.mu_ss(y0.data()), 0.0});
  sl::sample_at(blk, m, tol, inner_grid(r, samples), [&](const sl::Sample& s) { rows.push_back(s); });
  if (r.status == sl::Status::stopped)
    rows.push_back({r.stop_time, r.x_stop, rs.v_init, r.mu_stop, rs.p.mu_ss(rs.v_init), r.work});
  return r;
}

// solve() for any block: the GIL is released while the C++ solver runs.
template <class B>
Solution solve_any(const B& b, const std::string& method, const sl::Tolerances& tol, std::size_t samples) {
  const sl::Method m = parse_method(method);
  check_samples(samples);
  std::vector<sl::Sample> rows;
  sl::Result r;
  {
    py::gil_scoped_release release;
    with_block(b, [&](const auto& blk) {
      r = run(b, blk, m, tol, samples, rows);
      return 0;
    });
  }
  Solution out{result_dict(r), columns(rows)};
  out.summary["mode"] = "single";
  add_block(out.summary, b);
  add_tolerances(out.summary, tol);
  out.summary["samples"] = rows.size();
  return out;
}

std::vector<double> checked_times(const Array& times) {
  const auto t = as_span(times, "times");
  for (std::size_t k = 0; k < t.size(); ++k)
    if (!(t[k] >= 0.0) || !std::isfinite(t[k]) || (k > 0 && t[k] < t[k - 1]))
      invalid("times", "[" + std::to_string(k) + "] = " + shortest(t[k]), "finite times >= 0 in increasing order", "slider");
  return {t.begin(), t.end()};
}

template <class B>
py::dict sample_block(const B& b, const Array& times, const std::string& method, const sl::Tolerances& tol) {
  const sl::Method m = parse_method(method);
  const std::vector<double> t = checked_times(times);
  std::vector<sl::Sample> rows;
  {
    py::gil_scoped_release release;
    with_block(b, [&](const auto& blk) {
      sl::sample_at(blk, m, tol, t, [&](const sl::Sample& s) { rows.push_back(s); });
      return 0;
    });
  }
  return columns(rows);
}

sl::State state_from(const Array& y) {
  const auto s = as_span(y, "y");
  if (s.size() != sl::state_size)
    invalid("y", "an array of " + std::to_string(s.size()) + " values", "4 values (x, v, mu, w)", "slider");
  return {s[0], s[1], s[2], s[3]};
}

// Driven stick-slip cycles as `gouge slider` with slider.mode = "cycles" writes them: events.csv's columns,
// trajectory.csv's (with slipping) and summary.json's keys.
struct Cycles {
  py::dict summary, events, trajectory;
};

Cycles run_cycles(const Driven& d, long n_events, const std::string& method, const sl::Tolerances& tol,
                  std::size_t samples_per_event) {
  const sl::Method m = parse_method(method);
  if (samples_per_event == 1) invalid("samples_per_event", "1", "0 (no trajectory) or >= 2", "slider");
  sl::CyclesResult c;
  {
    py::gil_scoped_release release;
    with_block(d, [&](const auto& blk) {
      c = sl::run_cycles(blk, n_events, m, tol, samples_per_event);
      return 0;
    });
  }
  Cycles out;
  std::vector<double> event(c.events.size());
  for (std::size_t k = 0; k < event.size(); ++k) event[k] = static_cast<double>(k);
  out.events["event"] = to_numpy(event);
  using E = sl::SlipEvent;
  for (auto [k, v] : columns_of(c.events, {{"t_start", &E::t_start},
                                           {"t_end", &E::t_end},
                                           {"slip", &E::slip},
                                           {"duration", &E::duration},
                                           {"v_max", &E::v_max},
                                           {"stress_drop", &E::stress_drop},
                                           {"mu_min", &E::mu_min}}))
    out.events[k] = v;
  out.trajectory = columns(c.trajectory);
  std::vector<double> slipping(c.slipping.begin(), c.slipping.end());
  out.trajectory["slipping"] = py::array(to_numpy(slipping)).attr("astype")("bool");
  py::dict& j = out.summary;
  j["mode"] = "cycles";
  j["status"] = c.no_slip ? "no_slip" : "cycles";
  j["events"] = c.events.size();
  j["v0"] = d.v0;
  j["slip"] = c.events.empty() ? 0.0 : c.events[0].slip;
  if (!c.events.empty()) {
    j["duration"] = c.events[0].duration;
    j["stress_drop"] = c.events[0].stress_drop;
    j["recurrence"] = c.events.size() > 1 ? py::object(py::float_(c.events[1].t_start - c.events[0].t_start))
                                          : py::object(py::none());
  }
  add_block(j, d.block);
  j["method"] = std::string(sl::name(m));
  add_solver(j, tol);
  j["units"] = "dimensionless: time s = Omega t, length in N/(M Omega^2), v in N/(M Omega)";
  return out;
}

// The imposed slip-rate step V1 -> V2 (velocity_step.hpp) as a dict of arrays slip, t, mu.
void check_step(double V1, double V2, int samples) {
  for (auto [field, v] : {std::pair{"V1", V1}, std::pair{"V2", V2}})
    if (!(v > 0.0) || !std::isfinite(v)) invalid(field, shortest(v), "> 0 (finite)", "slider");
  if (samples < 2) invalid("samples", std::to_string(samples), ">= 2", "slider");
}
py::dict curve_dict(const sl::RelaxationCurve& c) {
  return py::dict(py::arg("slip") = to_numpy(c.slip), py::arg("t") = to_numpy(c.t), py::arg("mu") = to_numpy(c.mu));
}

// rhs, jacobian, initial, validate and slips of a block class.
template <class B, class C>
void block_methods(C& c) {
  c.def(
      "validate",
      [](const B& b) {
        with_block(b, [](const auto& blk) {
          blk.validate();
          return 0;
        });
      },
      "Checks every parameter as solve() does; raises InvalidParameter naming the field.");
  c.def(
      "slips", [](const B& b) { return with_block(b, [](const auto& blk) { return blk.slips(); }); },
      "Whether the block leaves the start (else solve() returns status 'no_slip').");
  c.def(
      "initial",
      [](const B& b) {
        return with_block(b, [](const auto& blk) {
          const sl::State y = blk.initial();
          return to_numpy({y.begin(), y.end()});
        });
      },
      "The state at the start, [x, v, mu, w] (mu slot: ln theta for rate-and-state).");
  c.def(
      "rhs",
      [](const B& b, const Array& y) {
        const sl::State s = state_from(y);
        return with_block(b, [&](const auto& blk) {
          sl::State dy{};
          blk.rhs(s.data(), dy.data());
          return to_numpy({dy.begin(), dy.end()});
        });
      },
      py::arg("z"),
      "d/ds of the offset state z the solvers integrate (z = 0 at the start: slip, v, mu - mu_s, w; see "
      "slider/spring_block.hpp).");
  c.def(
      "jacobian",
      [](const B& b, const Array& y, double I_eps) {
        const sl::State s = state_from(y);
        return with_block(b, [&](const auto& blk) {
          std::vector<double> J(sl::state_size * sl::state_size);
          blk.jacobian(s.data(), J.data(), I_eps);
          py::array_t<double> out({sl::state_size, sl::state_size});
          std::copy(J.begin(), J.end(), out.mutable_data());
          return out;
        });
      },
      py::arg("z"), py::arg("I_eps") = 1e-6,
      "The 4 x 4 Jacobian d(rhs)/dz at the offset state z (row-major, as the solvers use it).");
}

}  // namespace

void bind_slider(py::module_& m) {
  py::class_<sl::Tolerances>(m, "Tolerances",
                             "Tolerances and limits of the numerical methods (error weight rtol |y_i| + atol).")
      .def(py::init([](double rtol, double atol, long max_steps, double max_time, double jacobian_I_eps) {
             return sl::Tolerances{rtol, atol, max_steps, max_time, jacobian_I_eps};
           }),
           py::arg("rtol") = 1e-8, py::arg("atol") = 1e-12, py::arg("max_steps") = 1'000'000, py::arg("max_time") = 1e3,
           py::arg("jacobian_I_eps") = 1e-6)
      .def_readwrite("rtol", &sl::Tolerances::rtol, "relative tolerance, in (0, 1)")
      .def_readwrite("atol", &sl::Tolerances::atol, "absolute tolerance, > 0")
      .def_readwrite("max_steps", &sl::Tolerances::max_steps, "accepted steps allowed in one solve, >= 1")
      .def_readwrite("max_time", &sl::Tolerances::max_time, "give up if not stopped by s = max_time, > 0")
      .def_readwrite("jacobian_I_eps", &sl::Tolerances::jacobian_I_eps,
                     "the Jacobian takes dmu_ss/dI at max(I, I_eps), >= 0")
      .def("validate", &sl::Tolerances::validate, "Raises InvalidParameter (field 'solver.<name>') when out of range.")
      .def("__repr__", [](const sl::Tolerances& t) {
        return "Tolerances(rtol=" + shortest(t.rtol) + ", atol=" + shortest(t.atol) +
               ", max_steps=" + std::to_string(t.max_steps) + ", max_time=" + shortest(t.max_time) +
               ", jacobian_I_eps=" + shortest(t.jacobian_I_eps) + ")";
      });

  py::class_<Block> block(m, "SpringBlock",
                          "One slip of the spring-block (Hatano 2009 eqs. 8-10) in s = Omega t: x' = v, v' = -x - mu, "
                          "mu' = evolution.rate(mu, steady.mu_ss(kappa v), v), from x = -mu_s, v = v_init, mu = mu_s. "
                          "The evolution law is in the slider's units (tau as C = Omega tau, D_c in N/(M Omega^2)).");
  block
      .def(py::init([](fr::AnySteady steady, fr::AnyEvolution evolution, double mu_s, double kappa, double v_init) {
             return Block{{steady, evolution}, mu_s, kappa, v_init};
           }),
           py::arg("steady") = fr::Constant{}, py::arg("evolution") = fr::LengthFree{}, py::arg("mu_s") = 0.6,
           py::arg("kappa") = 1.0, py::arg("v_init") = 0.0)
      .def_property(
          "steady", [](const Block& b) { return b.law.steady; }, [](Block& b, fr::AnySteady s) { b.law.steady = s; },
          "the steady law mu_ss(I): Constant, Power or Midi")
      .def_property(
          "evolution", [](const Block& b) { return b.law.evolution; },
          [](Block& b, fr::AnyEvolution e) { b.law.evolution = e; },
          "the evolution law: LengthFree, SlipControlled or Mixed")
      .def_readwrite("law", &Block::law, "both laws as a gouge.friction.Law")
      .def_readwrite("mu_s", &Block::mu_s, "static friction, the initial mu, >= 0")
      .def_readwrite("kappa", &Block::kappa, "I = kappa v, > 0")
      .def_readwrite("v_init", &Block::v_init, "speed at the start, >= 0 (> 0 for a law that does not evolve at rest)")
      .def_property_readonly(
          "C",
          [](const Block& b) -> py::object {
            py::dict e = variant_dict(b.law.evolution);
            return e.contains("tau") ? py::object(e["tau"]) : py::object(py::none());
          },
          "C = Omega tau of the evolution law, or None (slip-controlled)")
      .def(
          "mu_ss",
          [](const Block& b, const Array& y) {
            const sl::State s = state_from(y);
            return with_block(b, [&](const auto& blk) { return blk.mu_ss(s.data()); });
          },
          py::arg("y"), "mu_ss(kappa v) at the state y.")
      .def("__repr__", [](const Block& b) {
        return "SpringBlock(steady=" + py::repr(py::cast(b.law.steady)).cast<std::string>() +
               ", evolution=" + py::repr(py::cast(b.law.evolution)).cast<std::string>() + ", mu_s=" + shortest(b.mu_s) +
               ", kappa=" + shortest(b.kappa) + ", v_init=" + shortest(b.v_init) + ")";
      });
  block_methods<Block>(block);

  py::class_<Driven> driven(m, "DrivenBlock",
                            "The driven block of stick-slip cycles: the spring's far end moves at v0, x' = v - v0. One "
                            "slip from the static threshold to the stop; the closed form is not offered.");
  driven.def(py::init([](const Block& b, double v0) {
               return Driven{b, v0};
             }),
             py::arg("block"), py::arg("v0"))
      .def_readwrite("block", &Driven::block, "the SpringBlock")
      .def_readwrite("v0", &Driven::v0, "load-point velocity in N/(M Omega), >= 0")
      .def("__repr__", [](const Driven& d) {
        return "DrivenBlock(block=" + py::repr(py::cast(d.block)).cast<std::string>() + ", v0=" + shortest(d.v0) + ")";
      });
  block_methods<Driven>(driven);

  py::class_<RateState> rate_state(
      m, "RateStateBlock",
      "The spring-block on rate-and-state friction (regularized mu(v, theta), aging or slip evolution of theta). The "
      "slip starts from creep at v_init with mu = mu_s and stops when v falls back through v_init; the state's mu "
      "slot holds ln theta.");
  rate_state
      .def(py::init([](const fr::RateStateParams& p, double mu_s, double v_init, StateLaw evolution) {
             return RateState{p, mu_s, v_init, evolution};
           }),
           py::arg("params") = fr::RateStateParams{0.01, 0.015, 1e-3, 1.0, 0.6}, py::arg("mu_s") = 0.7,
           py::arg("v_init") = 1e-3, py::arg("evolution") = fr::Aging{})
      .def_readwrite("params", &RateState::p, "the RateStateParams in the slider's units")
      .def_readwrite("mu_s", &RateState::mu_s, "spring force at the start = mu there, >= 0")
      .def_readwrite("v_init", &RateState::v_init, "creep speed at the start and the stop, > 0")
      .def_readwrite("evolution", &RateState::evolution, "Aging() or Slip()")
      .def("__repr__", [](const RateState& r) {
        return "RateStateBlock(params=" + py::repr(py::cast(r.p)).cast<std::string>() + ", mu_s=" + shortest(r.mu_s) +
               ", v_init=" + shortest(r.v_init) + ", evolution=" + py::repr(py::cast(r.evolution)).cast<std::string>() + ")";
      });
  block_methods<RateState>(rate_state);

  py::class_<Solution>(m, "Solution",
                       "What solve() returns: summary (a dict with every field of the C++ Result under the names of "
                       "`gouge slider`'s summary.json, plus the block and the tolerances) and trajectory (a dict of "
                       "numpy arrays t, x, v, mu, mu_ss, w on the uniform grid from 0 to the stop).")
      .def_readonly("summary", &Solution::summary)
      .def_readonly("trajectory", &Solution::trajectory)
      .def("__getitem__", &dict_item<Solution, &Solution::summary>, py::arg("key"), "summary[key]")
      .def("__getattr__",
           [](const Solution& s, const std::string& k) -> py::object {
             if (s.trajectory.contains(k)) return s.trajectory[py::str(k)];
             if (s.summary.contains(k)) return s.summary[py::str(k)];
             throw py::attribute_error("Solution has no trajectory column or summary key '" + k + "'");
           })
      .def("__repr__", [](const Solution& s) {
        std::string out;
        for (const char* k : {"status", "method", "stop_time", "t_end", "slip", "v_max", "mu_min", "mu_end", "samples"})
          if (s.summary.contains(k))
            out += (out.empty() ? "" : ", ") + std::string(k) + "=" + py::repr(s.summary[k]).cast<std::string>();
        return "Solution(" + out + ")";
      });

  const char* solve_doc =
      "solve(block, method='cvode-bdf', tolerances=Tolerances(), samples=2001) -> Solution\n\n"
      "One slip from the start until the block stops (the stop: v falls through 0, or through v_init for "
      "rate-and-state, located by root finding). method: one of methods(); 'analytic' is the closed form "
      "(eqs. 11-12: Constant steady law, LengthFree evolution, v_init = 0). samples: trajectory points on the "
      "uniform grid from 0 to the stop (0: no trajectory). Raises InvalidParameter (bad block, tolerances or "
      "method) and SolverFailure.";
  m.def("solve", &solve_any<Block>, py::arg("block"), py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{}, py::arg("samples") = 2001, solve_doc);
  m.def("solve", &solve_any<Driven>, py::arg("block"), py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{}, py::arg("samples") = 2001);
  m.def("solve", &solve_any<RateState>, py::arg("block"), py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{}, py::arg("samples") = 2001);

  const char* sample_doc =
      "sample_at(block, times, method='cvode-bdf', tolerances=Tolerances()) -> dict of arrays t, x, v, mu, mu_ss, w\n\n"
      "The state at each of times (increasing, >= 0), integrated from the start without stop detection (past the "
      "stop the law's rest extension keeps the ODE defined).";
  m.def("sample_at", &sample_block<Block>, py::arg("block"), py::arg("times"), py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{}, sample_doc);
  m.def("sample_at", &sample_block<Driven>, py::arg("block"), py::arg("times"), py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{});
  m.def("sample_at", &sample_block<RateState>, py::arg("block"), py::arg("times"), py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{});

  m.def(
      "closed_form",
      [](const Array& s, double C, double mu_s, double mu_d) {
        return sample_block(Block{{fr::Constant{mu_d}, fr::LengthFree{C}}, mu_s, 1.0, 0.0}, s, "analytic", sl::Tolerances{});
      },
      py::arg("s"), py::arg("C") = 1.0, py::arg("mu_s") = 0.6, py::arg("mu_d") = 0.3,
      "The closed form of Hatano 2009 eqs. 11-12 at the times s (increasing, >= 0): mu = mu_d + (mu_s - mu_d) "
      "e^{-s/C} and the x, v, w that go with it. Returns a dict of arrays t, x, v, mu, mu_ss, w. Its stop is "
      "solve(SpringBlock(Constant(mu_d), LengthFree(C), mu_s), 'analytic').");
  py::class_<Cycles>(m, "CyclesResult",
                     "What run_cycles() returns: events (a dict of arrays event, t_start, t_end, slip, duration, v_max, "
                     "stress_drop, mu_min: the columns of `gouge slider`'s events.csv in cycles mode), trajectory (t, x, "
                     "v, mu, mu_ss, w and slipping, the samples of each slip and its stop) and summary (summary.json's "
                     "mode, status, events, v0, slip, duration, stress_drop, recurrence of the first events, the block, "
                     "method, rtol, atol, max_steps).")
      .def_readonly("summary", &Cycles::summary)
      .def_readonly("events", &Cycles::events)
      .def_readonly("trajectory", &Cycles::trajectory)
      .def("__getitem__", &dict_item<Cycles, &Cycles::summary>, py::arg("key"), "summary[key]")
      .def("__repr__", [](const Cycles& c) {
        return "CyclesResult(status=" + py::repr(c.summary["status"]).cast<std::string>() +
               ", events=" + py::repr(c.summary["events"]).cast<std::string>() +
               ", slip=" + py::repr(c.summary["slip"]).cast<std::string>() + ")";
      });
  m.def("run_cycles", &run_cycles, py::arg("block"), py::arg("events") = 10, py::arg("method") = "cvode-bdf",
        py::arg("tolerances") = sl::Tolerances{}, py::arg("samples_per_event") = 0,
        "run_cycles(block, events=10, method='cvode-bdf', tolerances=Tolerances(), samples_per_event=0) -> CyclesResult\n\n"
        "Driven stick-slip cycles of a DrivenBlock (slider.mode = \"cycles\"): each slip from the static threshold "
        "until v = 0, then stick while the load point reloads the spring (x' = -v0) until -x = mu_s, and slip again. "
        "samples_per_event: trajectory points per slip (0: none; `gouge slider` takes max(50, output.samples / "
        "events)). Raises InvalidParameter (events >= 1, the block) and SolverFailure (v0 too fast for stick-slip).");
  const char* step_doc =
      "relaxation_curve(steady, evolution, V1, V2, samples=400, kappa=1) -> dict of arrays slip, t, mu\n"
      "relaxation_curve(params, evolution, V1, V2, samples=400) (rate-and-state: RateStateParams, Aging() or Slip())\n\n"
      "The imposed slip-rate step V1 -> V2 without a spring (`gouge slider velocity-step`'s relaxation.csv): mu(t) "
      "from the steady state at V1, by gouge's RK4 (50 substeps per sample) over 12 relaxation times at V2; slip = "
      "V2 t. A law of mu relaxes towards steady(kappa V2) over relaxation_slip(V2) (tau V2 length-free, eq. 3; D_c "
      "slip-controlled; D_c + tau V2 mixed); rate-and-state over D_c, mu in the regularized form.";
  m.def(
      "relaxation_curve",
      [](const fr::AnySteady& steady, const fr::AnyEvolution& evolution, double V1, double V2, int samples, double kappa) {
        check_step(V1, V2, samples);
        if (!(kappa > 0.0) || !std::isfinite(kappa)) invalid("friction.kappa", shortest(kappa), "> 0 (finite)", "slider");
        std::visit([](const auto& e) { sl::validate_law(e); }, evolution);
        return curve_dict(fr::visit(
            [&](const auto& law, const auto& evo) { return sl::relaxation_curve(law, kappa, evo, V1, V2, samples); },
            fr::AnyLaw{steady, evolution}));
      },
      py::arg("steady"), py::arg("evolution"), py::arg("V1"), py::arg("V2"), py::arg("samples") = 400,
      py::arg("kappa") = 1.0, step_doc);
  m.def(
      "relaxation_curve",
      [](const fr::RateStateParams& p, const StateLaw& evolution, double V1, double V2, int samples) {
        check_step(V1, V2, samples);
        return curve_dict(std::visit([&](const auto& e) { return sl::relaxation_curve(p, e, V1, V2, samples); }, evolution));
      },
      py::arg("params"), py::arg("evolution"), py::arg("V1"), py::arg("V2"), py::arg("samples") = 400);
  m.def("methods", &method_names,
        "The method names solve() takes: 'analytic', 'cvode-bdf', 'cvode-adams', "
        "'gsl-rk8pd', 'gsl-rkf45', 'gsl-msbdf'.");
  bind_scan(m);
  bind_quasi_static(m);
}

}  // namespace gouge::python

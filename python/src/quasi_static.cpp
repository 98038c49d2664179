// SPDX-License-Identifier: MIT
// gouge.slider's quasi-static spring-slider of the friction lab (gouge/slider/quasi_static.hpp): the load-point
// history, the rate-and-state and length-free laws, and solve_quasi_static() with numpy arrays in and out.
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

#include "gouge/friction/friction.hpp"
#include "gouge/slider/quasi_static.hpp"
#include "slider_common.hpp"

namespace gouge::python {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

namespace {

fr::RateStateForm parse_form(const std::string& text) {
  if (text == fr::rate_state_form_names[0]) return fr::RateStateForm::logarithmic;
  if (text == fr::rate_state_form_names[1]) return fr::RateStateForm::regularized;
  invalid("friction.form", "\"" + text + "\"", "\"logarithmic\", \"regularized\"", "slider");
}
std::string form_name(fr::RateStateForm f) {
  return std::string(fr::rate_state_form_names[f == fr::RateStateForm::logarithmic ? 0 : 1]);
}

sl::LoadPoint::Kind parse_kind(const std::string& text) {
  if (text == "steps") return sl::LoadPoint::Kind::steps;
  if (text == "table") return sl::LoadPoint::Kind::table;
  invalid("load_point.kind", "\"" + text + "\"", "\"steps\", \"table\"", "slider");
}
std::string kind_name(sl::LoadPoint::Kind k) { return k == sl::LoadPoint::Kind::steps ? "steps" : "table"; }

std::vector<double> vector_of(const Array& a, const char* field) {
  const auto s = as_span(a, field);
  return {s.begin(), s.end()};
}

std::string state_law_name(const fr::AnyStateEvolution& e) {
  return std::visit([](const auto& l) { return std::string(l.name); }, e);
}

// "aging", "slip" (the first state variable's law) or "length-free", as `gouge slider` names friction.evolution.
std::string evolution_name(const sl::QuasiStatic& q) {
  if (const auto* rs = std::get_if<sl::RateStateLaw>(&q.law))
    return rs->states.empty() ? "none" : state_law_name(rs->states[0].law);
  return "length-free";
}

// The trajectory columns of `gouge slider`'s quasi-static trajectory.csv and the keys of its summary.json.
Solution solution(const sl::QuasiStatic& q, const sl::QuasiStaticResult& r, const sl::Tolerances& tol) {
  using S = sl::QuasiStaticSample;
  Solution out;
  out.trajectory = columns_of(
      r.samples,
      {{"t", &S::t}, {"V_lp", &S::V_lp}, {"load_point", &S::load_point}, {"slip", &S::slip}, {"mu", &S::mu}, {"v", &S::v}});
  const std::size_t n = r.samples.size();
  std::vector<double> mu(n), v(n), theta(n), theta2(n);
  for (std::size_t i = 0; i < n; ++i) {
    mu[i] = r.samples[i].mu;
    v[i] = r.samples[i].v;
    theta[i] = r.samples[i].theta[0];
    theta2[i] = r.samples[i].theta[1];
  }
  out.trajectory["theta"] = to_numpy(theta);
  out.trajectory["theta2"] = to_numpy(theta2);
  py::dict& d = out.summary;
  d["mode"] = "quasi-static";
  d["evolution"] = evolution_name(q);
  d["status"] = "done";
  d["method"] = r.method;
  const S& last = r.samples.back();
  d["t_end"] = last.t;
  d["mu_end"] = last.mu;
  d["v_end"] = last.v;
  d["slip"] = last.slip;
  d["mu_max"] = *std::max_element(mu.begin(), mu.end());
  d["mu_min"] = *std::min_element(mu.begin(), mu.end());
  d["v_max"] = *std::max_element(v.begin(), v.end());
  d["steps"] = r.steps;
  d["failed_steps"] = r.failed_steps;
  d["rhs_evals"] = r.rhs_evals;
  d["jac_evals"] = r.jac_evals;
  d["restarts"] = r.restarts;
  d["wall_seconds"] = r.wall_seconds;
  d["samples"] = n;
  add_solver(d, tol);
  d["k"] = q.k;
  d["v_init"] = q.v_init;
  d["units"] = "the caller's: time, length (D_c, slip), velocity = length/time, k in 1/length";
  return out;
}

template <class T>
std::string repr_of(const T& v) {
  return py::repr(py::cast(v)).template cast<std::string>();
}

}  // namespace

void bind_quasi_static(py::module_& m) {
  py::class_<sl::LoadPoint>(m, "LoadPoint",
                            "The load point's velocity history V_lp(t). kind 'steps': V[i] from t[i] until t[i+1] (t[0] "
                            "= 0); 'table': linear between the points (t[i], V[i]), constant outside. t strictly "
                            "increasing, V >= 0.")
      .def(py::init([](const Array& t, const Array& V, const std::string& kind) {
             return sl::LoadPoint{parse_kind(kind), vector_of(t, "load_point.t"), vector_of(V, "load_point.V")};
           }),
           py::arg("t") = std::vector<double>{0.0}, py::arg("V") = std::vector<double>{1.0}, py::arg("kind") = "steps")
      .def_property(
          "kind", [](const sl::LoadPoint& l) { return kind_name(l.kind); },
          [](sl::LoadPoint& l, const std::string& k) { l.kind = parse_kind(k); }, "'steps' or 'table'")
      .def_property(
          "t", [](const sl::LoadPoint& l) { return to_numpy(l.t); },
          [](sl::LoadPoint& l, const Array& a) { l.t = vector_of(a, "load_point.t"); }, "the break times [time]")
      .def_property(
          "V", [](const sl::LoadPoint& l) { return to_numpy(l.V); },
          [](sl::LoadPoint& l, const Array& a) { l.V = vector_of(a, "load_point.V"); }, "the velocities [length/time]")
      .def("validate", &sl::LoadPoint::validate, "Raises InvalidParameter (load_point.t, load_point.V).")
      .def("velocity", py::vectorize([](const sl::LoadPoint* l, double t) { return l->velocity(t); }), py::arg("t"),
           "V_lp at the times t (array or scalar).")
      .def("displacement", py::vectorize([](const sl::LoadPoint* l, double t) { return l->displacement(t); }), py::arg("t"),
           "The load point's displacement int_0^t V_lp dt (exact).")
      .def(
          "break_points", [](const sl::LoadPoint& l, double t_end) { return to_numpy(l.break_points(t_end)); },
          py::arg("t_end"), "The times in (0, t_end) where V_lp or its slope jumps (the integrator restarts there).")
      .def("__repr__", [](const sl::LoadPoint& l) {
        return "LoadPoint(t=" + repr_of(l.t) + ", V=" + repr_of(l.V) + ", kind='" + kind_name(l.kind) + "')";
      });
  m.def(
      "velocity_steps",
      [](const Array& t, const Array& V) {
        return sl::velocity_steps(vector_of(t, "load_point.t"), vector_of(V, "load_point.V"));
      },
      py::arg("t"), py::arg("V"), "LoadPoint(t, V, 'steps'): V[i] from t[i] on (t[0] = 0).");
  m.def(
      "slide_hold_slide",
      [](double V, double slide, const Array& holds) {
        return sl::slide_hold_slide(V, slide, vector_of(holds, "load_point.holds"));
      },
      py::arg("V"), py::arg("slide"), py::arg("holds"),
      "Slide at V for `slide`, then for each hold h: hold (V_lp = 0) for h and slide for `slide` again.");
  m.def(
      "uniform_times", [](double t_end, double dt) { return to_numpy(sl::uniform_times(t_end, dt)); }, py::arg("t_end"),
      py::arg("dt"),
      "0, dt, 2 dt, ... up to t_end (t_end included when a multiple of dt, to 1e-9 dt): output.t_end, output.dt.");

  py::class_<sl::StateVariable>(m, "StateVariable",
                                "One state variable theta of rate-and-state friction: its law, b and D_c.")
      .def(py::init([](fr::AnyStateEvolution law, double b, double D_c) {
             return sl::StateVariable{law, b, D_c};
           }),
           py::arg("law") = fr::Aging{}, py::arg("b") = 0.01, py::arg("D_c") = 10.0)
      .def_readwrite("law", &sl::StateVariable::law, "gouge.friction.Aging() or Slip()")
      .def_readwrite("b", &sl::StateVariable::b, "evolution effect, >= 0")
      .def_readwrite("D_c", &sl::StateVariable::D_c, "characteristic slip [length], > 0")
      .def("__repr__", [](const sl::StateVariable& s) {
        return "StateVariable(law=" + repr_of(s.law) + ", b=" + shortest(s.b) + ", D_c=" + shortest(s.D_c) + ")";
      });

  py::class_<sl::RateStateLaw>(m, "RateStateLaw",
                               "Rate-and-state friction of the quasi-static slider: mu = psi + a ln(v/V*) "
                               "('logarithmic', as rsfmodel) or a asinh(v/(2V*) e^{psi/a}) ('regularized'), psi = mu* "
                               "+ sum_i b_i ln(V* theta_i/D_c,i), one or two state variables.")
      .def(py::init(
               [](const std::string& form, double a, double mu_star, double V_star, std::vector<sl::StateVariable> states) {
                 return sl::RateStateLaw{parse_form(form), a, mu_star, V_star, std::move(states)};
               }),
           py::arg("form") = "logarithmic", py::arg("a") = 0.005, py::arg("mu_star") = 0.6, py::arg("V_star") = 1.0,
           py::arg("states") = std::vector<sl::StateVariable>{sl::StateVariable{}})
      .def_property(
          "form", [](const sl::RateStateLaw& l) { return form_name(l.form); },
          [](sl::RateStateLaw& l, const std::string& f) { l.form = parse_form(f); }, "'logarithmic' or 'regularized'")
      .def_readwrite("a", &sl::RateStateLaw::a, "direct effect, > 0")
      .def_readwrite("mu_star", &sl::RateStateLaw::mu_star, "mu at steady sliding at V*")
      .def_readwrite("V_star", &sl::RateStateLaw::V_star, "reference velocity [length/time], > 0")
      .def_readwrite("states", &sl::RateStateLaw::states,
                     "the state variables (a list of StateVariable; assign a new list to change them)")
      .def("__repr__", [](const sl::RateStateLaw& l) {
        return "RateStateLaw(form='" + form_name(l.form) + "', a=" + shortest(l.a) + ", mu_star=" + shortest(l.mu_star) +
               ", V_star=" + shortest(l.V_star) + ", states=" + repr_of(l.states) + ")";
      });

  py::class_<sl::LengthFreeLaw>(m, "LengthFreeLaw",
                                "The length-free law on the quasi-static slider (Hatano 2009 eq. 8): dmu/dt = -(mu - "
                                "mu_ss(kappa v))/tau, v fixed by the balance with k (V_lp - v).")
      .def(py::init([](fr::AnySteady steady, double tau, double kappa) {
             return sl::LengthFreeLaw{steady, tau, kappa};
           }),
           py::arg("steady") = fr::Constant{0.6}, py::arg("tau") = 1.0, py::arg("kappa") = 1.0)
      .def_readwrite("steady", &sl::LengthFreeLaw::steady, "the steady law mu_ss(I): Constant, Power or Midi")
      .def_readwrite("tau", &sl::LengthFreeLaw::tau, "relaxation time [time], > 0")
      .def_readwrite("kappa", &sl::LengthFreeLaw::kappa, "I = kappa v [time/length], > 0")
      .def("__repr__", [](const sl::LengthFreeLaw& l) {
        return "LengthFreeLaw(steady=" + repr_of(l.steady) + ", tau=" + shortest(l.tau) + ", kappa=" + shortest(l.kappa) +
               ")";
      });

  py::class_<sl::QuasiStatic>(m, "QuasiStatic",
                              "The friction lab's quasi-static spring-slider (no inertia): dmu/dt = k (V_lp(t) - v), v "
                              "from the law, from steady sliding at v_init. Units are the caller's (time, length).")
      .def(py::init([](sl::QuasiStaticLaw law, double k, double v_init, sl::LoadPoint load) {
             return sl::QuasiStatic{std::move(law), k, v_init, std::move(load)};
           }),
           py::arg("law") = sl::RateStateLaw{}, py::arg("k") = 1e-3, py::arg("v_init") = 1.0,
           py::arg("load") = sl::LoadPoint{})
      .def_readwrite("law", &sl::QuasiStatic::law, "RateStateLaw or LengthFreeLaw")
      .def_readwrite("k", &sl::QuasiStatic::k, "spring stiffness over the normal load [1/length], > 0")
      .def_readwrite("v_init", &sl::QuasiStatic::v_init, "steady sliding at the start [length/time], > 0")
      .def_readwrite("load", &sl::QuasiStatic::load, "the LoadPoint history")
      .def("validate", &sl::QuasiStatic::validate, "Raises InvalidParameter naming the field (slider.k, friction.D_c, ...).")
      .def("size", &sl::QuasiStatic::size, "The state vector's size: mu, ln theta per state variable, the slip.")
      .def("__repr__", [](const sl::QuasiStatic& q) {
        return "QuasiStatic(law=" + repr_of(q.law) + ", k=" + shortest(q.k) + ", v_init=" + shortest(q.v_init) +
               ", load=" + repr_of(q.load) + ")";
      });

  m.def(
      "solve_quasi_static",
      [](const sl::QuasiStatic& q, const Array& times, const std::string& method, const sl::Tolerances& tol) {
        const sl::Method meth = parse_method(method);
        const std::vector<double> t = vector_of(times, "output.times");
        sl::QuasiStaticResult r;
        {
          py::gil_scoped_release release;
          r = sl::solve(q, t, meth, tol);
        }
        return solution(q, r, tol);
      },
      py::arg("problem"), py::arg("times"), py::arg("method") = "cvode-bdf", py::arg("tolerances") = sl::Tolerances{},
      "solve_quasi_static(problem, times, method='cvode-bdf', tolerances=Tolerances()) -> Solution\n\n"
      "The quasi-static slider at each of times (increasing, >= 0; e.g. uniform_times(t_end, dt)), integrated "
      "piece by piece between the load point's break points. trajectory: arrays t, V_lp, load_point, slip, mu, v, "
      "theta, theta2 (the columns of `gouge slider`'s quasi-static trajectory.csv; theta2 = 0 without a second "
      "state); summary: the keys of its summary.json (mode, evolution, status, method, t_end, mu_end, v_end, slip, "
      "mu_max, mu_min, v_max, steps, failed_steps, rhs_evals, restarts, wall_seconds, samples, rtol, atol, "
      "max_steps) and jac_evals, k, v_init. Methods: every numerical one ('analytic' raises InvalidParameter); "
      "rtol and atol act on (mu, ln theta, slip), max_steps bounds the whole history. Raises InvalidParameter and "
      "SolverFailure.");
}

}  // namespace gouge::python

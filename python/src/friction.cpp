// SPDX-License-Identifier: MIT
// gouge.friction: the steady laws, the evolution laws, rate-and-state, AnyLaw and the granular scales of
// gouge::friction, their methods vectorized over numpy arrays (scalars in, scalars out).
#include <pybind11/stl.h>

#include <string>
#include <string_view>
#include <vector>

#include "bindings.hpp"
#include "gouge/friction/friction.hpp"
#include "gouge/slider/spring_block.hpp"
#include "laws.hpp"

namespace gouge::python {

namespace fr = gouge::friction;

namespace {

const char* dimension_name(fr::Dimension d) {
  switch (d) {
    case fr::Dimension::time: return "time";
    case fr::Dimension::length: return "length";
    default: return "none";
  }
}

template <class L>
bool same(const L& a, const L& b) {
  for (const auto& p : L::parameters())
    if (!(a.*p.value == b.*p.value)) return false;
  return true;
}

// The class of a described law: its name, its parameters as read-write attributes (documented by the table),
// parameters() (name, dimension, meaning), params (the values) and a repr.
template <class L>
py::class_<L> law_class(py::module_& m, const char* py_name, const char* doc) {
  py::class_<L> c(m, py_name, doc);
  c.def_property_readonly_static(
      "name", [](const py::object&) { return std::string(L::name); }, "the law's name in scenes and summaries");
  for (const auto& p : L::parameters()) c.def_readwrite(p.name.data(), p.value, p.meaning.data());
  c.def_static(
      "parameters",
      [] {
        py::list out;
        for (const auto& p : L::parameters())
          out.append(py::dict(py::arg("name") = std::string(p.name), py::arg("dimension") = dimension_name(p.dimension),
                              py::arg("meaning") = std::string(p.meaning)));
        return out;
      },
      "The parameter table: a list of {name, dimension ('none', 'time' or 'length'), meaning}.");
  c.def_property_readonly(
      "params", [](const L& l) { return law_dict(l); }, "{'name': ..., parameter: value, ...}");
  c.def(
      "validate", [](const L& l) { slider::validate_law(l); },
      "Checks the parameters as the slider does before a solve; raises InvalidParameter (field 'friction.<name>', "
      "or 'slider.C' for a relaxation time in the slider's units).");
  c.def("__repr__", [py_name](const L& l) { return law_repr(py_name, l); });
  c.def("__eq__", [](const L& a, const L& b) { return same(a, b); });
  c.def(py::pickle(
      [](const L& l) {
        py::list v;
        for (const auto& p : L::parameters()) v.append(l.*p.value);
        return py::tuple(v);
      },
      [](const py::tuple& t) {
        L l{};
        std::size_t k = 0;
        for (const auto& p : L::parameters()) l.*p.value = t[k++].cast<double>();
        return l;
      }));
  return c;
}

template <class L>
void steady_methods(py::class_<L>& c) {
  c.def("mu_ss", py::vectorize([](const L* l, double I) { return l->mu_ss(I); }), py::arg("I"),
        "Steady friction mu_ss(I) at inertial numbers I (array or scalar); I <= 0 gives the rest value mu_ss(0).");
  c.def("dmu_ss_dI", py::vectorize([](const L* l, double I) { return l->dmu_ss_dI(I); }), py::arg("I"),
        "Slope dmu_ss/dI at I (0 on the rest extension I <= 0).");
}

template <class E>
void evolution_methods(py::class_<E>& c) {
  c.def("rate", py::vectorize([](const E* e, double mu, double mu_ss, double v) { return e->rate(mu, mu_ss, v); }),
        py::arg("mu"), py::arg("mu_ss"), py::arg("v"),
        "dmu/dt = -g(|v|) (mu - mu_ss) at friction mu, steady friction mu_ss and slip rate v (arrays broadcast).");
  c.def("drate_dmu", py::vectorize([](const E* e, double v) { return e->drate_dmu(v); }), py::arg("v"),
        "d(rate)/d(mu) at slip rate v.");
  c.def("drate_dmu_ss", py::vectorize([](const E* e, double v) { return e->drate_dmu_ss(v); }), py::arg("v"),
        "d(rate)/d(mu_ss) at slip rate v.");
  c.def("drate_dv", py::vectorize([](const E* e, double mu, double mu_ss, double v) { return e->drate_dv(mu, mu_ss, v); }),
        py::arg("mu"), py::arg("mu_ss"), py::arg("v"), "d(rate)/dv (one-sided from v >= 0 at v = 0).");
  c.def("relaxation_slip", py::vectorize([](const E* e, double v) { return e->relaxation_slip(v); }), py::arg("v"),
        "The slip over which mu relaxes by a factor e at slip rate v.");
  c.def_property_readonly(
      "evolves_at_rest", [](const E& e) { return e.drate_dmu(0.0) != 0.0; },
      "Whether mu relaxes at v = 0 (a block can then start from rest).");
}

// A state evolution law of rate-and-state (no parameters of its own: they are the RateStateParams).
template <class E>
void state_law_class(py::module_& m, const char* py_name, const char* doc) {
  py::class_<E>(m, py_name, doc)
      .def(py::init<>())
      .def_property_readonly_static("name", [](const py::object&) { return std::string(E::name); })
      .def("rate", py::vectorize([](const E* e, double V, double theta, const fr::RateStateParams* p) {
             return e->rate(V, theta, *p);
           }),
           py::arg("V"), py::arg("theta"), py::arg("params"), "dtheta/dt at slip rate V and state theta.")
      .def("__repr__", [py_name](const E&) { return std::string(py_name) + "()"; });
}

// A law of a variant by name with keyword parameters; unknown names and parameters raise InvalidParameter.
template <class Variant>
Variant make_named(const std::string& name, const py::kwargs& params, const char* key) {
  auto law = fr::make_law<Variant>(name);
  if (!law) invalid(key, "\"" + name + "\"", fr::quoted_names<Variant>(), "friction");
  for (auto [k, v] : params) {
    const std::string want = py::str(k);
    bool found = false;
    std::string names;
    fr::for_each_parameter(*law, [&](std::string_view n, fr::Dimension, std::string_view, double& value) {
      names += (names.empty() ? "" : ", ") + std::string(n);
      if (n == want) {
        value = py::cast<double>(v);
        found = true;
      }
    });
    if (!found)
      invalid("friction." + want, std::string(py::repr(v)), "a parameter of \"" + name + "\": " + names, "friction");
  }
  return *law;
}

}  // namespace

void bind_friction(py::module_& m) {
  // Steady laws mu_ss(I).
  auto constant = law_class<fr::Constant>(m, "Constant", "Rate-independent friction mu_ss = mu_d (Hatano 2009 eqs. 11-12).");
  constant.def(py::init([](double mu_d) { return fr::Constant{mu_d}; }), py::arg("mu_d") = 0.3);
  steady_methods(constant);
  auto power = law_class<fr::Power>(m, "Power", "Power law mu_ss = mu0 + s I^phi (Hatano 2009 eq. 14).");
  power.def(py::init([](double mu0, double s, double phi) {
              return fr::Power{mu0, s, phi};
            }),
            py::arg("mu0") = 0.3, py::arg("s") = 0.2, py::arg("phi") = 0.3);
  steady_methods(power);
  auto midi = law_class<fr::Midi>(m, "Midi", "GDR MiDi mu(I) = mu_1 + (mu_2 - mu_1) I / (I + I0).");
  midi.def(py::init([](double mu_1, double mu_2, double I0) {
             return fr::Midi{mu_1, mu_2, I0};
           }),
           py::arg("mu_1") = 0.38, py::arg("mu_2") = 0.64, py::arg("I0") = 0.279);
  steady_methods(midi);

  // Evolution laws dmu/dt.
  auto length_free = law_class<fr::LengthFree>(
      m, "LengthFree", "Length-free evolution dmu/dt = -(mu - mu_ss)/tau (Hatano 2009 eq. 8, its 1/tau corrected).");
  length_free.def(py::init([](double tau) { return fr::LengthFree{tau}; }), py::arg("tau") = 1.0);
  evolution_methods(length_free);
  auto slip_controlled = law_class<fr::SlipControlled>(
      m, "SlipControlled", "Slip-controlled evolution dmu/dt = -(|v|/D_c)(mu - mu_ss): mu relaxes over the slip D_c.");
  slip_controlled.def(py::init([](double D_c) { return fr::SlipControlled{D_c}; }), py::arg("D_c") = 1.0);
  evolution_methods(slip_controlled);
  auto mixed = law_class<fr::Mixed>(
      m, "Mixed", "Mixed evolution dmu/dt = -(|v|/(D_c + |v| tau))(mu - mu_ss): slip-controlled slow, length-free fast.");
  mixed.def(py::init([](double D_c, double tau) {
              return fr::Mixed{D_c, tau};
            }),
            py::arg("D_c") = 1.0, py::arg("tau") = 1.0);
  evolution_methods(mixed);
  mixed.def("inverse_time", py::vectorize([](const fr::Mixed* e, double v) { return e->inverse_time(v); }), py::arg("v"),
            "g(|v|) = |v| / (D_c + |v| tau) (1/tau for D_c = 0).");
  mixed.def("dinverse_time", py::vectorize([](const fr::Mixed* e, double v) { return e->dinverse_time(v); }), py::arg("v"),
            "dg/dv of inverse_time.");

  // Rate-and-state.
  py::class_<fr::RateStateParams> rs(m, "RateStateParams",
                                     "mu(V, theta) = mu* + a ln(V/V*) + b ln(V* theta/D_c) (Dieterich, Ruina), with the "
                                     "regularized form mu() = a asinh(V/(2V*) exp(psi/a)).");
  rs.def(py::init([](double a, double b, double D_c, double V_star, double mu_star) {
           return fr::RateStateParams{a, b, D_c, V_star, mu_star};
         }),
         py::arg("a") = 0.01, py::arg("b") = 0.015, py::arg("D_c") = 1e-5, py::arg("V_star") = 1e-6,
         py::arg("mu_star") = 0.6)
      .def_readwrite("a", &fr::RateStateParams::a, "direct effect, > 0")
      .def_readwrite("b", &fr::RateStateParams::b, "evolution effect, >= 0")
      .def_readwrite("D_c", &fr::RateStateParams::D_c, "characteristic slip distance, > 0")
      .def_readwrite("V_star", &fr::RateStateParams::V_star, "reference slip rate V*, > 0")
      .def_readwrite("mu_star", &fr::RateStateParams::mu_star, "friction at steady sliding at V*")
      .def("psi", py::vectorize([](const fr::RateStateParams* p, double theta) { return p->psi(theta); }), py::arg("theta"),
           "psi = mu* + b ln(V* theta / D_c).")
      .def("mu_classic",
           py::vectorize([](const fr::RateStateParams* p, double V, double theta) { return p->mu_classic(V, theta); }),
           py::arg("V"), py::arg("theta"), "The classical logarithmic form (V > 0).")
      .def("mu", py::vectorize([](const fr::RateStateParams* p, double V, double theta) { return p->mu(V, theta); }),
           py::arg("V"), py::arg("theta"), "The regularized form, defined for every V.")
      .def("theta_ss", py::vectorize([](const fr::RateStateParams* p, double V) { return p->theta_ss(V); }), py::arg("V"),
           "theta_ss = D_c / V.")
      .def("mu_ss", py::vectorize([](const fr::RateStateParams* p, double V) { return p->mu_ss(V); }), py::arg("V"),
           "mu_ss = mu* + (a - b) ln(V/V*).")
      .def("__repr__", [](const fr::RateStateParams& p) {
        return "RateStateParams(a=" + shortest(p.a) + ", b=" + shortest(p.b) + ", D_c=" + shortest(p.D_c) +
               ", V_star=" + shortest(p.V_star) + ", mu_star=" + shortest(p.mu_star) + ")";
      });
  state_law_class<fr::Aging>(m, "Aging", "Dieterich's aging law dtheta/dt = 1 - V theta / D_c.");
  state_law_class<fr::Slip>(m, "Slip", "Ruina's slip law dtheta/dt = -(V theta/D_c) ln(V theta/D_c).");
  m.def(
      "make_state_evolution",
      [](const std::string& name) {
        if (auto e = fr::make_state_evolution(name)) return *e;
        invalid("friction.evolution", "\"" + name + "\"", "\"aging\", \"slip\"", "friction");
      },
      py::arg("name"), "Aging() or Slip() by name ('aging', 'slip').");
  m.def(
      "rate_state_forms",
      [] {
        std::vector<std::string> out;
        for (std::string_view n : fr::rate_state_form_names) out.emplace_back(n);
        return out;
      },
      "The forms of mu(V, psi): 'logarithmic' (psi + a ln(V/V*), as rsfmodel) and 'regularized' (a asinh(...)).");
  m.def("slip_rate", py::vectorize([](std::string form, double a, double V_star, double mu, double psi) {
          if (form != fr::rate_state_form_names[0] && form != fr::rate_state_form_names[1])
            invalid("friction.form", "\"" + form + "\"", "\"logarithmic\", \"regularized\"", "friction");
          const auto f = form == fr::rate_state_form_names[0] ? fr::RateStateForm::logarithmic
                                                              : fr::RateStateForm::regularized;
          return fr::slip_rate(f, a, V_star, mu, psi);
        }),
        py::arg("form"), py::arg("a"), py::arg("V_star"), py::arg("mu"), py::arg("psi"),
        "V with mu(V, psi) = mu in the form ('logarithmic': V* e^{(mu - psi)/a}; 'regularized': the inverse of "
        "a asinh(V/(2V*) e^{psi/a})), on arrays (broadcast).");

  // AnyLaw: the run-time choice of a steady law and an evolution law.
  py::class_<fr::AnyLaw>(m, "Law",
                         "A complete friction law of the slider (gouge::friction::AnyLaw): mu relaxes by `evolution` "
                         "towards mu_ss(I) of `steady`.")
      .def(py::init([](fr::AnySteady steady, fr::AnyEvolution evolution) {
             return fr::AnyLaw{steady, evolution};
           }),
           py::arg("steady") = fr::Constant{}, py::arg("evolution") = fr::LengthFree{})
      .def_readwrite("steady", &fr::AnyLaw::steady, "Constant, Power or Midi")
      .def_readwrite("evolution", &fr::AnyLaw::evolution, "LengthFree, SlipControlled or Mixed")
      .def_property_readonly(
          "names",
          [](const fr::AnyLaw& l) {
            return py::make_tuple(std::string(fr::law_name(l.steady)), std::string(fr::law_name(l.evolution)));
          },
          "(steady name, evolution name)")
      .def("mu_ss", py::vectorize([](const fr::AnyLaw* l, double I) {
             return std::visit([I](const auto& s) { return s.mu_ss(I); }, l->steady);
           }),
           py::arg("I"), "The steady law's mu_ss(I).")
      .def("rate", py::vectorize([](const fr::AnyLaw* l, double mu, double I, double v) {
             return fr::visit([&](const auto& s, const auto& e) { return e.rate(mu, s.mu_ss(I), v); }, *l);
           }),
           py::arg("mu"), py::arg("I"), py::arg("v"), "dmu/dt at friction mu, inertial number I and slip rate v.")
      .def(
          "as_dict",
          [](const fr::AnyLaw& l) {
            return py::dict(py::arg("law") = variant_dict(l.steady), py::arg("evolution_law") = variant_dict(l.evolution));
          },
          "{'law': {...}, 'evolution_law': {...}} as in the slider's summary.json")
      .def("__repr__", [](const fr::AnyLaw& l) {
        return "Law(steady=" + py::repr(py::cast(l.steady)).cast<std::string>() +
               ", evolution=" + py::repr(py::cast(l.evolution)).cast<std::string>() + ")";
      });

  m.def(
      "steady_names",
      [] {
        std::vector<std::string> out;
        for (std::string_view n : fr::law_names<fr::AnySteady>()) out.emplace_back(n);
        return out;
      },
      "The names of the steady laws, in AnySteady's order ('constant', 'power', 'midi').");
  m.def(
      "evolution_names",
      [] {
        std::vector<std::string> out;
        for (std::string_view n : fr::law_names<fr::AnyEvolution>()) out.emplace_back(n);
        return out;
      },
      "The names of the evolution laws ('length-free', 'slip-controlled', 'mixed').");
  m.def(
      "make_steady",
      [](const std::string& name, const py::kwargs& p) { return make_named<fr::AnySteady>(name, p, "friction.law"); },
      py::arg("name"),
      "The steady law called name with its defaults, overridden by keyword parameters: "
      "make_steady('power', phi=0.5). Raises InvalidParameter for an unknown name or parameter.");
  m.def(
      "make_evolution",
      [](const std::string& name, const py::kwargs& p) {
        return make_named<fr::AnyEvolution>(name, p, "friction.evolution");
      },
      py::arg("name"), "The evolution law called name, as make_steady: make_evolution('mixed', D_c=0.1, tau=1).");
  m.def("paper_law", &fr::paper_law, py::arg("tau"),
        "Hatano 2009's law: LengthFree(tau) with mu_ss = 0.3 + 0.2 I^0.3 (Fig. 4, eq. 14).");
  m.attr("paper_c") = fr::paper_c;

  // Granular scales.
  m.def("relaxation_time", py::vectorize(&fr::relaxation_time), py::arg("c"), py::arg("H"), py::arg("d"), py::arg("m"),
        py::arg("P"), "tau = c (H/d) sqrt(m/(P d)) (Hatano 2009 eq. 6).");
  m.def("inertial_number", py::vectorize(&fr::inertial_number), py::arg("V"), py::arg("H"), py::arg("d"), py::arg("m"),
        py::arg("P"), "I = (V/H) sqrt(m/(P d)).");
  py::class_<fr::SliderNumbers>(m, "SliderNumbers", "The slider's numbers of a physical block (granular.hpp).")
      .def_readonly("C", &fr::SliderNumbers::C, "Omega tau")
      .def_readonly("kappa", &fr::SliderNumbers::kappa, "sqrt(N m/d) / (M Omega)")
      .def_readonly("length_unit", &fr::SliderNumbers::length_unit, "N / (M Omega^2) [m]")
      .def_readonly("time_unit", &fr::SliderNumbers::time_unit, "1 / Omega [s]")
      .def("as_dict",
           [](const fr::SliderNumbers& n) {
             return py::dict(py::arg("C") = n.C, py::arg("kappa") = n.kappa, py::arg("length_unit") = n.length_unit,
                             py::arg("time_unit") = n.time_unit);
           })
      .def("__repr__", [](const fr::SliderNumbers& n) {
        return "SliderNumbers(C=" + shortest(n.C) + ", kappa=" + shortest(n.kappa) +
               ", length_unit=" + shortest(n.length_unit) + ", time_unit=" + shortest(n.time_unit) + ")";
      });
  m.def("slider_numbers", &fr::slider_numbers, py::arg("M"), py::arg("Omega"), py::arg("N"), py::arg("tau"), py::arg("m"),
        py::arg("d"),
        "C = Omega tau, kappa = sqrt(N m/d)/(M Omega), the length unit N/(M Omega^2) and the time unit 1/Omega of a "
        "block of mass M [kg] on a spring of angular frequency Omega [rad/s] under the load N [N], with grains of "
        "mass m [kg] and diameter d [m] and the relaxation time tau [s].");
}

}  // namespace gouge::python

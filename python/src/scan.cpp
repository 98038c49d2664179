// SPDX-License-Identifier: MIT
// gouge.slider.scan: many single slips of one SpringBlock's law with one integrator (gouge::slider::Solver,
// reinitialised per solve), over a grid or a list of parameter sets; the Result fields as numpy columns, the
// columns of `gouge slider scan`'s scan.csv, and the solves per second.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gouge/friction/friction.hpp"
#include "gouge/slider/scan.hpp"
#include "slider_common.hpp"

namespace gouge::python {

namespace fr = gouge::friction;
namespace sl = gouge::slider;

namespace {

// One scanned parameter of a SpringBlock<Law, Evo>: its names (the scene key of `gouge slider`, then the
// Python names) and the member it sets.
template <class Law, class Evo>
struct Slot {
  std::vector<std::string> names;
  double sl::SpringBlock<Law, Evo>::*block = nullptr;
  double Law::*steady = nullptr;
  double Evo::*evolution = nullptr;

  void set(sl::SpringBlock<Law, Evo>& b, double v) const {
    if (block) b.*block = v;
    if (steady) b.law.*steady = v;
    if (evolution) b.evolution.*evolution = v;
  }
};

// Every parameter a scan of this block can vary: mu_s, kappa, v_init, the steady law's and the evolution law's
// (tau under slider.C, as the scene names C = Omega tau; D_c under friction.D_c).
template <class Law, class Evo>
std::vector<Slot<Law, Evo>> slots() {
  using B = sl::SpringBlock<Law, Evo>;
  std::vector<Slot<Law, Evo>> out{{{"slider.mu_s", "mu_s"}, &B::mu_s},
                                  {{"friction.kappa", "kappa"}, &B::kappa},
                                  {{"slider.v_init", "v_init"}, &B::v_init}};
  for (const auto& p : Law::parameters()) {
    const std::string n(p.name);
    out.push_back({{"friction." + n, n}, nullptr, p.value});
  }
  for (const auto& p : Evo::parameters()) {
    const std::string n(p.name);
    if (p.dimension == fr::Dimension::time && n == "tau")
      out.push_back({{"slider.C", "C", "tau"}, nullptr, nullptr, p.value});
    else
      out.push_back({{"friction." + n, n}, nullptr, nullptr, p.value});
  }
  return out;
}

template <class Law, class Evo>
std::string slot_list(const std::vector<Slot<Law, Evo>>& all) {
  std::string out;
  for (const auto& s : all) {
    out += (out.empty() ? "" : ", ") + s.names[0] + " (or ";
    for (std::size_t k = 1; k < s.names.size(); ++k) out += (k > 1 ? ", " : "") + s.names[k];
    out += ")";
  }
  return out;
}

// The points to solve and the key of each coordinate, as the caller named them.
struct Points {
  std::vector<std::string> keys;
  std::vector<std::vector<double>> points;
  const char* argument = "grid";  // where the keys came from, for messages
};

std::vector<double> values_of(const py::handle& v, const std::string& key) {
  const Array a = py::cast<Array>(v);
  const auto s = as_span(a, key.c_str());
  return {s.begin(), s.end()};
}

Points read_points(const py::object& grid, const py::object& points) {
  if (grid.is_none() == points.is_none())
    invalid("grid", grid.is_none() ? "missing (and points missing)" : "given with points",
            "exactly one of grid (dict of key -> values: every combination) and points (parameter sets)", "slider");
  Points out;
  if (!grid.is_none()) {
    if (!py::isinstance<py::dict>(grid))
      invalid("grid", std::string(py::repr(grid)), "a dict of parameter name -> array of values", "slider");
    std::vector<sl::ScanAxis> axes;
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(grid)) {
      const std::string key = py::str(k);
      axes.push_back({key, values_of(v, key)});
      out.keys.push_back(key);
    }
    if (axes.empty()) invalid("grid", "{}", "at least one parameter name -> values", "slider");
    out.points = sl::grid(axes);
    return out;
  }
  out.argument = "points";
  if (py::isinstance<py::dict>(points)) {  // columns: key -> the values of every set
    std::vector<std::vector<double>> columns;
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(points)) {
      out.keys.push_back(py::str(k));
      columns.push_back(values_of(v, out.keys.back()));
      if (columns.back().size() != columns.front().size())
        invalid("points", "\"" + out.keys.back() + "\" with " + std::to_string(columns.back().size()) + " values",
                "as many values as \"" + out.keys.front() + "\" (" + std::to_string(columns.front().size()) + ")", "slider");
    }
    if (columns.empty() || columns.front().empty())
      invalid("points", std::string(py::repr(points)), "at least one parameter set", "slider");
    out.points.assign(columns.front().size(), std::vector<double>(columns.size()));
    for (std::size_t j = 0; j < columns.size(); ++j)
      for (std::size_t i = 0; i < columns[j].size(); ++i) out.points[i][j] = columns[j][i];
    return out;
  }
  const auto sets = py::cast<py::sequence>(points);  // rows: one mapping key -> value per set
  if (sets.size() == 0) invalid("points", "[]", "at least one parameter set", "slider");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (!py::isinstance<py::dict>(sets[i]))
      invalid("points", "[" + std::to_string(i) + "] = " + std::string(py::repr(sets[i])),
              "a dict of parameter name -> value per set", "slider");
    const auto set = py::reinterpret_borrow<py::dict>(sets[i]);
    if (i == 0)
      for (auto [k, v] : set) out.keys.push_back(py::str(k));
    if (set.size() != out.keys.size())
      invalid("points", "[" + std::to_string(i) + "] with " + std::to_string(set.size()) + " keys",
              "the keys of points[0] in every set", "slider");
    std::vector<double> p;
    for (const auto& key : out.keys) {
      if (!set.contains(key))
        invalid("points", "[" + std::to_string(i) + "] without \"" + key + "\"", "the keys of points[0] in every set",
                "slider");
      p.push_back(py::cast<double>(set[py::str(key)]));
    }
    out.points.push_back(std::move(p));
  }
  return out;
}

// What scan() returns: the columns of scan.csv and the timing.
struct ScanTable {
  py::dict columns;
  std::size_t solves = 0, failed = 0;
  double wall_seconds = 0, solves_per_second = 0;
  std::string method;
  sl::Tolerances tolerances;
};

py::object numpy_strings(const std::vector<std::string>& v) {
  py::list l;
  for (const auto& s : v) l.append(s);
  return py::module_::import("numpy").attr("array")(l, py::arg("dtype") = "str");
}

template <class Law, class Evo>
ScanTable run_scan(const sl::SpringBlock<Law, Evo>& base, const Points& pts, sl::Method method, const sl::Tolerances& tol) {
  using B = sl::SpringBlock<Law, Evo>;
  const auto all = slots<Law, Evo>();
  std::vector<const Slot<Law, Evo>*> used;
  for (const auto& key : pts.keys) {
    const Slot<Law, Evo>* found = nullptr;
    for (const auto& s : all)
      for (const auto& n : s.names)
        if (n == key) found = &s;
    if (!found) invalid(pts.argument, "\"" + key + "\"", "a parameter of this block: " + slot_list(all), "slider");
    for (std::size_t k = 0; k < used.size(); ++k)
      if (used[k] == found)
        invalid(pts.argument, "\"" + pts.keys[k] + "\" and \"" + key + "\"", "one key per parameter", "slider");
    used.push_back(found);
  }
  auto block_of = [&](const std::vector<double>& p) {
    B b = base;
    for (std::size_t k = 0; k < used.size(); ++k) used[k]->set(b, p[k]);
    return b;
  };
  // Every point is checked before anything is solved, as by `gouge slider scan`.
  tol.validate();
  for (const auto& p : pts.points) {
    const B b = block_of(p);
    b.validate();
    sl::detail::check_method(b, method);
  }
  sl::ScanResult r;
  {
    py::gil_scoped_release release;
    sl::Solver solver(method, tol);
    r = sl::scan(pts.points, solver, block_of);
  }

  ScanTable out;
  out.solves = r.rows.size();
  out.wall_seconds = r.wall_seconds;
  out.solves_per_second = r.solves_per_second();
  out.method = std::string(sl::name(method));
  out.tolerances = tol;
  const std::size_t n = r.rows.size();
  for (std::size_t k = 0; k < pts.keys.size(); ++k) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = r.rows[i].point[k];
    out.columns[py::str(pts.keys[k])] = to_numpy(v);
  }
  std::vector<std::string> status(n), failure(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool failed = !r.rows[i].failure.empty();
    out.failed += failed ? 1 : 0;
    status[i] = failed ? "failed" : std::string(sl::status_name(r.rows[i].result.status));
    failure[i] = r.rows[i].failure;
  }
  out.columns["status"] = numpy_strings(status);
  for (const auto& f : sl::result_fields) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
      v[i] = r.rows[i].failure.empty() ? f.value(r.rows[i].result) : std::numeric_limits<double>::quiet_NaN();
    out.columns[py::str(std::string(f.name))] = to_numpy(v);
  }
  out.columns["failure"] = numpy_strings(failure);
  return out;
}

ScanTable scan(const py::object& block, const py::object& grid, const py::object& points, const std::string& method,
               const sl::Tolerances& tol) {
  const py::object spring_block = py::module_::import("gouge._gouge").attr("slider").attr("SpringBlock");
  if (!py::isinstance(block, spring_block))
    invalid("block", std::string(py::str(py::type::of(block).attr("__name__"))),
            "a SpringBlock (a scan solves single slips of the laws of mu, as `gouge slider scan`)", "slider");
  const sl::Method m = parse_method(method);
  const Points pts = read_points(grid, points);
  if (pts.points.size() > 10'000'000)
    invalid(pts.argument, std::to_string(pts.points.size()) + " parameter sets", "<= 1e7", "slider");
  const auto law = block.attr("law").cast<fr::AnyLaw>();
  const double mu_s = block.attr("mu_s").cast<double>(), kappa = block.attr("kappa").cast<double>(),
               v_init = block.attr("v_init").cast<double>();
  return fr::visit(
      [&](const auto& steady, const auto& evo) {
        using Law = std::decay_t<decltype(steady)>;
        using Evo = std::decay_t<decltype(evo)>;
        return run_scan(sl::SpringBlock<Law, Evo>{evo, mu_s, kappa, steady, v_init}, pts, m, tol);
      },
      law);
}

}  // namespace

void bind_scan(py::module_& m) {
  py::class_<ScanTable>(m, "ScanResult",
                        "What scan() returns: columns (a dict of numpy arrays, one entry per solve, in the order of "
                        "`gouge slider scan`'s scan.csv: the scanned keys as given, status ('stopped', 'no_slip' or "
                        "'failed'), every Result field of solve()'s summary (stop_time ... wall_seconds; NaN where the "
                        "solver failed) and failure (the solver's message, '' where none)), solves, failed, "
                        "wall_seconds (of the solve loop alone), solves_per_second, method and tolerances.")
      .def_readonly("columns", &ScanTable::columns)
      .def_readonly("solves", &ScanTable::solves)
      .def_readonly("failed", &ScanTable::failed)
      .def_readonly("wall_seconds", &ScanTable::wall_seconds)
      .def_readonly("solves_per_second", &ScanTable::solves_per_second)
      .def_readonly("method", &ScanTable::method)
      .def_readonly("tolerances", &ScanTable::tolerances)
      .def(
          "keys", [](const ScanTable& s) { return s.columns.attr("keys")(); }, "the column names, in order")
      .def("__getitem__", &dict_item<ScanTable, &ScanTable::columns>, py::arg("key"), "columns[key]")
      .def("__len__", [](const ScanTable& s) { return s.solves; })
      .def("__repr__", [](const ScanTable& s) {
        return "ScanResult(solves=" + std::to_string(s.solves) + ", failed=" + std::to_string(s.failed) + ", method='" +
               s.method + "', solves_per_second=" + shortest(s.solves_per_second) + ")";
      });

  m.def("scan", &scan, py::arg("block"), py::arg("grid") = py::none(), py::kw_only(), py::arg("points") = py::none(),
        py::arg("method") = "cvode-bdf", py::arg("tolerances") = sl::Tolerances{},
        "scan(block, grid=None, *, points=None, method='cvode-bdf', tolerances=Tolerances()) -> ScanResult\n\n"
        "Single slips of the SpringBlock `block` with some of its parameters varied, all solved by one integrator "
        "(gouge::slider::Solver: CVodeReInit or GSL's driver reset per solve, no allocation per solve), each solve "
        "exactly solve(block', method, tolerances)'s, with the same stop event. grid: a dict of parameter name -> "
        "values; every combination is solved, the last key fastest (as `gouge slider scan --grid`). points: "
        "explicit parameter sets, a list of dicts name -> value or a dict name -> equal-length arrays. The names "
        "are the scene keys of `gouge slider` or the Python ones: slider.mu_s (mu_s), friction.kappa (kappa), "
        "slider.v_init (v_init), slider.C (C, tau: the evolution law's C = Omega tau), friction.D_c (D_c) and "
        "friction.<p> (<p>) for the steady law's parameters. Every set is checked before anything is solved "
        "(InvalidParameter naming the field); a set the solver gives up on is a row with status 'failed'.");
}

}  // namespace gouge::python

// SPDX-License-Identifier: MIT
// The work-precision report of the spring-block solvers: cases, references, error measures, timing, the report.
#include "work_precision.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "gouge/slider/rk4.hpp"
#include "gouge/slider/slider.hpp"
#include "gouge_version.hpp"

namespace gouge::bench {

namespace {

namespace fr = gouge::friction;
namespace sl = gouge::slider;
using AnyBlock = std::variant<sl::SpringBlock<fr::Constant>, sl::SpringBlock<fr::Power>>;

struct Case {
  std::string name, what;
  AnyBlock block;
};

std::vector<Case> cases() {
  const fr::Power fig4{0.3, 0.2, 0.3};
  return {
      {"const-C1e-4", "constant mu_d = 0.3, mu_s = 0.6, C = 1e-4", sl::SpringBlock<fr::Constant>{1e-4, 0.6, 1.0, {0.3}}},
      {"const-C1", "constant mu_d = 0.3, mu_s = 0.6, C = 1", sl::SpringBlock<fr::Constant>{1.0, 0.6, 1.0, {0.3}}},
      {"const-C1e4", "constant mu_d = 0.3, mu_s = 0.6, C = 1e4", sl::SpringBlock<fr::Constant>{1e4, 0.6, 1.0, {0.3}}},
      {"fig4", "Fig. 4 power law mu0 = 0.3, s = 0.2, phi = 0.3, C = 1, mu_s = 0.6, kappa = 1",
       sl::SpringBlock<fr::Power>{1.0, 0.6, 1.0, fig4}},
      {"power-phi0.1", "power law phi = 0.1 (else Fig. 4)", sl::SpringBlock<fr::Power>{1.0, 0.6, 1.0, {0.3, 0.2, 0.1}}},
      {"stiff-power-C1e-4", "Fig. 4 power law with C = 1e-4", sl::SpringBlock<fr::Power>{1e-4, 0.6, 1.0, fig4}},
  };
}

// A method of the report: one of the library's, or the fixed-step RK4 baseline (nullopt).
struct Entry {
  std::optional<sl::Method> method;
  [[nodiscard]] std::string name() const { return method ? std::string(sl::name(*method)) : sl::rk4_name; }
};

std::vector<Entry> entries() {
  return {{sl::Method::cvode_bdf}, {sl::Method::cvode_adams}, {sl::Method::gsl_rk8pd},
          {sl::Method::gsl_rkf45}, {sl::Method::gsl_msbdf},   {std::nullopt}};
}

constexpr double atol_over_rtol = 1e-4;  // atol = 1e-4 rtol (all components are O(mu_s) = O(1) or smaller)
constexpr std::size_t grid_points = 201;
// RK4's fixed step for a "tolerance": h = rtol^(1/4), so that the O(h^4) global error scales with rtol.
double rk4_step(double rtol) { return std::pow(rtol, 0.25); }

struct Traj {
  std::vector<sl::Sample> s;
};

struct Reference {
  sl::Result r;
  Traj traj;
  std::string source;    // "analytic" or "gsl-rk8pd at ..., confirmed by ..."
  double agreement = 0;  // error of the confirming run against the reference (0 for analytic)
};

struct Errors {
  double stop = 0, slip = 0, traj = 0;
  double at_ref_stop = 0;  // diagnostic, not part of total(): the state at the fixed time s = reference stop
  [[nodiscard]] double total() const { return std::max({stop, slip, traj}); }
};

double rel(double a, double ref) { return std::abs(a - ref) / std::max(std::abs(ref), 1e-300); }

// Largest of |d_i| / scale_i over the components, NaN counted as infinite.
double worst(const double (&d)[3], const double (&scale)[3], double e) {
  for (int i = 0; i < 3; ++i) {
    const double q = std::abs(d[i]) / std::max(scale[i], 1e-300);
    if (!(q <= e)) e = std::isnan(q) ? std::numeric_limits<double>::infinity() : std::max(e, q);
  }
  return e;
}

// Trajectory error: the max over x - x0, v, mu of |y - y_ref| scaled by the component's largest reference
// magnitude on the grid, taken (1) at the grid points s_k = k stop_ref / (N - 1) before the stop, k < N - 1,
// at equal times, and (2) at the stop, state against state (x_stop, mu_stop; v = 0 at both stops by
// definition), each at its own stop time. The stop is compared event to event, not at the fixed time
// s = stop_ref, because there mu can move steeply: in the stiff power-law case (C = 1e-4) mu' = -(mu -
// mu_ss)/C = -54 at the stop, so a fixed-time comparison there measures the stop-time error (its own
// column) times |mu'| stop / max|mu| ~ 300 rather than the accuracy of the state. The fixed-time value is
// still reported (Errors::at_ref_stop, CSV column err_at_ref_stop_time).
void traj_error(const sl::Result& r, const Traj& a, const Reference& ref, Errors& e) {
  double scale[3] = {0, 0, 0};
  for (const auto& p : ref.traj.s) {
    scale[0] = std::max(scale[0], std::abs(p.x - ref.r.x0));
    scale[1] = std::max(scale[1], std::abs(p.v));
    scale[2] = std::max(scale[2], std::abs(p.mu));
  }
  const auto& rs = ref.traj.s;
  if (a.s.size() != rs.size() || rs.size() < 2) {
    e.traj = e.at_ref_stop = std::numeric_limits<double>::infinity();
    return;
  }
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < rs.size(); ++k) {
    const double d[3] = {a.s[k].x - rs[k].x, a.s[k].v - rs[k].v, a.s[k].mu - rs[k].mu};
    t = worst(d, scale, t);
  }
  const double ds[3] = {r.x_stop - ref.r.x_stop, 0.0, r.mu_stop - ref.r.mu_stop};
  e.traj = worst(ds, scale, t);
  const std::size_t n = rs.size() - 1;
  const double dn[3] = {a.s[n].x - rs[n].x, a.s[n].v - rs[n].v, a.s[n].mu - rs[n].mu};
  e.at_ref_stop = worst(dn, scale, 0.0);
}

Errors errors_of(const sl::Result& r, const Traj& t, const Reference& ref) {
  Errors e{rel(r.stop_time, ref.r.stop_time), rel(r.slip, ref.r.slip), 0.0, 0.0};
  traj_error(r, t, ref, e);
  for (double* v : {&e.stop, &e.slip, &e.traj, &e.at_ref_stop})
    if (!std::isfinite(*v)) *v = std::numeric_limits<double>::infinity();
  return e;
}

std::vector<double> grid(double stop) {
  std::vector<double> g(grid_points);
  for (std::size_t k = 0; k < grid_points; ++k) g[k] = stop * static_cast<double>(k) / static_cast<double>(grid_points - 1);
  return g;
}

template <class Block>
sl::Result solve_entry(const Block& b, const Entry& e, const sl::Tolerances& tol) {
  if (e.method) return sl::solve(b, *e.method, tol);
  return sl::solve_rk4(b, rk4_step(tol.rtol), tol);
}

template <class Block>
Traj sample_entry(const Block& b, const Entry& e, const sl::Tolerances& tol, const std::vector<double>& g) {
  Traj t;
  auto obs = [&](const sl::Sample& s) { t.s.push_back(s); };
  if (e.method)
    sl::sample_at(b, *e.method, tol, g, obs);
  else
    sl::sample_rk4(b, rk4_step(tol.rtol), g, obs);
  return t;
}

sl::Tolerances tolerances(double rtol) {
  sl::Tolerances t;
  t.rtol = rtol;
  t.atol = atol_over_rtol * rtol;
  return t;
}

template <class Block>
Reference reference(const Block& b) {
  Reference ref;
  using Law = typename Block::law_type;
  if constexpr (std::same_as<Law, fr::Constant>) {
    ref.r = sl::solve(b, sl::Method::analytic, sl::Tolerances{});
    ref.traj = sample_entry(b, Entry{sl::Method::analytic}, sl::Tolerances{}, grid(ref.r.stop_time));
    ref.source = "analytic (eqs. 11-12)";
  } else {
    sl::Tolerances tight;
    tight.rtol = 1e-13;
    tight.atol = 1e-17;
    ref.r = sl::solve(b, sl::Method::gsl_rk8pd, tight);
    const auto g = grid(ref.r.stop_time);
    ref.traj = sample_entry(b, Entry{sl::Method::gsl_rk8pd}, tight, g);
    // Confirmation by a second family: CVODE's implicit multistep methods (BDF for the stiff case, where Adams
    // would be step-bound, Adams otherwise) at the same tolerances, and the Runge-Kutta family's own
    // convergence (rk8pd one decade looser).
    const bool stiff = b.evolution.tau < 1e-2;
    const sl::Method second = stiff ? sl::Method::cvode_bdf : sl::Method::cvode_adams;
    const sl::Result c = sl::solve(b, second, tight);
    const Traj ct = sample_entry(b, Entry{second}, tight, g);
    ref.agreement = errors_of(c, ct, ref).total();
    sl::Tolerances looser;
    looser.rtol = 1e-12;
    looser.atol = 1e-16;
    const double self = errors_of(sl::solve(b, sl::Method::gsl_rk8pd, looser),
                                  sample_entry(b, Entry{sl::Method::gsl_rk8pd}, looser, g), ref)
                            .total();
    std::ostringstream os;
    os << "gsl-rk8pd at rtol = 1e-13, atol = 1e-17 (tightest run of the Runge-Kutta family); confirmed by "
       << sl::name(second) << " (linear multistep family) at rtol = 1e-13, atol = 1e-17 to error " << std::setprecision(2)
       << std::scientific << ref.agreement << "; gsl-rk8pd at rtol = 1e-12 differs by " << self;
    ref.source = os.str();
  }
  return ref;
}

struct Row {
  std::string case_name, method;
  double rtol = 0, atol = 0;
  Errors err;
  double wall = 0;
  long steps = 0, rhs = 0, jac = 0;
  bool ok = true;
  std::string reason;
};

std::string clean(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class Block>
Row measure(const std::string& cname, const Block& b, const Entry& e, double rtol, const Reference& ref, int repeat) {
  Row row{cname, e.name(), rtol, atol_over_rtol * rtol, {}, 0, 0, 0, 0, true, ""};
  const sl::Tolerances tol = tolerances(rtol);
  try {
    std::vector<double> times;
    sl::Result r;
    for (int k = 0; k < repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      r = solve_entry(b, e, tol);
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (times.back() > 0.25) break;  // slow runs are timed once: the budget of the report is 5 minutes
    }
    row.wall = median(times);
    row.steps = r.steps;
    row.rhs = r.rhs_evals;
    row.jac = r.jac_evals;
    const Traj t = sample_entry(b, e, tol, grid(ref.r.stop_time));
    row.err = errors_of(r, t, ref);
    if (!std::isfinite(row.err.total())) {
      row.ok = false;
      row.reason = "non-finite error (NaN or inf in the result)";
    }
  } catch (const sl::SolverFailure& ex) {
    row.ok = false;
    row.reason = ex.what();
  } catch (const sl::InvalidParameter& ex) {
    row.ok = false;
    row.reason = ex.what();
  }
  if (!row.ok) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    row.err = {inf, inf, inf, inf};
  }
  return row;
}

std::string num(double v) {
  if (std::isinf(v)) return "inf";
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  if (f >> a >> b >> c) return a + " " + b + " " + c;
  return "unknown";
}

}  // namespace

std::string command_line(const std::string& program, const std::string& out, const WorkPrecisionOptions& o) {
  std::string line = program + " --out " + out + " --repeat " + std::to_string(o.repeat);
  for (const auto& c : o.only) line += " --case " + c;
  return line;
}

std::vector<std::string> case_names() {
  std::vector<std::string> out;
  for (const auto& c : cases()) out.push_back(c.name);
  return out;
}

void WorkPrecisionOptions::validate() const {
  if (repeat < 1) throw sl::InvalidParameter("--repeat", std::to_string(repeat), ">= 1");
  const auto names = case_names();
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  for (const auto& n : only)
    if (std::find(names.begin(), names.end(), n) == names.end()) throw sl::InvalidParameter("--case", n, allowed);
}

WorkPrecisionReport run_work_precision(const WorkPrecisionOptions& o, std::ostream& progress) {
  o.validate();
  const std::string& command_line = o.command_line;
  const auto all = cases();
  const auto start = std::chrono::steady_clock::now();
  const std::string load_start = loadavg();
  std::vector<double> rtols;
  for (int k = 3; k <= 12; ++k) rtols.push_back(std::pow(10.0, -k));

  std::vector<Row> rows;
  std::vector<std::pair<std::string, std::string>> refs;  // case -> reference description
  std::vector<std::string> whats;
  for (const auto& c : all) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), c.name) == o.only.end()) continue;
    progress << "bench slider: " << c.name << "\n";
    std::visit(
        [&](const auto& b) {
          const Reference ref = reference(b);
          refs.emplace_back(c.name, ref.source);
          whats.push_back(c.what);
          for (const auto& e : entries())
            for (double rtol : rtols) rows.push_back(measure(c.name, b, e, rtol, ref, o.repeat));
        },
        c.block);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string load_end = loadavg();

  std::ostringstream csv;
  csv << "case,method,rtol,atol,error,wall_seconds,steps,rhs_evals,jac_evals,status,err_stop_time,err_slip,"
         "err_trajectory,err_at_ref_stop_time,reason\n";
  for (const auto& r : rows)
    csv << r.case_name << ',' << r.method << ',' << num(r.rtol) << ',' << num(r.atol) << ',' << num(r.err.total()) << ','
        << num(r.wall) << ',' << r.steps << ',' << r.rhs << ',' << r.jac << ',' << (r.ok ? "ok" : "failed") << ','
        << num(r.err.stop) << ',' << num(r.err.slip) << ',' << num(r.err.traj) << ',' << num(r.err.at_ref_stop) << ','
        << clean(r.reason) << '\n';

  std::ostringstream md;
  md << std::setprecision(3);
  md << "# Work-precision report of the spring-block solvers\n\n";
  md << "Command: `" << command_line << "`  \n";
  md << "gouge " << gouge::version << ", git revision " << gouge::git_revision << "  \n";
  md << "Machine: " << std::thread::hardware_concurrency() << " hardware threads, shared; load average (1, 5, 15 min) "
     << load_start << " at the start, " << load_end << " at the end. Wall time of the whole run: " << total << " s.  \n";
  md << "Timing: median of " << o.repeat << " solves (std::chrono::steady_clock, output off; runs over 0.25 s timed once); "
     << "atol = " << atol_over_rtol << " rtol; rk4-fixed uses the fixed step h = rtol^(1/4).  \n";
  md << "Error = max(relative error of the stop time, relative error of the slip, trajectory error); the trajectory "
        "error is the max over x - x0, v, mu of |y - y_ref| / max|y_ref| (per component), at the first "
     << grid_points - 1 << " of " << grid_points
     << " points uniform on [0, reference stop] (equal times) and at "
        "the stop (x_stop, mu_stop at each run's own stop). The CSV column err_at_ref_stop_time is the same measure "
        "at the fixed time s = reference stop, which the error does not include (it is the stop-time error times "
        "|mu'| there; see docs/slider.md).\n\n";
  md << "## References\n\n";
  for (std::size_t k = 0; k < refs.size(); ++k)
    md << "* `" << refs[k].first << "` (" << whats[k] << "): " << refs[k].second << "\n";
  md << "\n## Targets\n\n";
  md << "| case | cvode-bdf error at rtol 1e-10 (stop time, slip, trajectory) | <= 1e-8? | largest rtol where cvode-bdf "
        "reaches 1e-8 | cheapest method to error <= 1e-6 | its rtol | its wall time [us] |\n";
  md << "|---|---|---|---|---|---|---|\n";
  std::string fig4_line = "no method reached error 1e-6 on fig4";
  for (const auto& [cname, src] : refs) {
    (void)src;
    double bdf = std::numeric_limits<double>::infinity();
    Errors bdf_parts{};
    double bdf_rtol8 = 0.0;  // largest rtol at which cvode-bdf reaches 1e-8 (0: none)
    const Row* best = nullptr;
    for (const auto& r : rows) {
      if (r.case_name != cname) continue;
      if (r.method == "cvode-bdf" && std::abs(r.rtol - 1e-10) < 1e-22) {
        bdf = r.err.total();
        bdf_parts = r.err;
      }
      if (r.method == "cvode-bdf" && r.ok && r.err.total() <= 1e-8) bdf_rtol8 = std::max(bdf_rtol8, r.rtol);
      if (r.ok && r.err.total() <= 1e-6 && (!best || r.wall < best->wall)) best = &r;
    }
    md << "| " << cname << " | " << num(bdf) << " (" << num(bdf_parts.stop) << ", " << num(bdf_parts.slip) << ", "
       << num(bdf_parts.traj) << ") | " << (bdf <= 1e-8 ? "yes" : "**no**") << " | "
       << (bdf_rtol8 > 0 ? num(bdf_rtol8) : "none") << " | " << (best ? best->method : "none") << " | "
       << (best ? num(best->rtol) : "-") << " | " << (best ? num(best->wall * 1e6) : "-") << " |\n";
    if (cname == "fig4" && best) {
      std::ostringstream os;
      os << std::setprecision(3) << "One complete slip event of the Fig. 4 case at error <= 1e-6 costs " << best->wall * 1e6
         << " us (" << best->method << " at rtol " << num(best->rtol) << ", error " << num(best->err.total()) << ", "
         << best->steps << " steps, " << best->rhs
         << " rhs evaluations); target < 50 us: " << (best->wall * 1e6 < 50 ? "met" : "**not met**") << ".";
      fig4_line = os.str();
    }
  }
  md << "\n" << fig4_line << "\n\n## Failures\n\n";
  int nfail = 0;
  for (const auto& r : rows)
    if (!r.ok) {
      ++nfail;
      md << "* " << r.case_name << ", " << r.method << ", rtol " << num(r.rtol) << ": " << r.reason << "\n";
    }
  if (nfail == 0) md << "none\n";
  return {csv.str(), md.str()};
}

}  // namespace gouge::bench

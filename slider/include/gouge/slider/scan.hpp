// SPDX-License-Identifier: MIT
// Scans: many solves of the spring-block with one integrator's memory (CVodeReInit, gsl_odeiv2_driver_reset;
// no allocation per solve), a grid of parameter values, and the Result as a table of named numbers.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gouge/friction/any_law.hpp"
#include "gouge/slider/any_block.hpp"
#include "gouge/slider/solve.hpp"

namespace gouge::slider {

// A solver that keeps its integrator across solves of one method and tolerances.
class Solver {
 public:
  Solver(Method method, const Tolerances& tol)
      : method_(method), tol_(tol), workspace_(detail::make_workspace(method, tol)) {}

  // As solve(block, method, tolerances), on this solver's integrator.
  template <friction::SteadyLaw Law, friction::EvolutionLaw Evo>
  Result solve(const SpringBlock<Law, Evo>& block) {
    return detail::solve_block(block, method_, tol_, workspace_.get());
  }
  // The block of a run-time law (AnyLaw, in the slider's units): one visit, then the templated solve.
  Result solve(const friction::AnyLaw& law, double mu_s, double kappa, double v_init) {
    return friction::visit(
        [&](const auto& steady, const auto& evo) {
          return solve(
              SpringBlock<std::decay_t<decltype(steady)>, std::decay_t<decltype(evo)>>{evo, mu_s, kappa, steady, v_init});
        },
        law);
  }
  Result solve(const AnyBlock& b) { return solve(b.law, b.mu_s, b.kappa, b.v_init); }
  [[nodiscard]] Method method() const { return method_; }
  [[nodiscard]] const Tolerances& tolerances() const { return tol_; }

 private:
  Method method_;
  Tolerances tol_;
  detail::WorkspacePtr workspace_;
};

// One named number of a Result: what `gouge slider` writes into summary.json and `gouge slider scan` into
// each row of scan.csv (the status is text and comes separately: status_name).
struct ResultField {
  std::string_view name;
  double (*value)(const Result&);
};
inline constexpr std::array<ResultField, 17> result_fields{{
    {"stop_time", [](const Result& r) { return r.stop_time; }},
    {"slip", [](const Result& r) { return r.slip; }},
    {"v_max", [](const Result& r) { return r.v_max; }},
    {"t_v_max", [](const Result& r) { return r.t_v_max; }},
    {"mu_stop", [](const Result& r) { return r.mu_stop; }},
    {"mu_min", [](const Result& r) { return r.mu_min; }},
    {"t_mu_min", [](const Result& r) { return r.t_mu_min; }},
    {"x0", [](const Result& r) { return r.x0; }},
    {"x_stop", [](const Result& r) { return r.x_stop; }},
    {"work", [](const Result& r) { return r.work; }},
    {"energy_released", [](const Result& r) { return r.energy_released; }},
    {"steps", [](const Result& r) { return static_cast<double>(r.steps); }},
    {"failed_steps", [](const Result& r) { return static_cast<double>(r.failed_steps); }},
    {"rhs_evals", [](const Result& r) { return static_cast<double>(r.rhs_evals); }},
    {"jac_evals", [](const Result& r) { return static_cast<double>(r.jac_evals); }},
    {"newton_iters", [](const Result& r) { return static_cast<double>(r.newton_iters); }},
    {"wall_seconds", [](const Result& r) { return r.wall_seconds; }},
}};
[[nodiscard]] inline std::string_view status_name(Status s) { return s == Status::stopped ? "stopped" : "no_slip"; }

// One axis of a scan: a parameter's name (a scene key, for the caller) and its values.
struct ScanAxis {
  std::string key;
  std::vector<double> values;
};

// Every combination of the axes' values, the last axis fastest. Throws InvalidParameter for an axis without
// values.
[[nodiscard]] inline std::vector<std::vector<double>> grid(const std::vector<ScanAxis>& axes) {
  std::vector<std::vector<double>> out{{}};
  for (const auto& a : axes) {
    if (a.values.empty()) throw InvalidParameter(a.key, "no values", "at least one value");
    std::vector<std::vector<double>> next;
    next.reserve(out.size() * a.values.size());
    for (const auto& p : out)
      for (double v : a.values) {
        next.push_back(p);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

// One solve of a scan: the point, the Result, and the failure's message if the solver gave up (the scan goes
// on; bad parameters still throw).
struct ScanRow {
  std::vector<double> point;
  Result result;
  std::string failure;
};

struct ScanResult {
  std::vector<ScanRow> rows;
  double wall_seconds = 0;  // of the solves alone
  [[nodiscard]] double solves_per_second() const {
    return wall_seconds > 0 ? static_cast<double>(rows.size()) / wall_seconds : 0;
  }
};

namespace detail {
// The rows of a scan: block_at(i) is the block of points[i].
template <class BlockAt>
ScanResult scan_rows(const std::vector<std::vector<double>>& points, Solver& solver, BlockAt&& block_at) {
  ScanResult out;
  out.rows.reserve(points.size());
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < points.size(); ++i) {
    ScanRow row{points[i], {}, {}};
    try {
      row.result = solver.solve(block_at(i));
    } catch (const SolverFailure& e) {
      row.result.method = std::string(name(solver.method()));
      row.failure = e.what();
    }
    out.rows.push_back(std::move(row));
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}
}  // namespace detail

// Solves block_of(point) for every point of the grid with one Solver. block_of returns any SpringBlock or an
// AnyBlock.
template <class BlockOf>
ScanResult scan(const std::vector<std::vector<double>>& points, Solver& solver, BlockOf&& block_of) {
  return detail::scan_rows(points, solver, [&](std::size_t i) { return block_of(points[i]); });
}

// Solves blocks[i], the block of points[i], for every point with one Solver (blocks read and checked before).
inline ScanResult scan(const std::vector<std::vector<double>>& points, const std::vector<AnyBlock>& blocks, Solver& solver) {
  if (blocks.size() != points.size())
    throw InvalidParameter("blocks", std::to_string(blocks.size()),
                           "one block per point (" + std::to_string(points.size()) + ")");
  return detail::scan_rows(points, solver, [&](std::size_t i) -> const AnyBlock& { return blocks[i]; });
}

}  // namespace gouge::slider

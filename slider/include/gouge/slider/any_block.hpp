// SPDX-License-Identifier: MIT
// The spring-blocks of run-time laws: a law of mu (friction::AnyLaw) or a rate-and-state law chosen by name
// (friction::AnyStateEvolution). One visit enters the templated solvers; this is what a scene, a scan and the
// command line hand to the slider.
#pragma once

#include <cstddef>
#include <type_traits>
#include <variant>
#include <vector>

#include "gouge/friction/any_law.hpp"
#include "gouge/friction/rate_state.hpp"
#include "gouge/slider/cycles.hpp"
#include "gouge/slider/rate_state_block.hpp"
#include "gouge/slider/solve.hpp"
#include "gouge/slider/spring_block.hpp"

namespace gouge::slider {

// SpringBlock of a run-time law, in the slider's units (tau as C, D_c in N/(M Omega^2)).
struct AnyBlock {
  friction::AnyLaw law;
  double mu_s = 0.6;    // spring force at the start = mu there, >= 0
  double kappa = 1.0;   // I = kappa v, > 0
  double v_init = 0.0;  // speed at the start, >= 0
};

// RateStateBlock of a run-time state evolution law (aging or slip).
struct AnyRateStateBlock {
  friction::RateStateParams p{0.01, 0.015, 1e-3, 1.0, 0.6};
  double mu_s = 0.6;     // mu at the start, >= 0
  double v_init = 1e-3;  // creep speed at the start and the stop, > 0
  friction::AnyStateEvolution evolution = friction::Aging{};
};

// Calls f with the concrete block (SpringBlock<Law, Evo> or RateStateBlock<E>).
template <class F>
decltype(auto) visit_block(F&& f, const AnyBlock& b) {
  return friction::visit(
      [&](const auto& steady, const auto& evo) {
        return f(SpringBlock<std::decay_t<decltype(steady)>, std::decay_t<decltype(evo)>>{evo, b.mu_s, b.kappa, steady,
                                                                                          b.v_init});
      },
      b.law);
}
template <class F>
decltype(auto) visit_block(F&& f, const AnyRateStateBlock& b) {
  return std::visit(
      [&](const auto& evo) {
        return f(RateStateBlock<std::decay_t<decltype(evo)>>{b.p, b.mu_s, b.v_init, evo});
      },
      b.evolution);
}

// One slip of either block; with trajectory given, also its `samples` points uniform in s from the start to the
// stop (solve's observer form). Throws InvalidParameter and SolverFailure as solve does.
template <class Block>
requires std::same_as<Block, AnyBlock> || std::same_as<Block, AnyRateStateBlock> Result
solve(const Block& block, Method method, const Tolerances& tol, std::vector<Sample>* trajectory = nullptr,
      std::size_t samples = 0) {
  return visit_block(
      [&](const auto& b) {
        if (trajectory == nullptr) return solve(b, method, tol);
        trajectory->reserve(trajectory->size() + samples);
        return solve(
            b, method, tol, [&](const Sample& s) { trajectory->push_back(s); }, samples);
      },
      block);
}

// Throws InvalidParameter if the block's parameters are out of range or the method cannot solve it (the closed
// form needs the constant law, the length-free evolution and v_init = 0), without solving.
inline void validate(const AnyBlock& block, Method method) {
  visit_block(
      [&](const auto& b) {
        b.validate();
        detail::check_method(b, method);
      },
      block);
}

// Driven stick-slip cycles of the block with the load point at v0 (run_cycles of the DrivenBlock).
inline CyclesResult run_cycles(const AnyBlock& block, double v0, long n_events, Method method, const Tolerances& tol,
                               std::size_t samples_per_event) {
  return visit_block(
      [&](const auto& b) {
        return run_cycles(
            DrivenBlock<typename std::decay_t<decltype(b)>::law_type, typename std::decay_t<decltype(b)>::evolution_type>{
                b, v0},
            n_events, method, tol, samples_per_event);
      },
      block);
}

}  // namespace gouge::slider

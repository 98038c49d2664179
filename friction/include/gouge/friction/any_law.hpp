// SPDX-License-Identifier: MIT
// The one run-time choice of a friction law: a steady law and an evolution law, each a std::variant whose
// alternatives are found by name. One visit() at the edge enters code templated on the concrete laws.
//
// Adding a law: write the type (steady.hpp or evolution.hpp, with name and parameters()) and add it to
// AnySteady or AnyEvolution below. Scenes (by name and parameter table), summaries and every solver of the
// slider reach it from there.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "gouge/friction/evolution.hpp"
#include "gouge/friction/rate_state.hpp"
#include "gouge/friction/steady.hpp"

namespace gouge::friction {

using AnySteady = std::variant<Constant, Power, Midi>;
using AnyEvolution = std::variant<LengthFree, SlipControlled, Mixed>;

// A complete friction law of the slider: mu relaxes by `evolution` towards mu_ss(I) of `steady`.
static_assert([]<class... L>(std::variant<L...>*) { return (Described<L> && ...); }(static_cast<AnySteady*>(nullptr)),
              "every steady law of AnySteady lists its parameters()");
static_assert([]<class... L>(std::variant<L...>*) { return (Described<L> && ...); }(static_cast<AnyEvolution*>(nullptr)),
              "every evolution law of AnyEvolution lists its parameters()");

struct AnyLaw {
  AnySteady steady{Constant{}};
  AnyEvolution evolution{LengthFree{}};
};

// Calls f(steady, evolution) with the concrete laws: the one place where the run-time choice is resolved.
template <class F>
decltype(auto) visit(F&& f, const AnyLaw& law) {
  return std::visit(std::forward<F>(f), law.steady, law.evolution);
}

namespace detail {
template <class Variant, std::size_t... k>
constexpr auto names_of(std::index_sequence<k...>) {
  return std::array<std::string_view, sizeof...(k)>{std::variant_alternative_t<k, Variant>::name...};
}
template <class Variant, std::size_t k = 0>
std::optional<Variant> make_by_name(std::string_view text) {
  if constexpr (k == std::variant_size_v<Variant>) {
    return std::nullopt;
  } else {
    using L = std::variant_alternative_t<k, Variant>;
    if (L::name == text) return Variant{std::in_place_index<k>, L{}};
    return make_by_name<Variant, k + 1>(text);
  }
}
}  // namespace detail

// The names of a law variant's alternatives, in order ("constant", "power", "midi").
template <class Variant>
constexpr auto law_names() {
  return detail::names_of<Variant>(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// The alternative called `text`, default-constructed (its default parameters), or nullopt.
template <class Variant>
std::optional<Variant> make_law(std::string_view text) {
  return detail::make_by_name<Variant>(text);
}

// The name of the alternative a variant holds.
template <class Variant>
std::string_view law_name(const Variant& law) {
  return std::visit([](const auto& l) -> std::string_view { return std::decay_t<decltype(l)>::name; }, law);
}

// "\"constant\", \"power\", \"midi\"": the allowed names, for messages.
template <class Variant>
std::string quoted_names() {
  std::string out;
  for (std::string_view n : law_names<Variant>()) out += (out.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  return out;
}

// Every evolution law's name, for a choice by name: the laws of mu (AnyEvolution: "length-free",
// "slip-controlled", "mixed"), then the state laws of rate-and-state (AnyStateEvolution: "aging", "slip").
inline std::vector<std::string> evolution_names() {
  std::vector<std::string> out;
  for (std::string_view n : law_names<AnyEvolution>()) out.emplace_back(n);
  for (std::string_view n : law_names<AnyStateEvolution>()) out.emplace_back(n);
  return out;
}

// Calls f(name, dimension, meaning, value) for each parameter of the law the variant holds; value is a
// double& for a mutable variant (to fill the law) and a const double& otherwise.
template <class Variant, class F>
void for_each_parameter(Variant&& law, F&& f) {
  std::visit(
      [&](auto& l) {
        for (const auto& p : std::decay_t<decltype(l)>::parameters()) f(p.name, p.dimension, p.meaning, l.*p.value);
      },
      std::forward<Variant>(law));
}

// The paper's law (Hatano 2009): the length-free evolution (eq. 8) with tau from eq. 6 at c = 1.0 (Fig. 3a:
// c = 1.0 +- 0.1) and the steady law of Fig. 4, mu_ss = 0.3 + 0.2 I^0.3 (eq. 14, Discussion). tau is given
// in the caller's time unit (C = Omega tau = 1 in Fig. 4).
inline constexpr double paper_c = 1.0;
inline AnyLaw paper_law(double tau) { return {Power{0.3, 0.2, 0.3}, LengthFree{tau}}; }

}  // namespace gouge::friction

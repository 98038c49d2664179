// SPDX-License-Identifier: MIT
// The parameter table of a law: each field's name, its place in the law's struct and its physical dimension.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>

namespace gouge::friction {

// What a parameter measures, so that a caller converts units without knowing the law: a number, a time
// (tau: converted with the caller's time unit) or a length (D_c: with its length unit).
enum class Dimension { none, time, length };

// One field of law type L: its name (the key a scene gives it), the member it fills, its dimension and a
// one-line meaning with its allowed range (the range itself is checked where the law is used).
template <class L>
struct Parameter {
  std::string_view name;
  double L::*value;
  Dimension dimension;
  std::string_view meaning;
};

// A law that lists its parameters: static parameters() returns a range of Parameter<L>. Every law of AnyLaw
// is one (a scene is read and a summary written from the table); a law used only from C++ need not be.
template <class L>
concept Described = requires {
  { L::parameters().size() } -> std::convertible_to<std::size_t>;
  { L::parameters()[0] } -> std::convertible_to<Parameter<L>>;
};

}  // namespace gouge::friction

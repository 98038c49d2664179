// SPDX-License-Identifier: MIT
// The choice of how the tangential spring follows a contact at the Coulomb limit (Scene::sliding_rule).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace gouge::dem {

/// How the tangential spring follows a contact that reaches the Coulomb limit mu_e|F_n| (pair/law.hpp).
enum class SlidingRule : std::uint8_t {
    /// Hatano (2009), Model section: Delta is integrated only while the contact rolls, k_t|Delta| < mu_e|F_n| or
    /// Delta·v_t < 0. Past the limit the force is mu_e|F_n| against the slip v_t, and the spring is kept on the
    /// limit along it.
    paper = 0,
    /// LAMMPS `pair granular ... tangential linear_history` without tangential damping (for runs matched against
    /// LAMMPS): Delta is always integrated; past the limit it is shortened along itself to the limit, and
    /// F_t = -k_t Delta.
    linear_history = 1,
};

/// The rule's name in scenes: "paper" or "linear_history".
[[nodiscard]] constexpr std::string_view name(SlidingRule r) noexcept {
    return r == SlidingRule::linear_history ? "linear_history" : "paper";
}
/// The rule of that name, or nothing.
[[nodiscard]] constexpr std::optional<SlidingRule> sliding_rule_named(std::string_view s) noexcept {
    if (s == "paper") return SlidingRule::paper;
    if (s == "linear_history") return SlidingRule::linear_history;
    return std::nullopt;
}

}  // namespace gouge::dem

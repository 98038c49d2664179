// SPDX-License-Identifier: MIT
// Scene validation (one function, one message format) and the derived grain count.
#include <gouge/dem/errors.hpp>
#include <gouge/dem/scene.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace gouge::dem {
namespace {

[[noreturn]] void fail(const char* field, double value, const char* range) { throw InvalidParameter(field, value, range); }

void require(bool ok, const char* field, double value, const char* range) {
    if (!ok || !std::isfinite(value)) fail(field, value, range);
}

}  // namespace

void validate(const Scene& s) {
    require(s.L >= 3.0, "L", s.L, "L >= 3 (d)");
    require(s.H > 0.0, "H", s.H, "H > 0 (d)");
    if (s.n_grains < 0) fail("n_grains", static_cast<double>(s.n_grains), "n_grains >= 0 (0 = derive from H)");
    require(s.packing_fraction > 0.0 && s.packing_fraction <= 0.74, "packing_fraction", s.packing_fraction,
            "0 < packing_fraction <= 0.74");
    require(s.P > 0.0, "P", s.P, "P > 0 (k/d)");
    require(true, "V", s.V, "finite");
    require(s.wall_mass > 0.0, "wall_mass", s.wall_mass, "wall_mass > 0 (m)");
    require(s.k > 0.0, "k", s.k, "k > 0");
    require(s.k_t >= 0.0, "k_t", s.k_t, "k_t >= 0");
    require(s.mu_e >= 0.0, "mu_e", s.mu_e, "mu_e >= 0");
    require(s.zeta >= 0.0, "zeta", s.zeta, "zeta >= 0");
    require(s.m > 0.0, "m", s.m, "m > 0");
    if (s.sliding_rule != SlidingRule::paper && s.sliding_rule != SlidingRule::linear_history)
        fail("sliding_rule", static_cast<double>(s.sliding_rule), "paper (0) or linear_history (1)");
    require(s.dt > 0.0 && s.dt <= 0.2, "dt", s.dt, "0 < dt <= 0.2 (sqrt(m/k); collision time ~2.2)");
    require(s.skin > 0.0 && 1.0 + s.skin < 0.5 * s.L, "skin", s.skin, "0 < skin < L/2 - 1 (d)");
    require(s.max_overlap > 0.0 && s.max_overlap < 1.0, "max_overlap", s.max_overlap, "0 < max_overlap < 1 (d)");
    require(s.wall_jitter >= 0.0 && s.wall_jitter < 0.5, "wall_jitter", s.wall_jitter, "0 <= wall_jitter < 0.5 (d)");
    require(s.insert_packing_fraction > 0.0 && s.insert_packing_fraction <= 0.4, "insert_packing_fraction",
            s.insert_packing_fraction, "0 < insert_packing_fraction <= 0.4");
    require(s.prepare_max_time > 0.0, "prepare_max_time", s.prepare_max_time, "prepare_max_time > 0");
    require(s.settle_time >= 0.0, "settle_time", s.settle_time, "settle_time >= 0");
    require(s.settle_pressure_tol > 0.0, "settle_pressure_tol", s.settle_pressure_tol, "settle_pressure_tol > 0");
    require(s.settle_kinetic_energy > 0.0, "settle_kinetic_energy", s.settle_kinetic_energy, "settle_kinetic_energy > 0");
    require(s.compress_speed_max > 0.0, "compress_speed_max", s.compress_speed_max, "compress_speed_max > 0");
    require(s.compress_wall_mass > 0.0, "compress_wall_mass", s.compress_wall_mass, "compress_wall_mass > 0 (m)");
    if (grain_count(s) > 100'000'000)
        fail("n_grains", static_cast<double>(grain_count(s)), "at most 1e8 grains (32-bit pair indices)");
}

std::int64_t grain_count(const Scene& s) {
    if (s.n_grains > 0) return s.n_grains;
    // Mean grain volume of the 50/50 mix of diameters 0.7 and 1.0: (pi/6)(0.7^3 + 1)/2.
    const double v_mean = std::numbers::pi / 6.0 * (0.343 + 1.0) / 2.0;
    const double n = s.L * s.L * s.H * s.packing_fraction / v_mean;
    const auto half = static_cast<std::int64_t>(std::llround(0.5 * n));
    return 2 * (half < 1 ? 1 : half);
}

}  // namespace gouge::dem

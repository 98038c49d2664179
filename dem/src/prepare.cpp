// SPDX-License-Identifier: MIT
// Simulation::prepare: the compression protocol (the top wall free in z under P until the packing has settled),
// then the start of the shear.
#include "engine.hpp"

#include <gouge/dem/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gouge::dem {

bool Simulation::prepare() {
    Impl& s = *impl_;
    if (!s.scene.walls) throw InvalidParameter("Scene.walls = false: prepare() needs walls; allowed: true");
    s.phase = Phase::Compressing;
    s.walls.V_x = 0.0;
    const double PL2 = s.scene.P * s.scene.L * s.scene.L;
    const auto window = std::max<std::int64_t>(1, std::llround(10.0 / s.scene.dt));  // 10 time units
    const auto needed = static_cast<std::int64_t>(std::ceil(s.scene.settle_time / (10.0)));
    std::int64_t good_windows = 0;
    bool settled = false;
    const double t_end = s.t + s.scene.prepare_max_time;
    while (s.t < t_end) {
        double fz_sum = 0.0;
        auto sum = [&]() noexcept { fz_sum += s.walls.F_z; };
        s.advance(window, StepHook::of(sum));
        const double fz_mean = fz_sum / static_cast<double>(window);
        const double ke = s.parts.kinetic_energy(s.scene.m) / static_cast<double>(s.parts.n_grain);
        const bool ok = std::abs(fz_mean - PL2) < s.scene.settle_pressure_tol * PL2 &&
                        ke < s.scene.settle_kinetic_energy * s.scene.P;
        good_windows = ok ? good_windows + 1 : 0;
        if (good_windows > needed) { settled = true; break; }
    }
    s.phase = Phase::Shearing;
    // The light preparation wall rattles at ~1e-3 d sqrt(k/m); carried over to the real wall mass that
    // momentum would be wall_mass/compress_wall_mass times larger and start a slow wall oscillation.
    s.walls.top_Vz = 0.0;
    s.walls.V_x = s.scene.V;
    s.walls.slip_origin = s.walls.top_X;
    for (std::size_t p = s.parts.top_begin(); p < s.parts.n_total; ++p) s.parts.v[p].x() = s.walls.V_x;
    return settled;
}

}  // namespace gouge::dem

// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the two rough walls and the pressure-controlled top wall.
//
// Each wall is a square lattice of d = 1 grains, floor(L) x floor(L) at spacing a = L/floor(L) in [1, 1.5),
// each grain displaced in z by a uniform random offset in ±wall_jitter; the wall grains are particles (the last
// ones of the arrays, particles.hpp) and touch the gouge grains through the grain contact law. The bottom wall is
// fixed (centre plane z = 0). The top wall moves at the imposed x velocity V, is fixed in y, does not rotate, and
// obeys
//     M Z''_top = F_z - P L^2
// (the paper's M H'' = F_z - P L^2, the bottom wall being fixed), F_z the z force of the grains on the top-wall
// grains, integrated by velocity Verlet with the grains (kick, drift).
#pragma once

#include <gouge/dem/box.hpp>
#include <gouge/dem/scene.hpp>
#include <gouge/dem/simulation.hpp>

#include "particles.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <random>
#include <vector>

namespace gouge::dem::detail {

struct Walls {
    std::vector<Eigen::Vector3d> local;  ///< wall grains (bottom, then top): (x, y, dz) in their wall's frame
    // The top wall's frame at (top_X, ., top_Z) moving at (V_x, 0, top_Vz), and the grains' force on it. Written
    // every step by the team's last thread: on cache lines of their own.
    alignas(64) double top_X = 0.0, top_Z = 0.0, top_Vz = 0.0, V_x = 0.0, slip_origin = 0.0;
    double F_x = 0.0, F_z = 0.0;
    double top_X_build = 0.0, top_Z_build = 0.0;  ///< top_X, top_Z at the last neighbour-list rebuild

    /// The lattice of both walls (if scene.walls) with its jitter from rng, the top frame at z = top_z. Returns
    /// the grains per wall (0 without walls).
    std::size_t build(const Scene& scene, std::mt19937_64& rng, double top_z);
    /// The bottom wall's grains into the particle arrays (once: it never moves).
    void place_bottom(Particles& p) const noexcept;
    /// The top wall's grains at the frame's position, with its velocity.
    void place_top(Particles& p, const PeriodicBox& box) const noexcept;
    /// The top wall's grains' velocity (V_x, 0, top_Vz).
    void set_top_velocity(Particles& p) const noexcept;
    /// F_x, F_z: the force of the grains on the top wall (the sum over its grains).
    void sum_forces(const Particles& p) noexcept;
    /// Half kick of the top wall's z velocity by h. While compressing (prepare), a light wall
    /// (compress_wall_mass) with its speed capped at compress_speed_max.
    void kick(const Scene& scene, Phase phase, double h) noexcept;
    /// Drift of the top frame by dt.
    void drift(double dt) noexcept {
        top_X += dt * V_x;
        top_Z += dt * top_Vz;
    }
    void mark_rebuild() noexcept {
        top_X_build = top_X;
        top_Z_build = top_Z;
    }
    /// Squared displacement of the top frame since the last rebuild.
    [[nodiscard]] double displacement2() const noexcept {
        const double dX = top_X - top_X_build, dZ = top_Z - top_Z_build;
        return dX * dX + dZ * dZ;
    }
};

}  // namespace gouge::dem::detail

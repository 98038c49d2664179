// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the particles as a structure of arrays, one contiguous array per
// quantity. Storage order: the gouge grains [0, n_grain), then the bottom-wall grains, then the top-wall grains
// (n_total in all). Wall grains have infinite mass (inv_inertia 0, no kick), zero spin and their wall's velocity.
#pragma once

#include "parallel/lines.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace gouge::dem::detail {

/// Particle and pair indices (32 bits: half the memory of the neighbour list; validate() allows at most 1e8 grains).
using index_t = std::uint32_t;

/// Radius of the wall grains: they have diameter d = 1.
inline constexpr double wall_radius = 0.5;

struct Particles {
    std::size_t n_grain = 0, n_bottom = 0, n_top = 0, n_total = 0;
    // Every array here that the time-stepping team touches each step is whole cache lines (LineAllocator).
    LineVector<Eigen::Vector3d> x, v, w, f, tq;  ///< position (x, y in [0, L)), velocity, spin, force, torque
    LineVector<double> rad, inv_inertia;         ///< radius; 1/I of the grains, 0 for wall grains
    LineVector<double> rad3, h_inv_I3;           ///< R and (dt/2) / I once per component (the integrator's flat loops)
    LineVector<double> h_inv_I;                  ///< (dt/2) / I per grain (the integrator's AVX2 blocks)

    [[nodiscard]] bool is_wall(std::size_t p) const noexcept { return p >= n_grain; }
    [[nodiscard]] std::size_t top_begin() const noexcept { return n_grain + n_bottom; }

    /// With the grains' x and rad set and the wall counts given: every array sized for n_total particles (the new
    /// ones at rest, wall grains of radius wall_radius), and the inertia terms for grain mass m and time step dt.
    void allocate(double m, double dt);
    /// inv_inertia of the grains (I = (2/5) m R^2), h_inv_I and the per-component copies rad3, h_inv_I3.
    void set_inertia(double m, double dt);
    /// Translational + rotational kinetic energy of the gouge grains.
    [[nodiscard]] double kinetic_energy(double m) const noexcept;
};

}  // namespace gouge::dem::detail

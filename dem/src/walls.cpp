// SPDX-License-Identifier: MIT
// The walls: lattice, placement, the force on the top wall and its equation of motion. See walls.hpp.
#include "walls.hpp"

#include <algorithm>
#include <cmath>

namespace gouge::dem::detail {

using Eigen::Vector3d;

std::size_t Walls::build(const Scene& scene, std::mt19937_64& rng, double top_z) {
    if (!scene.walls) return 0;
    // Rough wall: square lattice of d = 1 spheres, spacing a = L/floor(L) in [1, 1.5) (touching for integer L),
    // each displaced in z by uniform ±wall_jitter. Small grains (0.7) cannot pass through a lattice hole for
    // a < 1.2 (diagonal gap a*sqrt(2) - 1 < 0.7); validate() keeps L >= 3 so a <= 1.33, and the jitter plus the
    // hollows give the roughness.
    const auto nw = static_cast<std::size_t>(std::floor(scene.L));
    const double a = scene.L / static_cast<double>(nw);
    std::uniform_real_distribution<double> jit(-scene.wall_jitter, scene.wall_jitter);
    for (int wall = 0; wall < 2; ++wall)
        for (std::size_t iy = 0; iy < nw; ++iy)
            for (std::size_t ix = 0; ix < nw; ++ix)
                local.emplace_back((ix + 0.5) * a, (iy + 0.5) * a, scene.wall_jitter > 0 ? jit(rng) : 0.0);
    top_Z = top_z;
    return nw * nw;
}

// (Rewriting the fixed bottom wall every step would also make every other thread re-fetch its grains' lines.)
void Walls::place_bottom(Particles& p) const noexcept {
    for (std::size_t q = 0; q < p.n_bottom; ++q) {
        const Vector3d& l = local[q];
        p.x[p.n_grain + q] = Vector3d(l.x(), l.y(), l.z());
        p.v[p.n_grain + q].setZero();
    }
}

void Walls::place_top(Particles& p, const PeriodicBox& box) const noexcept {
    for (std::size_t q = 0; q < p.n_top; ++q) {
        const Vector3d& l = local[p.n_bottom + q];
        const std::size_t i = p.top_begin() + q;
        p.x[i] = Vector3d(box.wrap(l.x() + top_X), l.y(), top_Z + l.z());
        p.v[i] = Vector3d(V_x, 0.0, top_Vz);
    }
}

void Walls::set_top_velocity(Particles& p) const noexcept {
    for (std::size_t i = p.top_begin(); i < p.n_total; ++i) p.v[i] = Vector3d(V_x, 0.0, top_Vz);
}

void Walls::sum_forces(const Particles& p) noexcept {
    F_x = F_z = 0.0;
    for (std::size_t i = p.top_begin(); i < p.n_total; ++i) {
        F_x += p.f[i].x();
        F_z += p.f[i].z();
    }
}

void Walls::kick(const Scene& scene, Phase phase, double h) noexcept {
    if (!scene.walls) return;
    // While compressing, a light wall (compress_wall_mass) and a speed cap: the loose pack is not rammed, and the
    // wall-on-packing oscillation is fast enough for the contact damping to kill it quickly. The settled packing
    // is static, so the preparation wall mass does not matter afterwards.
    const bool compressing = phase == Phase::Compressing;
    top_Vz += h * (F_z - scene.P * scene.L * scene.L) / (compressing ? scene.compress_wall_mass : scene.wall_mass);
    if (compressing) top_Vz = std::clamp(top_Vz, -scene.compress_speed_max, scene.compress_speed_max);
}

}  // namespace gouge::dem::detail

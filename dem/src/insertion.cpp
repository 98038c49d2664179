// SPDX-License-Identifier: MIT
// Insertion of the grains: random sequential insertion into a loose layer, or hand-placed grains; then the walls.
// See insertion.hpp.
#include "insertion.hpp"

#include <gouge/dem/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

namespace gouge::dem::detail {

using Eigen::Vector3d;

namespace {
// Both walls (if any) above and below the grains, the top frame at z = top_z, and every array sized.
void place(const Scene& scene, const PeriodicBox& box, std::mt19937_64& rng, double top_z, Particles& P, Walls& walls) {
    P.n_bottom = P.n_top = walls.build(scene, rng, top_z);
    P.allocate(scene.m, scene.dt);
    walls.place_bottom(P);
    walls.place_top(P, box);
}
}  // namespace

void insert_grains(const Scene& scene, const PeriodicBox& box, std::mt19937_64& rng, Particles& P, Walls& walls) {
    P.n_grain = static_cast<std::size_t>(grain_count(scene));
    const double L = scene.L;
    const double v_mean = std::numbers::pi / 6.0 * (0.343 + 1.0) / 2.0;
    const double h_ins = static_cast<double>(P.n_grain) * v_mean / (L * L * scene.insert_packing_fraction);
    const double z_lo = scene.walls ? wall_radius + scene.wall_jitter : 0.0;  // bottom surface (max)
    const double z_hi = z_lo + h_ins;
    P.rad.resize(P.n_grain);
    for (std::size_t p = 0; p < P.n_grain; ++p) P.rad[p] = p < P.n_grain / 2 ? 0.5 : 0.35;  // large first
    P.x.resize(P.n_grain);
    // Random sequential insertion with overlap checks through a cell grid (cell >= 1 = max diameter).
    const auto nc = static_cast<std::size_t>(std::max(1.0, std::floor(L)));
    const auto nz = static_cast<std::size_t>(std::max(1.0, std::floor(h_ins)));
    const double cxy = L / static_cast<double>(nc), cz = h_ins / static_cast<double>(nz);
    std::vector<std::vector<index_t>> grid(nc * nc * nz);
    auto cell = [&](const Vector3d& r, std::size_t& ix, std::size_t& iy, std::size_t& iz) {
        ix = std::min(nc - 1, static_cast<std::size_t>(r.x() / cxy));
        iy = std::min(nc - 1, static_cast<std::size_t>(r.y() / cxy));
        iz = std::min(nz - 1, static_cast<std::size_t>(std::max(0.0, r.z() - z_lo) / cz));
    };
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (std::size_t p = 0; p < P.n_grain; ++p) {
        const double R = P.rad[p];
        bool placed = false;
        for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
            const Vector3d r(u01(rng) * L, u01(rng) * L, z_lo + R + u01(rng) * (h_ins - 2 * R));
            std::size_t ix, iy, iz;
            cell(r, ix, iy, iz);
            bool ok = true;
            for (int dz = -1; dz <= 1 && ok; ++dz) {
                const auto jz = static_cast<std::ptrdiff_t>(iz) + dz;
                if (jz < 0 || jz >= static_cast<std::ptrdiff_t>(nz)) continue;
                for (int dy = -1; dy <= 1 && ok; ++dy)
                    for (int dx = -1; dx <= 1 && ok; ++dx) {
                        const std::size_t jx = (ix + nc + dx) % nc, jy = (iy + nc + dy) % nc;
                        for (index_t q : grid[(static_cast<std::size_t>(jz) * nc + jy) * nc + jx]) {
                            const double s = R + P.rad[q];
                            if (box.minimum_image(r - P.x[q]).squaredNorm() < s * s) {
                                ok = false;
                                break;
                            }
                        }
                    }
            }
            if (ok) {
                P.x[p] = r;
                grid[(iz * nc + iy) * nc + ix].push_back(static_cast<index_t>(p));
                placed = true;
            }
        }
        if (!placed)
            throw InvalidParameter(
                "insert_packing_fraction", scene.insert_packing_fraction,
                "a looser packing (e.g. <= 0.3): random insertion failed to place grain " + std::to_string(p));
    }
    // Spatial order (z, y, x cells) for cache locality of the force loop; radii travel with positions.
    std::vector<std::size_t> order(P.n_grain);
    std::iota(order.begin(), order.end(), 0);
    std::vector<std::size_t> key(P.n_grain);
    for (std::size_t p = 0; p < P.n_grain; ++p) {
        std::size_t ix, iy, iz;
        cell(P.x[p], ix, iy, iz);
        key[p] = (iz * nc + iy) * nc + ix;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    LineVector<Vector3d> xs(P.n_grain);
    LineVector<double> rs(P.n_grain);
    for (std::size_t p = 0; p < P.n_grain; ++p) {
        xs[p] = P.x[order[p]];
        rs[p] = P.rad[order[p]];
    }
    P.x = std::move(xs);
    P.rad = std::move(rs);
    place(scene, box, rng, z_hi + wall_radius + scene.wall_jitter, P, walls);
}

void take_grains(const Scene& scene, const PeriodicBox& box, const GrainState& g, Particles& P, Walls& walls) {
    const std::size_t n = g.position.size();
    auto bad = [](const std::string& field, const std::string& value, const std::string& allowed) {
        throw InvalidParameter(field, value, allowed, "GrainState");
    };
    const std::string entries = std::to_string(n) + " entries";
    if (n == 0) bad("position", "no entries", "at least one grain");
    if (g.radius.size() != n) bad("radius", std::to_string(g.radius.size()) + " entries", entries);
    if (!g.velocity.empty() && g.velocity.size() != n)
        bad("velocity", std::to_string(g.velocity.size()) + " entries", "none or " + entries);
    if (!g.angular_velocity.empty() && g.angular_velocity.size() != n)
        bad("angular_velocity", std::to_string(g.angular_velocity.size()) + " entries", "none or " + entries);
    for (double r : g.radius)
        if (!(r > 0.0 && r <= 0.5)) throw InvalidParameter("radius", r, "0 < radius <= 0.5 d", "GrainState");
    P.n_grain = n;
    P.x.resize(n);
    P.rad.assign(g.radius.begin(), g.radius.end());
    double z_max = -std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < n; ++p) {
        P.x[p] = box.wrap(g.position[p]);
        z_max = std::max(z_max, P.x[p].z() + P.rad[p]);
    }
    std::mt19937_64 rng(scene.seed);
    place(scene, box, rng, z_max + wall_radius + scene.wall_jitter, P, walls);
    for (std::size_t p = 0; p < n; ++p) {
        if (!g.velocity.empty()) P.v[p] = g.velocity[p];
        if (!g.angular_velocity.empty()) P.w[p] = g.angular_velocity[p];
    }
}

}  // namespace gouge::dem::detail

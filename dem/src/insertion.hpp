// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the initial grains and walls of a Simulation.
#pragma once

#include <gouge/dem/box.hpp>
#include <gouge/dem/scene.hpp>
#include <gouge/dem/simulation.hpp>

#include "particles.hpp"
#include "walls.hpp"

#include <random>

namespace gouge::dem::detail {

/// grain_count(scene) grains (half 1.0 d, half 0.7 d) by random sequential insertion without overlaps into a loose
/// layer at scene.insert_packing_fraction above the bottom wall (rng: std::mt19937_64 seeded with scene.seed),
/// stored in cell order (z, y, x) for the locality of the force loop; then the walls, the top one just above the
/// layer. Throws InvalidParameter if a grain finds no place.
void insert_grains(const Scene& scene, const PeriodicBox& box, std::mt19937_64& rng, Particles& P, Walls& walls);

/// The given grains as they are (x, y wrapped into [0, L)), then the walls (the top one at the highest grain top
/// + d/2 + wall_jitter). Throws InvalidParameter if the grains are inconsistent.
void take_grains(const Scene& scene, const PeriodicBox& box, const GrainState& g, Particles& P, Walls& walls);

}  // namespace gouge::dem::detail

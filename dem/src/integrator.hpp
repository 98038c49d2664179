// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the velocity-Verlet integrator of the grains, as passes over blocks of
// the particle arrays (Particles). Per step: half kick v += (dt/2m) f, w += (dt/2I) tau and drift x += dt v
// (kick_drift), the forces at the new positions with the half-step velocities (the damping and the tangential
// increment, as LAMMPS does), then torque tau = R c, the finiteness check and the second half kick
// (finish_direct). When another step follows in the same call, a step's finish and the next step's kick and drift
// are one pass over the grains (finish_kick_drift), with the same operations in the same order. Second order for
// the conservative part, first order in the damping. The top wall's z degree of freedom is integrated by the
// same scheme (walls.hpp).
//
// Every pass is a flat loop over the components (a SIMD loop without shuffles), compiled as clones for AVX2 and
// plain x86-64, and one loop over blocks of grains written once for the SIMD lane types (pair/lanes.hpp), run on
// blocks of eight grains with AVX-512 and of four with AVX2 where the CPU has them; all give the same bits.
#pragma once

#include <gouge/dem/box.hpp>

#include "isa.hpp"

#include <Eigen/Core>
#include <cstddef>

namespace gouge::dem::detail {

/// The SIMD block passes that the passes below run before their flat loops: those of the widest instruction set
/// the CPU has (AVX-512, then AVX2 for the rest: the engine's choice), none, or one set only where the CPU has it
/// (for tests: every set gives the flat loops' bits).
enum class BlockLanes { widest, none, avx2, avx512 };

/// First half kick and drift of grains [i0, i1): v += h_inv_m f, w += (dt/2) / I tau, x += dt v, x and y
/// wrapped into [0, L). rad, h_inv_I: R and (dt/2) / I per grain; h_inv_I3: (dt/2) / I per component; x_build:
/// the positions at the last neighbour-list rebuild. Returns the largest squared minimum-image displacement since.
double kick_drift(std::size_t i0, std::size_t i1, double h_inv_m, double dt, PeriodicBox b, const double* rad,
                  const double* h_inv_I, Eigen::Vector3d* v, Eigen::Vector3d* w, const Eigen::Vector3d* f,
                  const Eigen::Vector3d* tq, const double* h_inv_I3, Eigen::Vector3d* x, const float* x_build,
                  BlockLanes lanes = BlockLanes::widest) noexcept;

/// End of a force evaluation for grains [g0, g1) and wall grains [w0, w1): torque tau = R c (tq holds c), the
/// finiteness of the forces, and (if kick) the second half kick of the grains. rad3: R per component. Returns
/// false if a force is not finite.
bool finish_direct(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, bool kick, double h_inv_m,
                   const double* rad, const double* h_inv_I, const double* rad3, const double* h_inv_I3, Eigen::Vector3d* f,
                   Eigen::Vector3d* tq, Eigen::Vector3d* v, Eigen::Vector3d* w,
                   BlockLanes lanes = BlockLanes::widest) noexcept;

/// finish_direct with the kick, then, if the forces are finite, the next step's kick_drift, in one pass over the
/// grains (the same operations in the same order). Returns false if a force is not finite (then nothing is kicked
/// or moved); m2: as kick_drift's result.
bool finish_kick_drift(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, double h_inv_m, double dt,
                       PeriodicBox b, const double* rad, const double* h_inv_I, const double* rad3, const double* h_inv_I3,
                       const Eigen::Vector3d* f, Eigen::Vector3d* tq, Eigen::Vector3d* v, Eigen::Vector3d* w,
                       Eigen::Vector3d* x, const float* x_build, double& m2, BlockLanes lanes = BlockLanes::widest) noexcept;

}  // namespace gouge::dem::detail

// SPDX-License-Identifier: MIT
// Scene: every parameter of a DEM shear run (Hatano 2009, Model section), dimensionless with d = k = m = 1.
#pragma once

#include <gouge/dem/pair/sliding_rule.hpp>

#include <cstdint>

namespace gouge::dem {

/// Plain parameter struct. Units: lengths in d (diameter of the large grain), masses in m, stiffness in k,
/// hence time in sqrt(m/k), velocity in d·sqrt(k/m), force in k·d, pressure in k/d.
/// Defaults reproduce the paper (k_t = k/5, mu_e = 0.6, zeta = 1, M = 100 m, L = 10 d) except where noted.
struct Scene {
    // --- geometry -----------------------------------------------------------------------------------
    double L = 10.0;                ///< box edge in x and y (periodic), [d]; allowed 3 <= L
    double H = 12.0;                ///< target gouge thickness used to derive n_grains, [d]; > 0
    std::int64_t n_grains = 0;      ///< number of gouge grains (half 0.7 d, half 1.0 d); 0 = derive from H
    double packing_fraction = 0.6;  ///< packing fraction used to derive n_grains from H, (0, 0.74]
    bool walls = true;              ///< false: no walls, open in z (tests: momentum conservation, collisions)

    // --- loading ------------------------------------------------------------------------------------
    double P = 1e-3;           ///< normal pressure on the top wall, [k/d]; > 0
    double V = 1e-3;           ///< imposed x velocity of the top wall during shear, [d sqrt(k/m)]; finite
    double wall_mass = 100.0;  ///< mass M of the top wall in M Z'' = F_z - P L^2, [m]; > 0

    // --- contact law --------------------------------------------------------------------------------
    double k = 1.0;     ///< normal spring stiffness, [k]; > 0
    double k_t = 0.2;   ///< tangential spring stiffness, [k]; >= 0
    double mu_e = 0.6;  ///< grain-grain (and grain-wall) Coulomb friction coefficient; >= 0
    double zeta = 1.0;  ///< normal viscous damping coefficient, [sqrt(k m)]; >= 0
    double m = 1.0;     ///< mass of every grain (both sizes), [m]; > 0
    /// Tangential spring at the Coulomb limit: the paper's rule (default) or LAMMPS's linear_history truncation.
    SlidingRule sliding_rule = SlidingRule::paper;

    // --- numerics -----------------------------------------------------------------------------------
    double dt = 0.05;  ///< time step, [sqrt(m/k)]; 0 < dt <= 0.2 (collision time ~2.2)
    /// Verlet-list skin, [d]; 0 < skin and 1 + skin < L/2. Default 0.1: shorter lists outweigh the more
    /// frequent rebuilds at slow shear (L = 10, H = 12, V = 1e-3: -8 % instructions against 0.3). The list
    /// holds every touching pair whatever the skin, so the trajectory does not depend on it.
    double skin = 0.1;
    std::uint64_t seed = 1;    ///< seed of the std::mt19937_64 used for walls and insertion
    double max_overlap = 0.2;  ///< blow-up threshold: overlap h > max_overlap·d throws PhysicsFailure; (0, 1)
    double wall_jitter = 0.1;  ///< random z offset of wall grains, uniform in ±wall_jitter, [d]; [0, 0.5)

    // --- preparation (experiments::prepare) -------------------------------------------------------------
    double insert_packing_fraction = 0.3;  ///< packing fraction of the loose random insertion, (0, 0.4]
    double prepare_max_time = 4000.0;      ///< give up compressing after this time, [sqrt(m/k)]; > 0
    double settle_time = 50.0;             ///< settled = criteria hold continuously for this long; >= 0
    double settle_pressure_tol = 0.02;     ///< settled needs |F_z/L^2 - P| < tol·P (window mean); > 0
    double settle_kinetic_energy = 1e-4;   ///< settled needs kinetic energy per grain < this·P·d^3; > 0
    double compress_speed_max = 0.05;      ///< cap on the top-wall z speed while compressing, [d sqrt(k/m)]; > 0
    double compress_wall_mass = 1.0;       ///< top-wall mass used while compressing (settles faster), [m]; > 0
};

/// Check every field of a scene. Throws InvalidParameter naming the field, its value and the allowed range.
void validate(const Scene& scene);

/// Number of gouge grains a scene produces (n_grains, or derived from H, L and packing_fraction; even).
std::int64_t grain_count(const Scene& scene);

}  // namespace gouge::dem

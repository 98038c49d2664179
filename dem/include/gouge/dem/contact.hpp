// SPDX-License-Identifier: MIT
// Contact kernels (Hatano 2009, Model section; Cundall & Strack 1979): Hookean normal force with viscous
// damping and the Cundall–Strack tangential spring with a Coulomb cap. Pure functions of a const geometry.
//
// Sign conventions (all quantities are "on grain i from grain j"):
//   r_ij = r_i - r_j (minimum image), n = r_ij/|r_ij| points from j to i, overlap h = R_i + R_j - |r_ij| > 0.
//   v_ij = v_i - v_j; v_n = n·v_ij < 0 while the grains approach.
//   Relative velocity of the contact point of i with respect to that of j:
//     v_c = (v_i + w_i × (-R_i n)) - (v_j + w_j × (R_j n)) = v_ij - (R_i w_i + R_j w_j) × n,
//   and its tangential part v_t = v_c - n (n·v_c) = v_ij - n v_n - (R_i w_i + R_j w_j) × n.
//   (The paper prints "r'_ij - n·r'_ij + (R_i W_i + R_j W_j)/(R_i+R_j) × r_ij": the normal part must be
//   the vector n(n·v) and the rotational term has the opposite sign; both checked by the rolling test.)
//   Tangential displacement Delta = ∫ v_t dt while sticking: the slip of i relative to j; the spring force
//   on i is -k_t Delta. Torque on i: tau_i = (-R_i n) × F_t; on j: (-R_j n) × F_t (F_t on j is -F_t, arm +R_j n).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross product
#include <algorithm>
#include <cmath>

namespace gouge::dem {

/// Geometry and kinematics of one contact, computed once and passed by const reference to every kernel.
struct ContactGeometry {
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  ///< unit normal, from j to i
    double overlap = 0.0;                          ///< h = R_i + R_j - |r_ij|; > 0 in contact
    double v_n = 0.0;                              ///< n·(v_i - v_j); negative while approaching
    Eigen::Vector3d v_t = Eigen::Vector3d::Zero(); ///< tangential relative velocity of the contact points
    double R_i = 0.5;                              ///< radius of i
    double R_j = 0.5;                              ///< radius of j
};

/// Build the geometry of a contact from the minimum-image separation r_ij = r_i - r_j (|r_ij| > 0),
/// the relative velocity v_ij = v_i - v_j, the angular velocities and the radii.
[[nodiscard]] inline ContactGeometry make_geometry(const Eigen::Vector3d& r_ij, const Eigen::Vector3d& v_ij,
                                                   const Eigen::Vector3d& w_i, const Eigen::Vector3d& w_j,
                                                   double R_i, double R_j) noexcept {
    ContactGeometry g;
    const double dist = r_ij.norm();
    g.n = r_ij * (1.0 / dist);  // one division instead of three
    g.overlap = R_i + R_j - dist;
    g.v_n = g.n.dot(v_ij);
    g.v_t = v_ij - g.v_n * g.n - (R_i * w_i + R_j * w_j).cross(g.n);
    g.R_i = R_i;
    g.R_j = R_j;
    return g;
}

/// Hookean normal force with linear viscous damping: F_n = (k h - zeta v_n) n on i.
/// (The paper prints +zeta n·r'_ij; with r'_ij = v_ij that would pump energy in on approach, so the sign is
/// flipped to the dissipative form.) The magnitude is clamped at >= 0 ("repulsive only"): after the turning
/// point the damping term can exceed k h and would otherwise pull the grains together, an artificial
/// cohesion that dry rock powder does not have. Consequence: grains separate while h is still > 0.
struct HookeanNormal {
    double k = 1.0;     ///< normal stiffness
    double zeta = 1.0;  ///< damping coefficient

    /// Magnitude of the normal force on i along n, >= 0.
    [[nodiscard]] double magnitude(const ContactGeometry& g) const noexcept {
        return std::max(0.0, k * g.overlap - zeta * g.v_n);  // clamp: repulsive only (see above)
    }
};

/// Shared tangential-spring step 1: carry Delta into the current tangent plane (the contact turns between
/// steps). The component along n is removed and the magnitude restored, so a rigid rotation of the pair
/// neither creates nor destroys stored spring energy.
[[nodiscard]] inline Eigen::Vector3d project_to_tangent_plane(const Eigen::Vector3d& delta,
                                                              const Eigen::Vector3d& n) noexcept {
    const Eigen::Vector3d p = delta - n.dot(delta) * n;
    const double p2 = p.squaredNorm();
    // p2 == 0 (Delta parallel to n, or Delta == 0): nothing to rescale.
    return p2 > 0.0 ? Eigen::Vector3d(p * std::sqrt(delta.squaredNorm() / p2)) : p;
}

/// Result of the tangential kernel for one contact and one time step.
struct TangentialResult {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< tangential force on i
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();  ///< updated spring displacement (store it back)
    bool sliding = false;                              ///< true when the force sits on the Coulomb cap
};

/// Cundall–Strack tangential law (Hatano 2009): Delta += v_t dt only while the contact sticks, i.e.
/// k_t|Delta| < mu_e|F_n| or Delta·v_t < 0; F_t = -k_t Delta while sticking; sliding: |F_t| = mu_e|F_n|
/// opposing the slip v_t. (The paper prints "+k_t Delta" and "+mu_e|F_n| v_t/|v_t|": those would drive the
/// slip; the force on i must oppose i's slip relative to j.) After the increment the Coulomb test caps the
/// force exactly at mu_e|F_n|; a sliding contact keeps its spring at the cap, Delta = (mu_e|F_n|/k_t) s with
/// s the slip direction, so sticking resumes smoothly when the slip reverses or F_n grows.
struct CundallStrack {
    double k_t = 0.2;   ///< tangential stiffness
    double mu_e = 0.6;  ///< Coulomb coefficient

    [[nodiscard]] TangentialResult operator()(const ContactGeometry& g, const Eigen::Vector3d& delta_old,
                                              double f_n, double dt) const noexcept {
        TangentialResult r;
        r.delta = project_to_tangent_plane(delta_old, g.n);                   // step 1: tangent plane
        const double f_max = mu_e * f_n;                                      // f_n >= 0 (clamped)
        const double ft2_old = k_t * k_t * r.delta.squaredNorm();
        if (ft2_old < f_max * f_max || r.delta.dot(g.v_t) < 0.0) r.delta += dt * g.v_t;  // step 2: stick
        const double d2 = r.delta.squaredNorm();
        if (k_t * k_t * d2 <= f_max * f_max) {                                // step 3: Coulomb test
            r.force = -k_t * r.delta;
            return r;
        }
        // Sliding. Direction of slip: v_t; if the grains do not slip now (v_t = 0) the spring direction.
        const double s2 = g.v_t.squaredNorm();
        const Eigen::Vector3d s = s2 > 0.0 ? Eigen::Vector3d(g.v_t / std::sqrt(s2))
                                           : Eigen::Vector3d(r.delta / std::sqrt(d2));  // d2 > 0 here
        r.force = -f_max * s;
        r.delta = (f_max / k_t) * s;  // k_t > 0 here: k_t == 0 always passes the Coulomb test
        r.sliding = true;
        return r;
    }
};

/// Result of the full contact law for one pair.
struct PairResult {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< total force on i (on j: minus this)
    Eigen::Vector3d arm_cross = Eigen::Vector3d::Zero(); ///< c = -n × F_t: torque on i is R_i c, on j R_j c
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();   ///< updated tangential spring
    double f_n = 0.0;                                  ///< normal force magnitude (>= 0)
    bool sliding = false;
};

/// The grain contact law used for grain-grain and grain-wall contacts alike: normal then tangential.
struct ContactLaw {
    HookeanNormal normal;
    CundallStrack tangential;

    [[nodiscard]] PairResult operator()(const ContactGeometry& g, const Eigen::Vector3d& delta_old,
                                        double dt) const noexcept {
        PairResult p;
        p.f_n = normal.magnitude(g);
        const TangentialResult t = tangential(g, delta_old, p.f_n, dt);
        p.force = p.f_n * g.n + t.force;
        p.arm_cross = -g.n.cross(t.force);
        p.delta = t.delta;
        p.sliding = t.sliding;
        return p;
    }
};

}  // namespace gouge::dem

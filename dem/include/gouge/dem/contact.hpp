// SPDX-License-Identifier: MIT
// The public contact law (Hatano 2009, Model section; Cundall & Strack 1979) on Eigen vectors: Hookean normal
// force with viscous damping and the Cundall–Strack tangential spring with a Coulomb limit. Each function
// evaluates the one written law of pair/law.hpp (the same that the engine's kernels run) on doubles, so these
// are the reference the kernels are tested against. Pure functions of a const geometry.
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

#include <gouge/dem/pair/law.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products (for users of these types)

namespace gouge::dem {

/// Geometry and kinematics of one contact, computed once and passed by const reference to every kernel.
struct ContactGeometry {
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();   ///< unit normal, from j to i
    double overlap = 0.0;                           ///< h = R_i + R_j - |r_ij|; > 0 in contact
    double v_n = 0.0;                               ///< n·(v_i - v_j); negative while approaching
    Eigen::Vector3d v_t = Eigen::Vector3d::Zero();  ///< tangential relative velocity of the contact points
    double R_i = 0.5;                               ///< radius of i
    double R_j = 0.5;                               ///< radius of j
};

namespace pair {
/// Conversions between Eigen vectors and the law's three lanes.
[[nodiscard]] inline Vec3<double> lanes_of(const Eigen::Vector3d& a) noexcept { return {a.x(), a.y(), a.z()}; }
[[nodiscard]] inline Eigen::Vector3d eigen_of(const Vec3<double>& a) noexcept { return {a.x, a.y, a.z}; }
}  // namespace pair

/// Build the geometry of a contact from the minimum-image separation r_ij = r_i - r_j (|r_ij| > 0),
/// the relative velocity v_ij = v_i - v_j, the angular velocities and the radii.
[[nodiscard]] inline ContactGeometry make_geometry(const Eigen::Vector3d& r_ij, const Eigen::Vector3d& v_ij,
                                                   const Eigen::Vector3d& w_i, const Eigen::Vector3d& w_j, double R_i,
                                                   double R_j) noexcept {
    const pair::Normal<double> nrm = pair::normal_of(pair::lanes_of(r_ij), R_i, R_j);
    const pair::Vec3<double> arm{pair::spin_arm(R_i, w_i.x(), R_j, w_j.x()), pair::spin_arm(R_i, w_i.y(), R_j, w_j.y()),
                                 pair::spin_arm(R_i, w_i.z(), R_j, w_j.z())};
    const pair::Motion<double> mot = pair::motion_of(pair::lanes_of(v_ij), arm, nrm.n);
    ContactGeometry g;
    g.n = pair::eigen_of(nrm.n);
    g.overlap = nrm.overlap;
    g.v_n = mot.v_n;
    g.v_t = pair::eigen_of(mot.v_t);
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
        return pair::normal_force(pair::constants(k, zeta, 0.0, 0.0, 0.0), g.overlap, g.v_n);
    }
};

/// Tangential-spring step 1 (pair::rotate_spring): carry Delta into the current tangent plane (the contact turns
/// between steps). The component along n is removed and the magnitude restored, so a rigid rotation of the pair
/// neither creates nor destroys stored spring energy.
[[nodiscard]] inline Eigen::Vector3d project_to_tangent_plane(const Eigen::Vector3d& delta,
                                                              const Eigen::Vector3d& n) noexcept {
    return pair::eigen_of(pair::rotate_spring(pair::lanes_of(delta), pair::lanes_of(n)));
}

/// Result of the tangential kernel for one contact and one time step.
struct TangentialResult {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< tangential force on i
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();  ///< updated spring displacement (store it back)
    bool sliding = false;                             ///< true when the force sits on the Coulomb cap
};

/// Cundall–Strack tangential law (Hatano 2009), with the sliding rule of `rule` (SlidingRule, pair/law.hpp).
/// paper: Delta += v_t dt only while the contact sticks, i.e. k_t|Delta| < mu_e|F_n| or Delta·v_t < 0;
/// F_t = -k_t Delta while sticking; sliding: |F_t| = mu_e|F_n| opposing the slip v_t. (The paper prints "+k_t Delta"
/// and "+mu_e|F_n| v_t/|v_t|": those would drive the slip; the force on i must oppose i's slip relative to j.)
/// After the increment the Coulomb test caps the force exactly at mu_e|F_n|; a sliding contact keeps its spring at
/// the cap, Delta = (mu_e|F_n|/k_t) s with s the slip direction, so sticking resumes smoothly when the slip reverses
/// or F_n grows. linear_history: Delta += v_t dt always; past the cap Delta is shortened along itself to it.
struct CundallStrack {
    double k_t = 0.2;   ///< tangential stiffness
    double mu_e = 0.6;  ///< Coulomb coefficient
    SlidingRule rule = SlidingRule::paper;

    [[nodiscard]] TangentialResult operator()(const ContactGeometry& g, const Eigen::Vector3d& delta_old, double f_n,
                                              double dt) const noexcept {
        return rule == SlidingRule::paper ? step<SlidingRule::paper>(g, delta_old, f_n, dt)
                                          : step<SlidingRule::linear_history>(g, delta_old, f_n, dt);
    }

private:
    template <SlidingRule R>
    [[nodiscard]] TangentialResult step(const ContactGeometry& g, const Eigen::Vector3d& delta_old, double f_n,
                                        double dt) const noexcept {
        const pair::Constants<double> c = pair::constants(0.0, 0.0, k_t, mu_e, dt);
        const pair::Vec3<double> v_t = pair::lanes_of(g.v_t);
        const auto t = pair::trial<R>(c, pair::rotate_spring(pair::lanes_of(delta_old), pair::lanes_of(g.n)), v_t, f_n);
        TangentialResult r;
        if (t.stick) {
            r.force = pair::eigen_of(pair::spring_force(c, t.delta));
            r.delta = pair::eigen_of(t.delta);
            return r;
        }
        const pair::Slide<double> s = pair::slide<R>(c, v_t, t.delta, t.f_max);
        r.force = pair::eigen_of(s.force);
        r.delta = pair::eigen_of(s.delta);
        r.sliding = true;
        return r;
    }
};

/// Result of the full contact law for one pair.
struct PairResult {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();      ///< total force on i (on j: minus this)
    Eigen::Vector3d arm_cross = Eigen::Vector3d::Zero();  ///< c = -n × F_t: torque on i is R_i c, on j R_j c
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();      ///< updated tangential spring
    double f_n = 0.0;                                     ///< normal force magnitude (>= 0)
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
        const pair::Force<double> total = pair::total(p.f_n, pair::lanes_of(g.n), pair::lanes_of(t.force));
        p.force = pair::eigen_of(total.F);
        p.arm_cross = pair::eigen_of(total.C);
        p.delta = t.delta;
        p.sliding = t.sliding;
        return p;
    }

    /// The law's parameters in lanes of doubles for a time step dt (what the engine's kernels read).
    [[nodiscard]] pair::Constants<double> constants(double dt) const noexcept {
        return pair::constants(normal.k, normal.zeta, tangential.k_t, tangential.mu_e, dt);
    }
};

}  // namespace gouge::dem

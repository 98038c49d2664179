// SPDX-License-Identifier: MIT
// The grain contact law, written once for any lane type: Hookean normal spring with viscous damping and the
// Cundall–Strack tangential spring with a Coulomb limit (Hatano 2009, Model section; Cundall & Strack 1979).
// The public ContactLaw (contact.hpp) evaluates it on doubles; the engine's pair kernels evaluate it on the
// packed touching pairs, on doubles in a SIMD loop and on vectors of four or eight lanes (dem/src/pair/lanes.hpp).
//
// Sign conventions (all quantities "on grain i from grain j"):
//   r = r_i - r_j (minimum image), n = r/|r| from j to i, overlap h = R_i + R_j - |r| > 0 in contact.
//   v = v_i - v_j, v_n = n·v < 0 while the grains approach.
//   Contact-point velocity of i relative to j: v - (R_i w_i + R_j w_j) × n; its tangential part
//   v_t = v - n v_n - (R_i w_i + R_j w_j) × n.
//   Delta: the tangential spring, the slip of i relative to j; the spring force on i is -k_t Delta.
//   Force on i: F = f_n n + F_t (on j: -F). Torque on i: R_i c, on j: R_j c, with c = -n × F_t.
//
// A lane type T has +, -, *, / and unary minus, comparisons <, <=, > giving a mask type with |, and the free
// functions sqrt(T) and select(mask, T if true, T if false). Every operation below is an IEEE +, -, ×, ÷ or √
// in a fixed order and every branch is a select of values computed on both sides, so every lane type gives the
// same bits (the engine is compiled without FMA contraction).
#pragma once

#include <gouge/dem/pair/sliding_rule.hpp>

#include <cmath>

namespace gouge::dem::pair {

/// The select of the double lane: both sides are computed, so a SIMD loop turns it into a blend.
[[gnu::always_inline]] inline double select(bool m, double if_true, double if_false) noexcept {
    return m ? if_true : if_false;
}
using std::sqrt;

/// A vector of three lanes of T (x, y, z components of one quantity for one or several pairs).
template <class T>
struct Vec3 {
    T x, y, z;
};
template <class T>
[[gnu::always_inline]] inline Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[gnu::always_inline]] inline Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
[[gnu::always_inline]] inline Vec3<T> operator*(const T& s, const Vec3<T>& a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
/// (a.x b.x + a.y b.y) + a.z b.z
template <class T>
[[gnu::always_inline]] inline T dot(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
template <class T>
[[gnu::always_inline]] inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
[[gnu::always_inline]] inline Vec3<T> select(const M& m, const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

/// The law's parameters in lanes of T, packed once per force evaluation: normal stiffness k, damping zeta,
/// tangential stiffness k_t (and k_t^2, -k_t), Coulomb coefficient mu_e, time step dt.
template <class T>
struct Constants {
    T kn, zeta, kt, kt2, neg_kt, mue, dt;
    /// The same constants in another lane type (a broadcast for vector lanes).
    template <class U>
    [[nodiscard]] Constants<U> as() const noexcept {
        return {U(kn), U(zeta), U(kt), U(kt2), U(neg_kt), U(mue), U(dt)};
    }
};
[[nodiscard]] inline Constants<double> constants(double k, double zeta, double k_t, double mu_e, double dt) noexcept {
    return {k, zeta, k_t, k_t * k_t, -k_t, mu_e, dt};
}

// ------------------------------------------------------------------------------------------ geometry ----
template <class T>
struct Normal {
    Vec3<T> n;  ///< unit normal from j to i
    T overlap;  ///< h = R_i + R_j - |r|
};
/// Normal and overlap from the minimum-image separation r = r_i - r_j (|r| > 0).
template <class T>
[[gnu::always_inline]] inline Normal<T> normal_of(const Vec3<T>& r, const T& R_i, const T& R_j) noexcept {
    const T dist = sqrt(dot(r, r));
    const T inv = T(1.0) / dist;  // one division instead of three
    return {inv * r, (R_i + R_j) - dist};
}

/// R_i w_i + R_j w_j: with c × n the contact points' rotational velocity (T may also be one pair's x, y, z lanes).
template <class T>
[[gnu::always_inline]] inline T spin_arm(const T& R_i, const T& w_i, const T& R_j, const T& w_j) noexcept {
    return R_i * w_i + R_j * w_j;
}

template <class T>
struct Motion {
    T v_n;        ///< n·(v_i - v_j), < 0 approaching
    Vec3<T> v_t;  ///< tangential relative velocity of the contact points
};
/// v_n and v_t from v = v_i - v_j, arm = R_i w_i + R_j w_j and the normal.
template <class T>
[[gnu::always_inline]] inline Motion<T> motion_of(const Vec3<T>& v, const Vec3<T>& arm, const Vec3<T>& n) noexcept {
    const T v_n = dot(n, v);
    return {v_n, (v - v_n * n) - cross(arm, n)};
}

// -------------------------------------------------------------------------------------------- normal ----
/// Hookean normal force with linear damping, f_n = max(0, k h - zeta v_n), along n on i. (The paper prints
/// +zeta n·v, which would add energy on approach; the dissipative sign is used.) The clamp keeps the force
/// repulsive: after the turning point the damping can exceed k h and would otherwise pull the grains together.
template <class T>
[[gnu::always_inline]] inline T normal_force(const Constants<T>& c, const T& overlap, const T& v_n) noexcept {
    const T raw = c.kn * overlap - c.zeta * v_n;
    return select(T(0.0) < raw, raw, T(0.0));
}

// ---------------------------------------------------------------------------------------- tangential ----
/// Step 1: the spring carried into the current tangent plane (the contact turns between steps): its normal
/// part removed and its length restored, so a rigid rotation of the pair neither creates nor destroys spring
/// energy. A spring along n (or zero) has no tangential part: the result is then zero.
template <class T>
[[gnu::always_inline]] inline Vec3<T> rotate_spring(const Vec3<T>& delta, const Vec3<T>& n) noexcept {
    const Vec3<T> p = delta - dot(n, delta) * n;
    const T p2 = dot(p, p);
    const T scale = sqrt(dot(delta, delta) / p2);
    return select(p2 > T(0.0), scale, T(1.0)) * p;
}

/// Steps 2 and 3: the spring after this step's increment and the Coulomb test on it.
template <class T, class M>
struct Trial {
    Vec3<T> delta;  ///< the incremented spring
    T f_max;        ///< mu_e f_n
    M stick;        ///< k_t |delta| <= mu_e f_n: the force is the spring's
};
template <SlidingRule R, class T>
[[gnu::always_inline]] inline auto trial(const Constants<T>& c, const Vec3<T>& delta, const Vec3<T>& v_t,
                                         const T& f_n) noexcept {
    const T f_max = c.mue * f_n;
    const T fmax2 = f_max * f_max;
    Vec3<T> d = delta;
    if constexpr (R == SlidingRule::paper) {
        // integrate only while rolling (below the limit) or unloading (the spring shortens)
        const auto rolls = (c.kt2 * dot(delta, delta) < fmax2) | (dot(delta, v_t) < T(0.0));
        d = select(rolls, delta + c.dt * v_t, delta);
    } else {
        d = delta + c.dt * v_t;
    }
    const auto stick = c.kt2 * dot(d, d) <= fmax2;
    return Trial<T, decltype(stick)>{d, f_max, stick};
}

/// The sticking side: F_t = -k_t Delta.
template <class T>
[[gnu::always_inline]] inline Vec3<T> spring_force(const Constants<T>& c, const Vec3<T>& delta) noexcept {
    return c.neg_kt * delta;
}

template <class T>
struct Slide {
    Vec3<T> force;  ///< F_t on i, |F_t| = mu_e f_n
    Vec3<T> delta;  ///< the spring on the limit, F_t = -k_t delta
};
/// The sliding side (k_t |delta| > mu_e f_n, so k_t > 0 and |delta| > 0): F_t = -mu_e f_n s with s the unit
/// direction of the slip v_t (paper; the spring's own if v_t = 0) or of the spring (linear_history), and the
/// spring put on the limit along s, delta = (mu_e f_n / k_t) s, so that sticking resumes continuously.
template <SlidingRule R, class T>
[[gnu::always_inline]] inline Slide<T> slide(const Constants<T>& c, const Vec3<T>& v_t, const Vec3<T>& delta,
                                             const T& f_max) noexcept {
    Vec3<T> dir = delta;
    T q2 = dot(delta, delta);
    if constexpr (R == SlidingRule::paper) {
        const T s2 = dot(v_t, v_t);
        const auto along_v = s2 > T(0.0);
        dir = select(along_v, v_t, delta);
        q2 = select(along_v, s2, q2);
    }
    const T q = sqrt(q2);
    const Vec3<T> s{dir.x / q, dir.y / q, dir.z / q};
    return {(-f_max) * s, (f_max / c.kt) * s};
}

// ----------------------------------------------------------------------------------------------- sum ----
template <class T>
struct Force {
    Vec3<T> F;  ///< total force on i (on j: -F)
    Vec3<T> C;  ///< c = -n × F_t: torque R_i c on i, R_j c on j
};
template <class T>
[[gnu::always_inline]] inline Force<T> total(const T& f_n, const Vec3<T>& n, const Vec3<T>& F_t) noexcept {
    const Vec3<T> nxf = cross(n, F_t);
    return {f_n * n + F_t, {-nxf.x, -nxf.y, -nxf.z}};
}

/// One contact evaluated whole: every step above, the sticking and the sliding side both computed and selected.
template <class T>
struct Result {
    Force<T> force;
    Vec3<T> delta;  ///< the new spring
    T f_n;          ///< normal force magnitude, >= 0
    T overlap;
};
template <SlidingRule R, class T>
[[gnu::always_inline]] inline auto evaluate(const Constants<T>& c, const Vec3<T>& r, const Vec3<T>& v, const Vec3<T>& arm,
                                            const T& R_i, const T& R_j, const Vec3<T>& delta_old) noexcept {
    const Normal<T> g = normal_of(r, R_i, R_j);
    const Motion<T> m = motion_of(v, arm, g.n);
    const T f_n = normal_force(c, g.overlap, m.v_n);
    const auto t = trial<R>(c, rotate_spring(delta_old, g.n), m.v_t, f_n);
    const Slide<T> s = slide<R>(c, m.v_t, t.delta, t.f_max);
    const Vec3<T> F_t = select(t.stick, spring_force(c, t.delta), s.force);
    struct Out {
        Result<T> result;
        decltype(t.stick) stick;
    };
    return Out{{total(f_n, g.n, F_t), select(t.stick, t.delta, s.delta), f_n, g.overlap}, t.stick};
}

}  // namespace gouge::dem::pair

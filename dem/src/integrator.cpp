// SPDX-License-Identifier: MIT
// The velocity-Verlet integrator's passes over the particle arrays: first half kick and drift, the end of a
// force evaluation (torque, finiteness, second half kick), and both fused into one pass when another step follows.
// See integrator.hpp.
#include "integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#if GOUGE_DEM_AVX2
#include "pair/lanes_avx2.hpp"
#include "pair/lanes_avx512.hpp"
#endif

namespace gouge::dem::detail {

using Eigen::Vector3d;

namespace {
constexpr double wall_radius = 0.5;  // wall grains have diameter d = 1

// Drift of grains [i0, i1) (after their kick): x += dt v, x and y wrapped into [0, L) as PeriodicBox::wrap_near
// does. Returns the largest squared minimum-image displacement since the last rebuild. The drift runs in blocks
// of eight grains whose 24 components follow a fixed x, y, z pattern, so that it vectorises without shuffles;
// `kick(q0, q1)` is called on each block's components [q0, q1) first (the fused end-of-step pass kicks there; it
// writes v, which is therefore not a restrict pointer here).
template <class Kick>
[[gnu::always_inline]] inline double drift_blocks(std::size_t i0, std::size_t i1, double dt, const PeriodicBox b,
                                                  const double* v, double* __restrict x, const float* __restrict xb,
                                                  Kick&& kick) noexcept {
    const double L = b.L, half = 0.5 * b.L;
    // One component: drift, wrap into [lo, hi) and minimum image (|d| <= hh); for z the bounds are infinite,
    // so that neither ever applies there (for x, y: lo = 0, hi = L, hh = L/2).
    const double inf = std::numeric_limits<double>::infinity();
    const auto drift = [=](std::size_t q, double lo, double hi, double hh) noexcept {
        double r = x[q] + dt * v[q];
        r = r >= hi ? r - L : (r < lo ? r + L : r);  // wrap_near
        r = r >= hi ? 0.0 : r;
        x[q] = r;
        double d = r - static_cast<double>(xb[q]);  // minimum_image
        d = d > hh ? d - L : (d < -hh ? d + L : d);
        return d * d;
    };
    double lo[24], hi[24], hh[24];
    for (std::size_t e = 0; e < 24; ++e) {
        lo[e] = e % 3 == 2 ? -inf : 0.0;
        hi[e] = e % 3 == 2 ? inf : L;
        hh[e] = e % 3 == 2 ? inf : half;
    }
    double m2 = 0.0;
    std::size_t p = i0;
    for (; p + 8 <= i1; p += 8) {
        kick(3 * p, 3 * p + 24);
        double d2[24];
#pragma omp simd
        for (std::size_t e = 0; e < 24; ++e) d2[e] = drift(3 * p + e, lo[e], hi[e], hh[e]);
        for (std::size_t g = 0; g < 8; ++g) m2 = std::max(m2, (d2[3 * g] + d2[3 * g + 1]) + d2[3 * g + 2]);
    }
    kick(3 * p, 3 * i1);
    for (; p < i1; ++p) {
        const double dx2 = drift(3 * p, 0.0, L, half), dy2 = drift(3 * p + 1, 0.0, L, half);
        const double dz2 = drift(3 * p + 2, -inf, inf, inf);
        m2 = std::max(m2, (dx2 + dy2) + dz2);
    }
    return m2;
}

// First half kick and drift of grains [i0, i1) (velocity Verlet). Returns the largest squared minimum-image
// displacement since the last rebuild. On the arrays as flat doubles, branch-free: the kick over all components
// at once (h_inv_I3 holds (dt/2) / I of each grain once per component), then drift_blocks. Same operations as
// v += (h/m) f, w += (h/I) tq, x += dt v, PeriodicBox::wrap_near and minimum_image.
GOUGE_DEM_CLONES double kick_drift_flat(std::size_t i0, std::size_t i1, double h_inv_m, double dt, const PeriodicBox b,
                                        Vector3d* v_, Vector3d* w_, const Vector3d* f_, const Vector3d* tq_,
                                        const double* __restrict h_inv_I3, Vector3d* x_, const float* x_build) noexcept {
    double* __restrict v = v_[0].data();
    double* __restrict w = w_[0].data();
    const double* __restrict f = f_[0].data();
    const double* __restrict tq = tq_[0].data();
#pragma omp simd
    for (std::size_t q = 3 * i0; q < 3 * i1; ++q) {
        v[q] += h_inv_m * f[q];
        w[q] += h_inv_I3[q] * tq[q];
    }
    return drift_blocks(i0, i1, dt, b, v, x_[0].data(), x_build, [](std::size_t, std::size_t) noexcept {});
}
// Shared by both ends of a force evaluation (finish_direct, finish_kick_drift): are the forces of particles
// [i0, i1) finite, and torque = R c for the components [q0, q1) that get no kick (wall grains).
[[gnu::always_inline]] inline bool forces_finite(const double* __restrict f, std::size_t i0, std::size_t i1) noexcept {
    int bad = 0;
#pragma omp simd reduction(+ : bad)
    for (std::size_t p = i0; p < i1; ++p) bad += std::isfinite(f[3 * p] + f[3 * p + 1] + f[3 * p + 2]) ? 0 : 1;
    return bad == 0;
}
[[gnu::always_inline]] inline void scale_torques(double* __restrict tq, const double* __restrict rad3, std::size_t q0,
                                                 std::size_t q1) noexcept {
#pragma omp simd
    for (std::size_t q = q0; q < q1; ++q) tq[q] *= rad3[q];
}
// End of the force evaluation for grains [g0, g1) and wall grains [w0, w1), on the arrays as flat doubles
// (vectorises without shuffles): torque = R c, finiteness check, second half kick of the grains (if kick). rad3
// and h_inv_I3 hold R and (dt/2) / I once per component. Returns false if a force is not finite.
GOUGE_DEM_CLONES bool finish_direct_flat(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, bool kick,
                                         double h_inv_m, const double* __restrict rad3, const double* __restrict h_inv_I3,
                                         Vector3d* fo_, Vector3d* to_, Vector3d* vo_, Vector3d* wo_) noexcept {
    const double* __restrict f = fo_[0].data();
    double* __restrict tq = to_[0].data();
    double* __restrict v = vo_[0].data();
    double* __restrict w = wo_[0].data();
    const std::size_t nk = kick ? g1 : g0;
#pragma omp simd
    for (std::size_t q = 3 * g0; q < 3 * nk; ++q) {
        const double t = rad3[q] * tq[q];
        tq[q] = t;
        v[q] += h_inv_m * f[q];
        w[q] += h_inv_I3[q] * t;
    }
    scale_torques(tq, rad3, 3 * nk, 3 * g1);
    scale_torques(tq, rad3, 3 * w0, 3 * w1);
    return forces_finite(f, g0, g1) && forces_finite(f, w0, w1);
}

// The end-of-step pass's first part (finish_kick_drift): are the forces finite, and the walls' torques.
GOUGE_DEM_CLONES bool finish_check(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1,
                                   const double* __restrict rad3, const double* __restrict f,
                                   double* __restrict tq) noexcept {
    if (!forces_finite(f, g0, g1) || !forces_finite(f, w0, w1)) return false;
    scale_torques(tq, rad3, 3 * w0, 3 * w1);
    return true;
}

// The grains' part of finish_kick_drift on the per-component copies rad3, h_inv_I3 (blocks of eight grains).
GOUGE_DEM_CLONES double finish_kick_drift_flat(std::size_t g0, std::size_t g1, double h_inv_m, double dt,
                                               const PeriodicBox b, const double* __restrict rad3,
                                               const double* __restrict h_inv_I3, const double* __restrict f,
                                               double* __restrict tq, double* v, double* __restrict w, double* __restrict x,
                                               const float* __restrict xb) noexcept {
    return drift_blocks(g0, g1, dt, b, v, x, xb, [&](std::size_t q0, std::size_t q1) noexcept {
#pragma omp simd
        for (std::size_t q = q0; q < q1; ++q) {
            const double t = rad3[q] * tq[q];
            tq[q] = t;
            const double a = h_inv_m * f[q], al = h_inv_I3[q] * t;
            v[q] = (v[q] + a) + a;
            w[q] = (w[q] + al) + al;
        }
    });
}

enum class EndPass { FinishKickDrift, KickDrift, FinishKick };
#if GOUGE_DEM_AVX2
// The grains' loops of the integrator's three passes (finish_kick_drift, kick_drift, finish_direct with its kick)
// on whole blocks of G grains [g0, g0 + G floor((g1 - g0) / G)) in lanes V of G doubles (pair/lanes.hpp): a
// block's 3 G components as three registers, and R and (dt/2) / I read once per grain (rad, h_inv_I: 16 bytes per
// grain instead of the 48 of rad3 and h_inv_I3; these passes stream every grain's data each step) and spread over
// the components. Every operation is that of the flat loops (and drift_blocks'), in the same order, the selects as
// blends of identically computed values, so the same results (and the largest squared displacement taken over
// the grains in the same order). Returns that (0 without the drift); `end`: where the blocks end.
template <class V, EndPass M>
inline double end_pass(std::size_t g0, std::size_t g1, double h_inv_m, double dt, const PeriodicBox b,
                       const double* __restrict rad, const double* __restrict h_inv_I, const double* __restrict f,
                       double* __restrict tq, double* __restrict v, double* __restrict w, double* __restrict x,
                       const float* __restrict xb, std::size_t& end) noexcept {
    constexpr std::size_t G = V::width;
    const double inf = std::numeric_limits<double>::infinity();
    const double L = b.L, half = 0.5 * b.L;
    // per-lane bounds of the three registers of a block (x y z x | y z x y | z x y z for four grains), as in
    // drift_blocks
    V lo[3], hi[3], hh[3], neg_hh[3];
    for (std::size_t u = 0; u < 3; ++u) {
        double l[G], h[G], m[G], nm[G];
        for (std::size_t e = 0; e < G; ++e) {
            const bool z = (G * u + e) % 3 == 2;
            l[e] = z ? -inf : 0.0;
            h[e] = z ? inf : L;
            m[e] = z ? inf : half;
            nm[e] = -m[e];
        }
        lo[u] = V::load(l);
        hi[u] = V::load(h);
        hh[u] = V::load(m);
        neg_hh[u] = V::load(nm);
    }
    const V Lv(L), hm(h_inv_m), dtv(dt), zero(0.0);
    double m2 = 0.0;
    std::size_t p = g0;
    for (; p + G <= g1; p += G) {
        const V rg = V::load(rad + p), hg = V::load(h_inv_I + p);
        const V Rv[3] = {spread3<0>(rg), spread3<1>(rg), spread3<2>(rg)};
        const V Hv[3] = {spread3<0>(hg), spread3<1>(hg), spread3<2>(hg)};
        double d2[3 * G];
        for (std::size_t u = 0; u < 3; ++u) {
            const std::size_t q = 3 * p + G * u;
            V t = V::load(tq + q);  // c, or the torque R c (kick_drift)
            if constexpr (M != EndPass::KickDrift) {
                t = Rv[u] * t;
                t.store(tq + q);
            }
            const V a = hm * V::load(f + q), al = Hv[u] * t;
            V vq = V::load(v + q) + a;
            V wq = V::load(w + q) + al;
            if constexpr (M == EndPass::FinishKickDrift) {  // and the next step's first half kick
                vq = vq + a;
                wq = wq + al;
            }
            vq.store(v + q);
            wq.store(w + q);
            if constexpr (M != EndPass::FinishKick) {
                // drift, wrap_near: r >= hi ? r - L : (r < lo ? r + L : r), then r >= hi ? 0 : r
                const V r0 = V::load(x + q) + dtv * vq;
                V r = select(r0 >= hi[u], r0 - Lv, select(r0 < lo[u], r0 + Lv, r0));
                r = select(r >= hi[u], zero, r);
                r.store(x + q);
                // minimum image: d > hh ? d - L : (d < -hh ? d + L : d)
                const V d0 = r - widen(typename V::Set{}, xb + q);
                const V d = select(d0 > hh[u], d0 - Lv, select(d0 < neg_hh[u], d0 + Lv, d0));
                (d * d).store(d2 + G * u);
            }
        }
        if constexpr (M != EndPass::FinishKick)
            for (std::size_t g = 0; g < G; ++g) m2 = std::max(m2, (d2[3 * g] + d2[3 * g + 1]) + d2[3 * g + 2]);
    }
    end = p;
    return m2;
}
template <EndPass M>
[[gnu::target("avx2"), gnu::flatten]] double end_pass_avx2(std::size_t g0, std::size_t g1, double h_inv_m, double dt,
                                                           const PeriodicBox b, const double* rad, const double* h_inv_I,
                                                           const double* f, double* tq, double* v, double* w, double* x,
                                                           const float* xb, std::size_t& end) noexcept {
    return end_pass<pair::avx2::Lanes, M>(g0, g1, h_inv_m, dt, b, rad, h_inv_I, f, tq, v, w, x, xb, end);
}
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() (a self-initialised variable) as the unused pass-through
// operand of their unmasked forms, which -W(maybe-)uninitialized reports at every inlined use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
template <EndPass M>
[[gnu::target("avx2,avx512f,avx512dq"), gnu::flatten]] double end_pass_avx512(
    std::size_t g0, std::size_t g1, double h_inv_m, double dt, const PeriodicBox b, const double* rad, const double* h_inv_I,
    const double* f, double* tq, double* v, double* w, double* x, const float* xb, std::size_t& end) noexcept {
    return end_pass<pair::avx512::Lanes, M>(g0, g1, h_inv_m, dt, b, rad, h_inv_I, f, tq, v, w, x, xb, end);
}
#pragma GCC diagnostic pop
// Whether the CPU has AVX-512F/DQ (the passes above), checked once.
bool have_avx512() noexcept {
    static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
    return avx512;
}
// Whether the CPU has AVX2 (the passes above), checked once.
bool have_avx2() noexcept {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
}
#endif

// Pass M over the whole blocks of grains [g0, g1) that `lanes` takes (widest: blocks of eight grains with AVX-512,
// then of four with AVX2, where the CPU has them). Returns the largest squared displacement of their grains (0
// without the drift or the blocks); `end`: where the blocks end, the flat loops take over.
template <EndPass M>
double end_pass_blocks([[maybe_unused]] BlockLanes lanes, [[maybe_unused]] std::size_t g0, [[maybe_unused]] std::size_t g1,
                       [[maybe_unused]] double h_inv_m, [[maybe_unused]] double dt, [[maybe_unused]] const PeriodicBox b,
                       [[maybe_unused]] const double* rad, [[maybe_unused]] const double* h_inv_I,
                       [[maybe_unused]] const double* f, [[maybe_unused]] double* tq, [[maybe_unused]] double* v,
                       [[maybe_unused]] double* w, [[maybe_unused]] double* x, [[maybe_unused]] const float* xb,
                       std::size_t& end) noexcept {
    end = g0;
    double m2 = 0.0;
#if GOUGE_DEM_AVX2
    const bool widest = lanes == BlockLanes::widest;
    if ((widest || lanes == BlockLanes::avx512) && have_avx512())
        m2 = end_pass_avx512<M>(g0, g1, h_inv_m, dt, b, rad, h_inv_I, f, tq, v, w, x, xb, end);
    if ((widest || lanes == BlockLanes::avx2) && have_avx2())
        m2 = std::max(m2, end_pass_avx2<M>(end, g1, h_inv_m, dt, b, rad, h_inv_I, f, tq, v, w, x, xb, end));
#endif
    return m2;
}

}  // namespace

// The integrator's passes over grains [g0, g1): the SIMD blocks where the CPU has them, the flat loops for the rest.
// Arguments as in kick_drift_flat and finish_direct_flat, plus rad and h_inv_I (per grain).
double kick_drift(std::size_t i0, std::size_t i1, double h_inv_m, double dt, const PeriodicBox b, const double* rad,
                  const double* h_inv_I, Vector3d* v, Vector3d* w, const Vector3d* f, const Vector3d* tq,
                  const double* h_inv_I3, Vector3d* x, const float* x_build, BlockLanes lanes) noexcept {
    std::size_t p = i0;
    const double m2 = end_pass_blocks<EndPass::KickDrift>(lanes, i0, i1, h_inv_m, dt, b, rad, h_inv_I, f[0].data(),
                                                          const_cast<double*>(tq[0].data()),  // only read in this pass
                                                          v[0].data(), w[0].data(), x[0].data(), x_build, p);
    return std::max(m2, kick_drift_flat(p, i1, h_inv_m, dt, b, v, w, f, tq, h_inv_I3, x, x_build));
}
GOUGE_DEM_CLONES bool forces_finite_in(const double* f, std::size_t i0, std::size_t i1) noexcept {
    return forces_finite(f, i0, i1);
}
bool finish_direct(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, bool kick, double h_inv_m,
                   const double* rad, const double* h_inv_I, const double* rad3, const double* h_inv_I3, Vector3d* f,
                   Vector3d* tq, Vector3d* v, Vector3d* w, BlockLanes lanes) noexcept {
    std::size_t p = g0;
    if (kick)
        end_pass_blocks<EndPass::FinishKick>(lanes, g0, g1, h_inv_m, 0.0, PeriodicBox{1.0}, rad, h_inv_I, f[0].data(),
                                             tq[0].data(), v[0].data(), w[0].data(), nullptr, nullptr, p);
    const bool blocks_finite = forces_finite_in(f[0].data(), g0, p);
    return finish_direct_flat(p, g1, w0, w1, kick, h_inv_m, rad3, h_inv_I3, f, tq, v, w) && blocks_finite;
}

// finish_direct (with the kick) of grains [g0, g1) and walls [w0, w1) and, if the forces are finite, the next step's first half
// kick and drift of its grains, in one pass over the grains: t = R c, v += (h/m) f, w += (h/I) t (second half
// kick), then v += (h/m) f, w += (h/I) t again (the next step's first half kick, with the same force) and
// x += dt v. The operations of finish_direct followed by kick_drift, in the same order, so the same results.
// Returns false if a force is not finite (then nothing is kicked or moved); m2 as kick_drift's result.
bool finish_kick_drift(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, double h_inv_m, double dt,
                       const PeriodicBox b, const double* rad, const double* h_inv_I, const double* rad3,
                       const double* h_inv_I3, const Vector3d* fo_, Vector3d* to_, Vector3d* vo_, Vector3d* wo_,
                       Vector3d* x_, const float* x_build, double& m2, BlockLanes lanes) noexcept {
    const double* f = fo_[0].data();
    double* tq = to_[0].data();
    if (!finish_check(g0, g1, w0, w1, rad3, f, tq)) return false;
    double* v = vo_[0].data();
    double* w = wo_[0].data();
    double* x = x_[0].data();
    const float* xb = x_build;
    std::size_t p = g0;
    const double m2_blocks = end_pass_blocks<EndPass::FinishKickDrift>(lanes, g0, g1, h_inv_m, dt, b, rad, h_inv_I, f, tq, v,
                                                                       w, x, xb, p);
    m2 = std::max(m2_blocks, finish_kick_drift_flat(p, g1, h_inv_m, dt, b, rad3, h_inv_I3, f, tq, v, w, x, xb));
    return true;
}

}  // namespace gouge::dem::detail

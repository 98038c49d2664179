// SPDX-License-Identifier: MIT
// Simulation engine: particles (one contiguous array per quantity), walls, cell + Verlet neighbour list,
// contact store with history carried across rebuilds, pair-force loop with a fixed summation order (one thread or a
// team of threads over blocks of particles, the same sums), velocity-Verlet integrator, pressure-controlled top wall,
// blow-up checks and checkpoints.
#include <gouge/dem/box.hpp>
#include <gouge/dem/simulation.hpp>

#include "pair/kernel.hpp"
#include "parallel/lines.hpp"
#include "parallel/team.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <istream>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif
#if GOUGE_DEM_AVX2
#include <immintrin.h>
#endif

namespace gouge::dem {

using Eigen::Vector3d;
using detail::LineVector;
using detail::index_t;

namespace {
constexpr double wall_radius = 0.5;  // wall grains have diameter d = 1

// Drift of grains [i0, i1) (after their kick): x += dt v, x and y wrapped into [0, L) as PeriodicBox::wrap_near
// does. Returns the largest squared minimum-image displacement since the last rebuild. The drift runs in blocks
// of eight grains whose 24 components follow a fixed x, y, z pattern, so that it vectorises without shuffles;
// `kick(q0, q1)` is called on each block's components [q0, q1) first (the fused end-of-step pass kicks there; it
// writes v, which is therefore not a restrict pointer here).
template <class Kick>
[[gnu::always_inline]] inline double drift_blocks(std::size_t i0, std::size_t i1, double dt, const PeriodicBox b,
        const double* v, double* __restrict x, const float* __restrict xb, Kick&& kick) noexcept {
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
        Vector3d* v_, Vector3d* w_, const Vector3d* f_, const Vector3d* tq_, const double* __restrict h_inv_I3,
        Vector3d* x_, const float* x_build) noexcept {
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

// The contributions another thread deferred to the particles [j0, j1) of this thread's block (see
// detail::DeferredPairs), in the order they were computed: f[j] -= F, tq[j] += c, as in the direct scatter.
void apply_deferred(const detail::DeferredPairs& d, std::size_t j0, std::size_t j1, Vector3d* fo_,
                    Vector3d* to_) noexcept {
    double* __restrict f = fo_[0].data();
    double* __restrict tq = to_[0].data();
    for (const detail::DeferredPairs::Entry& e : d) {
        const std::size_t j = e.j;
        if (j < j0 || j >= j1) continue;
        f[3 * j] -= e.F[0]; f[3 * j + 1] -= e.F[1]; f[3 * j + 2] -= e.F[2];
        tq[3 * j] += e.C[0]; tq[3 * j + 1] += e.C[1]; tq[3 * j + 2] += e.C[2];
    }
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
        double h_inv_m, const double* __restrict rad3, const double* __restrict h_inv_I3, Vector3d* fo_, Vector3d* to_,
        Vector3d* vo_, Vector3d* wo_) noexcept {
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
        const double* __restrict rad3, const double* __restrict f, double* __restrict tq) noexcept {
    if (!forces_finite(f, g0, g1) || !forces_finite(f, w0, w1)) return false;
    scale_torques(tq, rad3, 3 * w0, 3 * w1);
    return true;
}

// The grains' part of finish_kick_drift on the per-component copies rad3, h_inv_I3 (blocks of eight grains).
GOUGE_DEM_CLONES double finish_kick_drift_flat(std::size_t g0, std::size_t g1, double h_inv_m, double dt,
        const PeriodicBox b, const double* __restrict rad3, const double* __restrict h_inv_I3, const double* __restrict f,
        double* __restrict tq, double* v, double* __restrict w, double* __restrict x, const float* __restrict xb) noexcept {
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

#if GOUGE_DEM_AVX2
// The grains' loops of the integrator's three passes (finish_kick_drift, kick_drift, finish_direct with its kick)
// on whole blocks of four grains [g0, g0 + 4 floor((g1 - g0) / 4)), with AVX2: their 12 components as three
// vectors, and R and (dt/2) / I read once per grain (rad, h_inv_I: 16 bytes per grain instead of the 48 of rad3
// and h_inv_I3; these passes stream every grain's data each step) and spread over the components by a permute.
// Every operation is that of the flat loops (and drift_blocks'), in the same order, the selects as blends of
// identically computed values, so the same results. Returns the largest squared displacement (0 without the
// drift); `end`: where the blocks end.
enum class EndPass { FinishKickDrift, KickDrift, FinishKick };
template <EndPass M>
[[gnu::target("avx2")]] double end_pass_avx2(std::size_t g0, std::size_t g1, double h_inv_m, double dt,
        const PeriodicBox b, const double* __restrict rad, const double* __restrict h_inv_I, const double* __restrict f,
        double* __restrict tq, double* __restrict v, double* __restrict w, double* __restrict x,
        const float* __restrict xb, std::size_t& end) noexcept {
    const double inf = std::numeric_limits<double>::infinity();
    const double L = b.L, half = 0.5 * b.L;
    // per-lane bounds of the three vectors of a block (x y z x | y z x y | z x y z), as in drift_blocks
    __m256d lo[3], hi[3], hh[3], neg_hh[3];
    for (int u = 0; u < 3; ++u) {
        alignas(32) double l[4], h[4], m[4], nm[4];
        for (int e = 0; e < 4; ++e) {
            const bool z = (4 * u + e) % 3 == 2;
            l[e] = z ? -inf : 0.0;
            h[e] = z ? inf : L;
            m[e] = z ? inf : half;
            nm[e] = -m[e];
        }
        lo[u] = _mm256_load_pd(l); hi[u] = _mm256_load_pd(h); hh[u] = _mm256_load_pd(m); neg_hh[u] = _mm256_load_pd(nm);
    }
    const __m256d Lv = _mm256_set1_pd(L), hm = _mm256_set1_pd(h_inv_m), dtv = _mm256_set1_pd(dt);
    const __m256d zero = _mm256_setzero_pd();
    double m2 = 0.0;
    std::size_t p = g0;
    for (; p + 4 <= g1; p += 4) {
        const __m256d r4 = _mm256_loadu_pd(rad + p), h4 = _mm256_loadu_pd(h_inv_I + p);
        // lanes (0 0 0 1), (1 1 2 2), (2 3 3 3) of the four grains
        const __m256d Rv[3] = {_mm256_permute4x64_pd(r4, 0x40), _mm256_permute4x64_pd(r4, 0xA5),
                               _mm256_permute4x64_pd(r4, 0xFE)};
        const __m256d Hv[3] = {_mm256_permute4x64_pd(h4, 0x40), _mm256_permute4x64_pd(h4, 0xA5),
                               _mm256_permute4x64_pd(h4, 0xFE)};
        alignas(32) double d2[12];
        for (int u = 0; u < 3; ++u) {
            const std::size_t q = 3 * p + 4 * static_cast<std::size_t>(u);
            __m256d t = _mm256_loadu_pd(tq + q);  // c, or the torque R c (kick_drift)
            if constexpr (M != EndPass::KickDrift) {
                t = _mm256_mul_pd(Rv[u], t);
                _mm256_storeu_pd(tq + q, t);
            }
            const __m256d a = _mm256_mul_pd(hm, _mm256_loadu_pd(f + q)), al = _mm256_mul_pd(Hv[u], t);
            __m256d vq = _mm256_add_pd(_mm256_loadu_pd(v + q), a);
            __m256d wq = _mm256_add_pd(_mm256_loadu_pd(w + q), al);
            if constexpr (M == EndPass::FinishKickDrift) {  // and the next step's first half kick
                vq = _mm256_add_pd(vq, a);
                wq = _mm256_add_pd(wq, al);
            }
            _mm256_storeu_pd(v + q, vq);
            _mm256_storeu_pd(w + q, wq);
            if constexpr (M != EndPass::FinishKick) {
                // drift, wrap_near: r >= hi ? r - L : (r < lo ? r + L : r), then r >= hi ? 0 : r
                __m256d r = _mm256_add_pd(_mm256_loadu_pd(x + q), _mm256_mul_pd(dtv, vq));
                r = _mm256_blendv_pd(_mm256_blendv_pd(r, _mm256_add_pd(r, Lv), _mm256_cmp_pd(r, lo[u], _CMP_LT_OQ)),
                                     _mm256_sub_pd(r, Lv), _mm256_cmp_pd(r, hi[u], _CMP_GE_OQ));
                r = _mm256_blendv_pd(r, zero, _mm256_cmp_pd(r, hi[u], _CMP_GE_OQ));
                _mm256_storeu_pd(x + q, r);
                // minimum image: d > hh ? d - L : (d < -hh ? d + L : d)
                __m256d d = _mm256_sub_pd(r, _mm256_cvtps_pd(_mm_loadu_ps(xb + q)));
                d = _mm256_blendv_pd(_mm256_blendv_pd(d, _mm256_add_pd(d, Lv), _mm256_cmp_pd(d, neg_hh[u], _CMP_LT_OQ)),
                                     _mm256_sub_pd(d, Lv), _mm256_cmp_pd(d, hh[u], _CMP_GT_OQ));
                _mm256_store_pd(d2 + 4 * u, _mm256_mul_pd(d, d));
            }
        }
        if constexpr (M != EndPass::FinishKick)
            for (int g = 0; g < 4; ++g) m2 = std::max(m2, (d2[3 * g] + d2[3 * g + 1]) + d2[3 * g + 2]);
    }
    end = p;
    return m2;
}
// Whether the CPU has AVX2 (the passes above), checked once.
bool have_avx2() noexcept {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
}
#endif

// The integrator's passes over grains [g0, g1): the AVX2 blocks where the CPU has them, the flat loops for the rest.
// Arguments as in kick_drift_flat and finish_direct_flat, plus rad and h_inv_I (per grain).
double kick_drift(std::size_t i0, std::size_t i1, double h_inv_m, double dt, const PeriodicBox b,
        [[maybe_unused]] const double* rad, [[maybe_unused]] const double* h_inv_I, Vector3d* v, Vector3d* w,
        const Vector3d* f, const Vector3d* tq, const double* h_inv_I3, Vector3d* x, const float* x_build) noexcept {
    std::size_t p = i0;
    double m2 = 0.0;
#if GOUGE_DEM_AVX2
    if (have_avx2())
        m2 = end_pass_avx2<EndPass::KickDrift>(i0, i1, h_inv_m, dt, b, rad, h_inv_I, f[0].data(),
                                               const_cast<double*>(tq[0].data()),  // only read in this mode
                                               v[0].data(), w[0].data(), x[0].data(), x_build, p);
#endif
    return std::max(m2, kick_drift_flat(p, i1, h_inv_m, dt, b, v, w, f, tq, h_inv_I3, x, x_build));
}
GOUGE_DEM_CLONES bool forces_finite_in(const double* f, std::size_t i0, std::size_t i1) noexcept {
    return forces_finite(f, i0, i1);
}
bool finish_direct(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, bool kick, double h_inv_m,
        [[maybe_unused]] const double* rad, [[maybe_unused]] const double* h_inv_I, const double* rad3,
        const double* h_inv_I3, Vector3d* f, Vector3d* tq, Vector3d* v, Vector3d* w) noexcept {
    std::size_t p = g0;
#if GOUGE_DEM_AVX2
    if (kick && have_avx2())
        end_pass_avx2<EndPass::FinishKick>(g0, g1, h_inv_m, 0.0, PeriodicBox{1.0}, rad, h_inv_I, f[0].data(),
                                           tq[0].data(), v[0].data(), w[0].data(), nullptr, nullptr, p);
#endif
    const bool blocks_finite = forces_finite_in(f[0].data(), g0, p);
    return finish_direct_flat(p, g1, w0, w1, kick, h_inv_m, rad3, h_inv_I3, f, tq, v, w) && blocks_finite;
}

// finish_direct (with the kick) of grains [g0, g1) and walls [w0, w1) and, if the forces are finite, the next step's first half
// kick and drift of its grains, in one pass over the grains: t = R c, v += (h/m) f, w += (h/I) t (second half
// kick), then v += (h/m) f, w += (h/I) t again (the next step's first half kick, with the same force) and
// x += dt v. The operations of finish_direct followed by kick_drift, in the same order, so the same results.
// Returns false if a force is not finite (then nothing is kicked or moved); m2 as kick_drift's result.
bool finish_kick_drift(std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, double h_inv_m, double dt,
        const PeriodicBox b, [[maybe_unused]] const double* rad, [[maybe_unused]] const double* h_inv_I,
        const double* rad3, const double* h_inv_I3,
        const Vector3d* fo_, Vector3d* to_, Vector3d* vo_, Vector3d* wo_, Vector3d* x_, const float* x_build,
        double& m2) noexcept {
    const double* f = fo_[0].data();
    double* tq = to_[0].data();
    if (!finish_check(g0, g1, w0, w1, rad3, f, tq)) return false;
    double* v = vo_[0].data();
    double* w = wo_[0].data();
    double* x = x_[0].data();
    const float* xb = x_build;
    std::size_t p = g0;
    double m2_blocks = 0.0;
#if GOUGE_DEM_AVX2
    if (have_avx2())
        m2_blocks = end_pass_avx2<EndPass::FinishKickDrift>(g0, g1, h_inv_m, dt, b, rad, h_inv_I, f, tq, v, w, x, xb, p);
#endif
    m2 = std::max(m2_blocks, finish_kick_drift_flat(p, g1, h_inv_m, dt, b, rad3, h_inv_I3, f, tq, v, w, x, xb));
    return true;
}
}  // namespace

struct Simulation::Impl {
    Scene scene;
    PeriodicBox box;
    ContactLaw law;

    std::size_t n_grain = 0, n_bottom = 0, n_top = 0, n_total = 0;

    // Particles: one array per quantity, grains first, then bottom-wall, then top-wall grains. Every array here
    // that the team touches each step is whole cache lines (detail::LineAllocator).
    LineVector<Vector3d> x, v, w, f, tq;
    LineVector<double> rad, inv_inertia;
    LineVector<double> rad3, h_inv_I3;  // R and (dt/2) / I once per component (flat loops of the integrator)
    LineVector<double> h_inv_I;         // (dt/2) / I per grain (the AVX2 end-of-step pass: finish_kick_drift)
    std::vector<Vector3d> wall_local;  // wall grains: (x, y, dz) relative to their wall frame

    // Walls. Bottom frame fixed at z = 0. Top frame at (top_X, ., top_Z) moving at (V_x, 0, top_Vz). These and
    // the counters below are written every step by the team's last thread: on cache lines of their own.
    alignas(64) double top_X = 0.0, top_Z = 0.0, top_Vz = 0.0, V_x = 0.0, slip_origin = 0.0;
    double F_x = 0.0, F_z = 0.0;
    LineVector<WallProbe> probe_log;  // run_probed's record since its observer's last call (last thread writes it)

    Phase phase = Phase::Created;
    std::int64_t step_count = 0;
    double t = 0.0;

    // Half neighbour list in CSR form, row i holds partners j > i sorted ascending: pair k = (pi[k], pj[k]).
    alignas(64) LineVector<index_t> row_start;
    LineVector<index_t> pi, pj;
    // Contact store: tangential spring per pair. For a chunk with a packing the springs live in its packed lists
    // (packed_s*, detail::PackedLists) and are written back here by sync_springs() before delta is read.
    mutable LineVector<Vector3d> delta;
    LineVector<std::uint8_t> touching;
    std::size_t max_chunk_pairs = 0;      // most listed pairs in one chunk of detail::chunk_rows rows
    // The chunks' packed touching pairs, kept between force evaluations (detail::PackedLists; derived, not state).
    LineVector<index_t> packed_k, packed_j, packed_n;
    LineVector<std::uint8_t> packed_r;  // rows of the packed pairs minus their chunk's first row
    LineVector<double> packed_sx, packed_sy, packed_sz;  // their springs (state: see delta)
    LineVector<std::uint8_t> row_offset;  // pair k's row pi[k] minus its chunk's first row (derived, not state)

    // The time-stepping team (see advance()): thread t owns the particles [split[t], split[t + 1]), a whole
    // number of chunks; the last thread owns the wall grains and the walls' degrees of freedom.
    // Per-thread results, double-buffered by the parity of the force-phase count: a value of phase p is read by
    // the other threads after the counter that announces it, and the thread writes phase p + 2's only after
    // waits that order it behind those reads (see team_steps).
    enum class Verdict : std::uint32_t { Go, Rebuild, Failure };
    struct alignas(64) TeamSlot {
        std::atomic<std::uint32_t> drifted{0};     // force phases whose drift (and m2) this thread has done
        std::atomic<std::uint32_t> pairs_done{0};  // force phases whose foreign pairs it has published
        std::atomic<std::uint32_t> verdict_given{0};  // thread 0's: force phases whose verdict it has given
        std::atomic<int> cpu{-1};                  // where the thread ran at its last step's start (detail::wait_for)
        double m2[2] = {0.0, 0.0};                 // largest squared displacement since the rebuild (own grains)
        double h_max[2] = {0.0, 0.0};              // largest overlap of a force phase (own rows)
        bool finite[2] = {true, true};             // own forces of a force phase finite
        Verdict verdict[2] = {Verdict::Go, Verdict::Go};  // thread 0's: the team's verdict on a force phase
        double busy_seconds = 0.0;                 // time not spent waiting, since the last rebalance
    };
    std::vector<std::size_t> split;
    std::int64_t balance_steps = 0;                 // steps timed since the last rebalance
    std::unique_ptr<TeamSlot[]> slots;
    std::size_t n_slots = 0;
    detail::SpinBarrier barrier;
    std::vector<detail::PairBuffer> buffers;        // per-thread scratch of the force loop
    std::vector<detail::DeferredPairs> deferred;    // per-thread pairs with a foreign partner (detail::DeferredPairs)
    // What thread t owns and does besides its block (made by make_plans() for a list and a split of the blocks):
    struct Plan {
        detail::Ownership own;               // its rows' foreign partners; rows it leaves to another thread
        std::size_t g0 = 0, g1 = 0;          // grains it kicks and moves
        std::size_t g_read = 0;              // [g0, g_read): its grains that earlier threads' rows read
        std::size_t w0 = 0, w1 = 0;          // wall grains whose torque and finiteness it finishes
        std::size_t publish_after = none;    // first row of its last chunk with a foreign partner
        std::vector<index_t> partners;       // its foreign partners, each once (prefetched first)
        // particles [first, second) whose x, v, w it copies into the mirror after each drift (see xm)
        std::vector<std::pair<std::size_t, std::size_t>> mirror;
        static constexpr std::size_t none = ~std::size_t{0};
    };
    std::vector<Plan> plans;
    std::vector<std::uint8_t> chunk_foreign;        // chunk has a foreign partner (deferred by its thread's pass)
    std::vector<std::uint8_t> partner_seen;         // scratch of make_plans()
    // The mirror: copies of x, v, w that a team's chunks with foreign partners read instead of the arrays
    // themselves, each part written by the particles' owner after its drift. Without it the owner of a block's
    // lowest grains loses their cache lines every step to the earlier thread that reads them (on this host another
    // core's read of a written line moves it there: throughput_s12/migratory.log), and misses on them in its own
    // rows, often while that thread still reads them; with it the owner's lines stay with the owner, and only the
    // mirror's lines travel, once per step (throughput_s12/mirror_ab.json).
    LineVector<Vector3d> xm, vm, wm;
    std::int64_t plan_rebuild = -1;                 // list (rebuild count) the plans were made for (-1: to make)
    bool advancing = false;                         // inside advance() (its observer must not step again)
    // Positions at the last rebuild, rounded to float (x, y, z per particle: half the memory of doubles in the
    // drift, which streams them every step), and the rebuild limit on squared displacements that allows for the
    // rounding (see set_rebuild_limit).
    LineVector<float> x_build;
    double rebuild_limit2 = 0.0;
    double top_X_build = 0.0, top_Z_build = 0.0;
    std::int64_t rebuilds = 0;

    // Scratch (not state): cells and previous list for merging history.
    std::vector<index_t> cell_start, cell_items, cell_of, counts;
    std::vector<std::vector<index_t>> rebuild_rows;  // per thread of rebuild(): its rows' partners, in row order
    LineVector<index_t> old_row_start, old_pj;  // (swapped with the list's own arrays)
    LineVector<Vector3d> old_delta;
    LineVector<std::uint8_t> old_touching;

    explicit Impl(const Scene& s) : scene(s) {
        validate(scene);
        box.L = scene.L;
        law.normal = HookeanNormal{scene.k, scene.zeta};
        law.tangential = CundallStrack{scene.k_t, scene.mu_e, scene.sliding_rule};
    }

    [[nodiscard]] bool is_wall(std::size_t p) const noexcept { return p >= n_grain; }
    [[nodiscard]] bool is_top(std::size_t p) const noexcept { return p >= n_grain + n_bottom; }

    // ---------------------------------------------------------------------------------------- setup ----
    void build_walls(std::mt19937_64& rng, double top_z) {
        if (!scene.walls) return;
        // Rough wall: square lattice of d = 1 spheres, spacing a = L/floor(L) in [1, 1.5) (touching for
        // integer L), each displaced in z by uniform ±wall_jitter. Small grains (0.7) cannot pass through a
        // lattice hole for a < 1.2 (diagonal gap a*sqrt(2) - 1 < 0.7); validate() keeps L >= 3 so a <= 1.33,
        // and the jitter plus the hollows give the roughness.
        const auto nw = static_cast<std::size_t>(std::floor(scene.L));
        const double a = scene.L / static_cast<double>(nw);
        std::uniform_real_distribution<double> jit(-scene.wall_jitter, scene.wall_jitter);
        for (int wall = 0; wall < 2; ++wall)
            for (std::size_t iy = 0; iy < nw; ++iy)
                for (std::size_t ix = 0; ix < nw; ++ix)
                    wall_local.emplace_back((ix + 0.5) * a, (iy + 0.5) * a, scene.wall_jitter > 0 ? jit(rng) : 0.0);
        n_bottom = n_top = nw * nw;
        top_Z = top_z;
    }

    void allocate() {
        n_total = n_grain + n_bottom + n_top;
        v.resize(n_total, Vector3d::Zero());
        w.resize(n_total, Vector3d::Zero());
        f.assign(n_total, Vector3d::Zero());
        tq.assign(n_total, Vector3d::Zero());
        x.resize(n_total, Vector3d::Zero());
        rad.resize(n_total, wall_radius);
        set_inertia();
        place_bottom_wall();
        place_top_wall();
    }

    // inv_inertia of the grains (zero for wall grains), h_inv_I and the per-component copies rad3, h_inv_I3.
    void set_inertia() {
        inv_inertia.assign(n_total, 0.0);
        for (std::size_t p = 0; p < n_grain; ++p) inv_inertia[p] = 1.0 / (0.4 * scene.m * rad[p] * rad[p]);
        const double h = 0.5 * scene.dt;
        rad3.resize(3 * n_total);
        h_inv_I3.resize(3 * n_total);
        h_inv_I.resize(n_total);
        for (std::size_t p = 0; p < n_total; ++p) h_inv_I[p] = h * inv_inertia[p];
        for (std::size_t q = 0; q < 3 * n_total; ++q) {
            rad3[q] = rad[q / 3];
            h_inv_I3[q] = h * inv_inertia[q / 3];
        }
    }

    // The bottom wall never moves: placed once (rewriting it every step would also make every other thread
    // re-fetch the cache lines of its grains).
    void place_bottom_wall() noexcept {
        for (std::size_t q = 0; q < n_bottom; ++q) {
            const Vector3d& l = wall_local[q];
            x[n_grain + q] = Vector3d(l.x(), l.y(), l.z());
            v[n_grain + q].setZero();
        }
    }

    void place_top_wall() noexcept {
        for (std::size_t q = 0; q < n_top; ++q) {
            const Vector3d& l = wall_local[n_bottom + q];
            const std::size_t p = n_grain + n_bottom + q;
            x[p] = Vector3d(box.wrap(l.x() + top_X), l.y(), top_Z + l.z());
            v[p] = Vector3d(V_x, 0.0, top_Vz);
        }
    }

    void insert_grains(std::mt19937_64& rng) {
        n_grain = static_cast<std::size_t>(grain_count(scene));
        const double L = scene.L;
        const double v_mean = std::numbers::pi / 6.0 * (0.343 + 1.0) / 2.0;
        const double h_ins = static_cast<double>(n_grain) * v_mean / (L * L * scene.insert_packing_fraction);
        const double z_lo = scene.walls ? wall_radius + scene.wall_jitter : 0.0;  // bottom surface (max)
        const double z_hi = z_lo + h_ins;
        rad.resize(n_grain);
        for (std::size_t p = 0; p < n_grain; ++p) rad[p] = p < n_grain / 2 ? 0.5 : 0.35;  // large first
        x.resize(n_grain);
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
        for (std::size_t p = 0; p < n_grain; ++p) {
            const double R = rad[p];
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
                                const double s = R + rad[q];
                                if (box.minimum_image(r - x[q]).squaredNorm() < s * s) { ok = false; break; }
                            }
                        }
                }
                if (ok) {
                    x[p] = r;
                    grid[(iz * nc + iy) * nc + ix].push_back(static_cast<index_t>(p));
                    placed = true;
                }
            }
            if (!placed)
                throw InvalidParameter("Scene.insert_packing_fraction = " + std::to_string(scene.insert_packing_fraction) +
                                       ": random insertion failed to place grain " + std::to_string(p) +
                                       "; allowed: a looser insert_packing_fraction (e.g. <= 0.3)");
        }
        // Spatial order (z, y, x cells) for cache locality of the force loop; radii travel with positions.
        std::vector<std::size_t> order(n_grain);
        std::iota(order.begin(), order.end(), 0);
        std::vector<std::size_t> key(n_grain);
        for (std::size_t p = 0; p < n_grain; ++p) {
            std::size_t ix, iy, iz;
            cell(x[p], ix, iy, iz);
            key[p] = (iz * nc + iy) * nc + ix;
        }
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
        LineVector<Vector3d> xs(n_grain);
        LineVector<double> rs(n_grain);
        for (std::size_t p = 0; p < n_grain; ++p) { xs[p] = x[order[p]]; rs[p] = rad[order[p]]; }
        x = std::move(xs);
        rad = std::move(rs);
        build_walls(rng, z_hi + wall_radius + scene.wall_jitter);
        allocate();
    }

    void take_grains(const GrainState& g) {
        const std::size_t n = g.position.size();
        auto bad = [](const std::string& what) {
            throw InvalidParameter("GrainState." + what);
        };
        if (n == 0) bad("position is empty; allowed: at least one grain");
        if (g.radius.size() != n) bad("radius has " + std::to_string(g.radius.size()) + " entries; allowed: " + std::to_string(n));
        if (!g.velocity.empty() && g.velocity.size() != n) bad("velocity size mismatch; allowed: 0 or " + std::to_string(n));
        if (!g.angular_velocity.empty() && g.angular_velocity.size() != n)
            bad("angular_velocity size mismatch; allowed: 0 or " + std::to_string(n));
        for (double r : g.radius)
            if (!(r > 0.0 && r <= 0.5)) bad("radius = " + std::to_string(r) + "; allowed: 0 < radius <= 0.5 d");
        n_grain = n;
        x.resize(n);
        rad.assign(g.radius.begin(), g.radius.end());
        double z_max = -std::numeric_limits<double>::infinity();
        for (std::size_t p = 0; p < n; ++p) {
            x[p] = box.wrap(g.position[p]);
            z_max = std::max(z_max, x[p].z() + rad[p]);
        }
        std::mt19937_64 rng(scene.seed);
        build_walls(rng, z_max + wall_radius + scene.wall_jitter);
        allocate();
        for (std::size_t p = 0; p < n; ++p) {
            if (!g.velocity.empty()) v[p] = g.velocity[p];
            if (!g.angular_velocity.empty()) w[p] = g.angular_velocity[p];
        }
    }

    // ------------------------------------------------------------------------------ neighbour list ----
    void rebuild() {
        const double cut_min = 2.0 * wall_radius + scene.skin;  // largest R_i + R_j + skin
        const double L = scene.L;
        const auto ncx = static_cast<std::size_t>(std::max(1.0, std::floor(L / cut_min)));
        double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
        for (std::size_t p = 0; p < n_total; ++p) { z_min = std::min(z_min, x[p].z()); z_max = std::max(z_max, x[p].z()); }
        if (!std::isfinite(z_min) || !std::isfinite(z_max))
            throw PhysicsFailure("step " + std::to_string(step_count) +
                                 ": non-finite particle position; likely cause: time step dt too large for k/m");
        const double z_span = z_max - z_min;
        if (z_span > 1e7)
            throw PhysicsFailure("step " + std::to_string(step_count) + ": grains spread over " + std::to_string(z_span) +
                                 " d in z; likely cause: blow-up (dt too large for k/m, or P/V too high)");
        // Cells at least cut_min tall; at most ~one cell per particle in z (an open system whose grains fly
        // apart would otherwise allocate a huge empty grid; taller cells are still correct).
        const auto ncz = std::min(n_total + 1, static_cast<std::size_t>(std::max(1.0, std::floor(z_span / cut_min))));
        const double cx = L / static_cast<double>(ncx), cz = std::max(z_span, 1e-12) / static_cast<double>(ncz);
        const std::size_t ncell = ncx * ncx * ncz;
        cell_of.resize(n_total);
        cell_start.assign(ncell + 1, 0);
        for (std::size_t p = 0; p < n_total; ++p) {
            const auto ix = std::min(ncx - 1, static_cast<std::size_t>(x[p].x() / cx));
            const auto iy = std::min(ncx - 1, static_cast<std::size_t>(x[p].y() / cx));
            const auto iz = std::min(ncz - 1, static_cast<std::size_t>((x[p].z() - z_min) / cz));
            cell_of[p] = static_cast<index_t>((iz * ncx + iy) * ncx + ix);
            ++cell_start[cell_of[p] + 1];
        }
        for (std::size_t c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
        cell_items.resize(n_total);
        {
            std::vector<index_t>& fill = counts;
            fill.assign(cell_start.begin(), cell_start.end() - 1);
            for (std::size_t p = 0; p < n_total; ++p) cell_items[fill[cell_of[p]]++] = static_cast<index_t>(p);
        }
        // Keep the old list for merging history.
        sync_springs();
        old_row_start.swap(row_start);
        old_pj.swap(pj);
        old_delta.swap(delta);
        old_touching.swap(touching);
        const bool have_old = old_row_start.size() == n_total + 1;

        row_start.assign(n_total + 1, 0);
        const double skin = scene.skin;
        // Visit the (deduplicated, for grids narrower than 3 cells) stencil of cell c, calling fn(q).
        auto for_stencil = [&](std::size_t p, auto&& fn) {
            const std::size_t c = cell_of[p];
            const std::size_t ix = c % ncx, iy = (c / ncx) % ncx, iz = c / (ncx * ncx);
            std::size_t xs[3], ys[3];
            std::size_t nxs = 0, nys = 0;
            for (int d = -1; d <= 1; ++d) {
                const std::size_t jx = (ix + ncx + d) % ncx, jy = (iy + ncx + d) % ncx;
                if (std::find(xs, xs + nxs, jx) == xs + nxs) xs[nxs++] = jx;
                if (std::find(ys, ys + nys, jy) == ys + nys) ys[nys++] = jy;
            }
            for (int dz = -1; dz <= 1; ++dz) {
                const auto jz = static_cast<std::ptrdiff_t>(iz) + dz;
                if (jz < 0 || jz >= static_cast<std::ptrdiff_t>(ncz)) continue;
                for (std::size_t a = 0; a < nys; ++a)
                    for (std::size_t b = 0; b < nxs; ++b) {
                        const std::size_t cc = (static_cast<std::size_t>(jz) * ncx + ys[a]) * ncx + xs[b];
                        for (index_t k = cell_start[cc]; k < cell_start[cc + 1]; ++k) fn(cell_items[k]);
                    }
            }
        };
        auto within = [&](std::size_t p, std::size_t q) {
            if (q <= p || (is_wall(p) && is_wall(q))) return false;  // half list; walls do not touch walls
            const double s = rad[p] + rad[q] + skin;
            return box.minimum_image(x[p] - x[q]).squaredNorm() < s * s;
        };
        // One pass over the stencils: each thread takes a contiguous range of rows and lists their partners in row
        // order in its own buffer, so after the counts' prefix sum its rows' pairs are one contiguous piece of pj.
#ifdef _OPENMP
        const int most = n_total >= static_cast<std::size_t>(parallel_min_particles) ? omp_get_max_threads() : 1;
#else
        const int most = 1;
#endif
        if (rebuild_rows.size() < static_cast<std::size_t>(most)) rebuild_rows.resize(static_cast<std::size_t>(most));
#pragma omp parallel num_threads(most) if (most > 1)
        {
#ifdef _OPENMP
            const auto nt = static_cast<std::size_t>(omp_get_num_threads());
            const auto tid = static_cast<std::size_t>(omp_get_thread_num());
#else
            const std::size_t nt = 1, tid = 0;
#endif
            const std::size_t p0 = n_total * tid / nt, p1 = n_total * (tid + 1) / nt;
            std::vector<index_t>& mine = rebuild_rows[tid];
            mine.clear();
            for (std::size_t p = p0; p < p1; ++p) {
                const std::size_t before = mine.size();
                for_stencil(p, [&](index_t q) {
                    if (within(p, q)) mine.push_back(q);
                });
                row_start[p + 1] = static_cast<index_t>(mine.size() - before);
            }
#pragma omp barrier
#pragma omp single
            {
                for (std::size_t p = 0; p < n_total; ++p) row_start[p + 1] += row_start[p];
                const std::size_t n_pairs = row_start[n_total];
                pi.resize(n_pairs);
                pj.resize(n_pairs);
                delta.resize(n_pairs);
                touching.resize(n_pairs);
            }  // (implicit barrier)
            std::copy(mine.begin(), mine.end(), pj.begin() + row_start[p0]);
            for (std::size_t p = p0; p < p1; ++p) {
                std::sort(pj.begin() + row_start[p], pj.begin() + row_start[p + 1]);
                // Merge the history of row p (both rows sorted by j).
                index_t o = have_old ? old_row_start[p] : 0;
                const index_t o_end = have_old ? old_row_start[p + 1] : 0;
                for (index_t kk = row_start[p]; kk < row_start[p + 1]; ++kk) {
                    pi[kk] = static_cast<index_t>(p);
                    while (o < o_end && old_pj[o] < pj[kk]) ++o;
                    const bool found = o < o_end && old_pj[o] == pj[kk];
                    delta[kk] = found ? old_delta[o] : Vector3d::Zero();
                    // Invariant: a pair marked not touching has zero delta.
                    touching[kk] = found ? old_touching[o] : 0;
                }
            }
        }
        reset_packed_lists();
        set_x_build();
        top_X_build = top_X;
        top_Z_build = top_Z;
        ++rebuilds;
    }

    // Writes the springs of the chunks with a packing back into delta (a listed pair that is not packed does not
    // touch: +0.0). The packings stay valid.
    void sync_springs() const noexcept {
        for (std::size_t i0 = 0; i0 < n_total; i0 += detail::chunk_rows) {
            const std::size_t c = i0 / detail::chunk_rows;
            if (c >= packed_n.size() || packed_n[c] == detail::PackedLists::invalid) continue;
            const std::size_t i1 = std::min(n_total, i0 + detail::chunk_rows);
            std::fill(delta.begin() + row_start[i0], delta.begin() + row_start[i1], Vector3d::Zero());
            const std::size_t off = detail::PackedLists::region(packed_k.size(), row_start[i1], c);
            for (std::size_t q = off; q < off + packed_n[c]; ++q)
                delta[packed_k[q]] = Vector3d(packed_sx[q], packed_sy[q], packed_sz[q]);
        }
    }

    // The chunks' packed lists, to be made at their first pass (the force loop visits chunk by chunk, rows
    // descending, a row's pairs ascending), and the largest chunk's pair count.
    void reset_packed_lists() {
        max_chunk_pairs = 0;
        const std::size_t n_chunks = (n_total + detail::chunk_rows - 1) / detail::chunk_rows;
        packed_k.resize(pj.size() + detail::pad * n_chunks);
        packed_r.resize(packed_k.size());
        packed_j.resize(packed_k.size());
        packed_sx.resize(packed_k.size());
        packed_sy.resize(packed_k.size());
        packed_sz.resize(packed_k.size());
        packed_n.assign(n_chunks, detail::PackedLists::invalid);
        row_offset.resize(pj.size());
        for (std::size_t i0 = 0; i0 < n_total; i0 += detail::chunk_rows) {
            const std::size_t i1 = std::min(n_total, i0 + detail::chunk_rows);
            max_chunk_pairs = std::max<std::size_t>(max_chunk_pairs, row_start[i1] - row_start[i0]);
            for (std::size_t i = i0; i < i1; ++i)
                std::fill(row_offset.begin() + row_start[i], row_offset.begin() + row_start[i + 1],
                          static_cast<std::uint8_t>(i - i0));
        }
    }

    // Below these sizes a loop runs on one thread: fork/join and barrier costs exceed the work (and a
    // spinning OpenMP barrier on a shared, oversubscribed machine can cost a whole scheduler time slice).
    static constexpr std::ptrdiff_t parallel_min_particles = 1024;
    static constexpr std::ptrdiff_t parallel_min_pairs = 4096;

    // x_build from x, and rebuild_limit2. A grain at r has moved |r - x_b| <= |r - fl(x_b)| + |x_b - fl(x_b)| since
    // the rebuild, and each component of x_b - fl(x_b) is at most 2^-24 |x_b| (round to nearest); so a rebuild
    // when |r - fl(x_b)| exceeds skin/2 - sqrt(3) 2^-24 max|x_b| keeps every grain within skin/2 of where the list
    // was made (then two grains approach by at most one skin). The margin is ~1e-6 d for a box of tens of d.
    void set_x_build() { set_x_build(x); }
    template <class A>
    void set_x_build(const std::vector<Vector3d, A>& at) {
        x_build.resize(3 * n_total);
        double big = 0.0;
        for (std::size_t p = 0; p < n_total; ++p)
            for (int c = 0; c < 3; ++c) {
                x_build[3 * p + c] = static_cast<float>(at[p][c]);
                big = std::max(big, std::abs(static_cast<double>(x_build[3 * p + c])));
            }
        set_rebuild_limit(big);
    }
    void set_rebuild_limit(double big) noexcept {
        // 2^-23 rather than 2^-24 |fl(x_b)|: covers |x_b| slightly above |fl(x_b)| and the rounding of this bound
        const double margin = std::sqrt(3.0) * std::ldexp(big, -23);
        const double lim = std::max(0.0, 0.5 * scene.skin - margin);
        rebuild_limit2 = lim * lim;
    }
    [[nodiscard]] double wall_displacement2() const noexcept {
        const double dX = top_X - top_X_build, dZ = top_Z - top_Z_build;
        return dX * dX + dZ * dZ;
    }

    // ------------------------------------------------------------------------------------- forces ----
    // Summation order of the forces on particle p (the same for every thread count, so trajectories do not
    // depend on it): p's own row pairs (ascending j) from zero, then the pairs in which p is the partner j
    // subtracted in descending i. One thread gets it by visiting chunks and rows in descending order with
    // Newton's third law. With T threads, thread t visits its own block of rows the same way; its pairs whose
    // partner j belongs to a later thread u > t (see make_plans) are deferred (detail::DeferredPairs, in visiting
    // order), and thread u applies the deferred lists of threads u - 1, ..., 0 in that order after its own rows:
    // pairs of lower rows come later, each list is in descending i, so every particle sees exactly the one-thread
    // sequence. The bottom-wall grains, when the first thread owns them, get all their pairs from its rows.

    // Team size for the coming steps: one thread below the sizes at which a split pays (and at most one block
    // per 256 grains: smaller blocks are mostly boundary, whose pairs are deferred).
    [[nodiscard]] std::size_t team_size() const noexcept {
#ifdef _OPENMP
        const bool big = static_cast<std::ptrdiff_t>(pj.size()) >= parallel_min_pairs &&
                         static_cast<std::ptrdiff_t>(n_total) >= parallel_min_particles;
        const std::size_t most = std::max<std::size_t>(1, n_grain / 256);
        return big ? std::min(most, static_cast<std::size_t>(std::max(1, omp_get_max_threads()))) : 1;
#else
        return 1;
#endif
    }

    // First row of the last block at the latest: it must hold the wall grains (whose rows are empty).
    [[nodiscard]] std::size_t last_block_start() const noexcept {
        return n_grain / detail::chunk_rows * detail::chunk_rows;
    }

    // Blocks for T threads: kept from the last call (balanced by rebalance()) if T is the same, else whole
    // chunks with about equal numbers of listed pairs. Scratch for T threads (allocates only when something
    // grew) and fresh counters.
    void layout(std::size_t T) {
        if (split.size() != T + 1 || split[T] != n_total) {
            split.assign(T + 1, 0);
            split[T] = n_total;
            const std::size_t pairs = row_start[n_total];
            std::size_t b = 0;
            for (std::size_t u = 1; u < T; ++u) {
                const std::size_t target = pairs * u / T;
                while (b < last_block_start() && row_start[b] < target) b += detail::chunk_rows;
                split[u] = b;
            }
            balance_steps = 0;
            for (std::size_t u = 0; u < n_slots; ++u) slots[u].busy_seconds = 0.0;
            plan_rebuild = -1;
        }
        if (buffers.size() < T) buffers.resize(T);
        if (deferred.size() < T) deferred.resize(T);
        for (std::size_t u = 0; u < T; ++u) buffers[u].reserve(max_chunk_pairs);
        if (plan_rebuild != rebuilds || plans.size() != T) make_plans(T);
        if (n_slots < T) {
            slots = std::make_unique<TeamSlot[]>(T);
            n_slots = T;
            balance_steps = 0;
        }
        for (std::size_t u = 0; u < T; ++u) {
            slots[u].drifted.store(0, std::memory_order_relaxed);
            slots[u].pairs_done.store(0, std::memory_order_relaxed);
            slots[u].verdict_given.store(0, std::memory_order_relaxed);
            for (int q = 0; q < 2; ++q) {
                slots[u].m2[q] = slots[u].h_max[q] = 0.0;
                slots[u].finite[q] = true;
                slots[u].verdict[q] = Verdict::Go;
            }
        }
        barrier.reset(static_cast<unsigned>(T));
    }

    // The threads' plans for the current list and blocks. The bottom-wall grains (rows empty, partners of the
    // lowest grains) belong to the first thread when no later block's row lists one: then its rows' bottom-wall
    // pairs are its own (not handed over), and their column sums keep the one-thread order (rows descending).
    // Otherwise they stay with the last block, as the top wall does. A pair whose partner belongs to a later
    // thread is foreign: deferred (detail::DeferredPairs) to the partner's owner. A thread publishes its deferred
    // pairs after its last chunk that has one (chunks descending: the boundary chunks come first).
    void make_plans(std::size_t T) {
        plans.resize(T);
        const std::size_t nb0 = n_grain, nb1 = n_grain + n_bottom;
        bool bottom0 = T > 1 && n_bottom > 0;
        for (std::size_t m = row_start[std::min(split[1], n_total)]; bottom0 && m < row_start[n_grain]; ++m)
            bottom0 = !(pj[m] >= nb0 && pj[m] < nb1);
        chunk_foreign.assign((n_total + detail::chunk_rows - 1) / detail::chunk_rows, 0);
        partner_seen.assign(n_total, 0);
        for (std::size_t u = 0; u < T; ++u) {
            Plan& pl = plans[u];
            const bool last = u + 1 == T;
            pl.own = {};
            pl.own.j_end = static_cast<index_t>(last ? n_total : split[u + 1]);
            if (bottom0 && u == 0) pl.own.own_lo = static_cast<index_t>(nb0), pl.own.own_hi = static_cast<index_t>(nb1);
            if (bottom0 && last) pl.own.keep_lo = static_cast<index_t>(nb0), pl.own.keep_hi = static_cast<index_t>(nb1);
            pl.g0 = std::min(split[u], n_grain);
            pl.g1 = std::min(split[u + 1], n_grain);
            pl.w0 = pl.w1 = 0;
            if (last) pl.w0 = bottom0 ? nb1 : nb0, pl.w1 = n_total;
            else if (bottom0 && u == 0) pl.w0 = nb0, pl.w1 = nb1;
            pl.publish_after = Plan::none;
            pl.partners.clear();
            std::size_t foreign = 0;
            for (std::size_t i0 = split[u]; i0 < split[u + 1]; i0 += detail::chunk_rows) {
                const std::size_t i1 = std::min(split[u + 1], i0 + detail::chunk_rows);
                bool any = false;
                for (index_t m = row_start[i0]; m < row_start[i1]; ++m) {
                    if (!pl.own.foreign(pj[m])) continue;
                    any = true;
                    ++foreign;
                    if (!partner_seen[pj[m]]) {
                        partner_seen[pj[m]] = 1;
                        pl.partners.push_back(pj[m]);
                    }
                }
                chunk_foreign[i0 / detail::chunk_rows] = any ? 1 : 0;
                if (any) pl.publish_after = std::min(pl.publish_after, i0);
            }
            for (const index_t j : pl.partners) partner_seen[j] = 0;
            deferred[u].reserve(foreign);
        }
        // The grains of a block that earlier threads read (and whose handed-over pairs they send): up to the last
        // one, in whole blocks of 8 (the end-of-step pass's); the rest can be finished before those pairs arrive.
        for (std::size_t u = 0; u < T; ++u) {
            Plan& pl = plans[u];
            std::size_t end = pl.g0;
            for (std::size_t v = 0; v < u; ++v)
                for (const index_t j : plans[v].partners)
                    if (j >= pl.g0 && j < pl.g1) end = std::max<std::size_t>(end, std::size_t{j} + 1);
            pl.g_read = std::min(pl.g1, pl.g0 + (end - pl.g0 + 7) / 8 * 8);
        }
        plan_mirror(T, bottom0);
        plan_rebuild = rebuilds;
    }

    // The mirror's parts (Plan::mirror): every particle that a chunk with foreign partners reads (its rows and their
    // listed partners), copied by the particle's owner. Per owner, the hull of the grains that its own such chunks
    // read and the hull of those that the other threads' read, and whole wall ranges when one of their grains is read.
    void plan_mirror(std::size_t T, bool bottom0) {
        constexpr std::size_t empty = ~std::size_t{0};
        struct Hull {
            std::size_t lo = empty, hi = 0;
            void add(std::size_t p) noexcept { lo = std::min(lo, p), hi = std::max(hi, p + 1); }
        };
        std::vector<Hull> self(T), other(T);
        bool read_bottom = false, read_top = false;
        const std::size_t nb0 = n_grain, nb1 = n_grain + n_bottom;
        auto note = [&](std::size_t p, std::size_t reader) {
            if (p >= nb1) read_top = true;
            else if (p >= nb0) read_bottom = true;
            else {
                const std::size_t o = static_cast<std::size_t>(std::upper_bound(split.begin(), split.end(), p) - split.begin()) - 1;
                (o == reader ? self[o] : other[o]).add(p);
            }
        };
        for (std::size_t u = 0; u < T; ++u)
            for (std::size_t i0 = split[u]; i0 < split[u + 1]; i0 += detail::chunk_rows) {
                if (!chunk_foreign[i0 / detail::chunk_rows]) continue;
                const std::size_t i1 = std::min(split[u + 1], i0 + detail::chunk_rows);
                for (std::size_t i = i0; i < i1; ++i) note(i, u);
                for (index_t m = row_start[i0]; m < row_start[i1]; ++m) note(pj[m], u);
            }
        if (T > 1 && xm.size() != n_total) {
            xm.assign(n_total, Vector3d::Zero());
            vm.assign(n_total, Vector3d::Zero());
            wm.assign(n_total, Vector3d::Zero());
        }
        for (std::size_t u = 0; u < T; ++u) {
            auto& r = plans[u].mirror;
            r.clear();
            Hull a = self[u], b = other[u];
            if (a.lo != empty && b.lo != empty && a.lo <= b.hi && b.lo <= a.hi) a.add(b.lo), a.add(b.hi - 1), b = {};
            if (a.lo != empty) r.emplace_back(a.lo, a.hi);
            if (b.lo != empty) r.emplace_back(b.lo, b.hi);
            if (read_bottom && u == (bottom0 ? 0 : T - 1)) r.emplace_back(nb0, nb1);
            if (read_top && u == T - 1) r.emplace_back(nb1, n_total);
        }
    }

    // Thread tid's part of the mirror, from its particles' current x, v, w.
    void copy_mirror(std::size_t tid) noexcept {
        for (const auto& [a, b] : plans[tid].mirror)
            for (const auto& [from, to] : {std::pair{&x, &xm}, std::pair{&v, &vm}, std::pair{&w, &wm}})
                std::copy(from->data() + a, from->data() + b, to->data() + a);
    }

    [[nodiscard]] detail::PairArrays pair_arrays() noexcept {
        return {x.data(), v.data(), w.data(), rad.data(), row_start.data(), pj.data(), row_offset.data(),
                delta.data(), touching.data(), f.data(), tq.data(),
                {packed_k.data(), packed_r.data(), packed_j.data(), packed_n.data(), packed_sx.data(), packed_sy.data(),
                 packed_sz.data(), packed_k.size()}};
    }

    // Pair forces of thread tid's rows (chunks descending), its foreign partners' shares into deferred[tid],
    // published (slots[tid].pairs_done = phase) after its last chunk that has one. Meanwhile the earlier threads'
    // published lists are prefetched for apply_deferred. Returns the largest overlap.
    double pair_rows(std::size_t tid, std::size_t T, std::uint32_t phase) noexcept {
        const detail::PairParams pp(law, box, scene.dt);
        const detail::PairArrays pa = pair_arrays();
        detail::PairArrays pm = pa;  // for the chunks with foreign partners: positions and velocities from the mirror
        if (T > 1) pm.x = xm.data(), pm.v = vm.data(), pm.w = wm.data();
        const Plan& pl = plans[tid];
        detail::PairBuffer& buf = buffers[tid];
        detail::DeferredPairs& out = deferred[tid];
        std::atomic<std::uint32_t>& done = slots[tid].pairs_done;
        {
            double* __restrict fo = f[0].data();
            double* __restrict to = tq[0].data();
            // the empty rows of another block that this thread owns (the bottom wall's, for the first thread)
            for (std::size_t q = 3 * std::size_t{pl.own.own_lo}; q < 3 * std::size_t{pl.own.own_hi}; ++q) fo[q] = to[q] = 0.0;
        }
        // The foreign partners' mirrored positions and velocities were just written by their owners: their cache
        // lines come from another core. Ask for all of them at once, so that the misses overlap.
        for (const index_t j : pl.partners) {
            __builtin_prefetch(xm[j].data());
            __builtin_prefetch(vm[j].data());
            __builtin_prefetch(wm[j].data());
        }
        // The later threads read this list of the last step (they applied it before their drift, which this
        // thread's rows waited for): ask for its lines back for writing, about as many as it will take again.
        if (tid + 1 < T) detail::prefetch_for_write(out.begin(), out.end());
        out.clear();
        if (tid + 1 < T && pl.publish_after == Plan::none) detail::publish(done, phase);
        std::size_t fetched = 0;  // earlier threads whose published lists are prefetched
        double h_max = 0.0;
        for (std::size_t i1 = split[tid + 1]; i1 > split[tid];) {
            const std::size_t i0 = (i1 - 1) / detail::chunk_rows * detail::chunk_rows;
            h_max = std::max(h_max, chunk_foreign[i0 / detail::chunk_rows]
                                        ? detail::pair_chunk<true>(pp, pm, i0, i1, buf, pl.own, out)
                                        : detail::pair_chunk<false>(pp, pa, i0, i1, buf, pl.own, out));
            if (i0 == pl.publish_after) detail::publish(done, phase);
            for (; fetched < tid && slots[fetched].pairs_done.load(std::memory_order_acquire) == phase; ++fetched) {
                const char* e = reinterpret_cast<const char*>(deferred[fetched].end());
                for (const char* c = reinterpret_cast<const char*>(deferred[fetched].begin()); c < e; c += 64)
                    __builtin_prefetch(c);
            }
            i1 = i0;
        }
        return h_max;
    }

    // Thread tid's end of a force evaluation: torque, finiteness, second half kick of its grains (kick).
    bool finish_rows(std::size_t tid, bool kick) noexcept {
        const double h = 0.5 * scene.dt;
        const Plan& pl = plans[tid];
        return finish_direct(pl.g0, pl.g1, pl.w0, pl.w1, kick, h * (1.0 / scene.m), rad.data(), h_inv_I.data(),
                             rad3.data(), h_inv_I3.data(), f.data(), tq.data(), v.data(), w.data());
    }

    // Force on the top wall from its grains (the last thread's block).
    void wall_forces() noexcept {
        F_x = F_z = 0.0;
        for (std::size_t p = n_grain + n_bottom; p < n_total; ++p) {
            F_x += f[p].x();
            F_z += f[p].z();
        }
    }

    // Blow-up checks on the force evaluation of T threads stored at parity q: throws PhysicsFailure.
    void check_forces(std::size_t T, std::uint32_t q) const {
        double h_max = 0.0;
        bool finite = true;
        for (std::size_t u = 0; u < T; ++u) {
            h_max = std::max(h_max, slots[u].h_max[q]);
            finite = finite && slots[u].finite[q];
        }
        if (!finite || !std::isfinite(h_max))
            throw PhysicsFailure("step " + std::to_string(step_count) +
                                 ": non-finite force; likely cause: time step dt = " + std::to_string(scene.dt) +
                                 " too large for k/m, or pressure P too high");
        if (h_max > scene.max_overlap) {
            std::ostringstream os;
            os << "step " << step_count << ": overlap h = " << h_max << " d exceeds max_overlap = " << scene.max_overlap
               << " d; likely cause: time step dt = " << scene.dt << " too large for k/m, or pressure P = " << scene.P
               << " / wall velocity V = " << V_x << " too high for k = " << scene.k;
            throw PhysicsFailure(os.str());
        }
    }
    [[nodiscard]] bool forces_ok(std::size_t T, std::uint32_t q) const noexcept {
        for (std::size_t u = 0; u < T; ++u)
            if (!slots[u].finite[q] || !(slots[u].h_max[q] <= scene.max_overlap)) return false;
        return true;
    }

    // ---------------------------------------------------------------------------------- integrate ----
    void kick_wall(double h) {
        if (!scene.walls) return;
        // While compressing, a light wall (compress_wall_mass) and a speed cap: the loose pack is not rammed,
        // and the wall-on-packing oscillation is fast enough for the contact damping to kill it quickly.
        // The settled packing is static, so the preparation wall mass does not matter afterwards.
        const bool compressing = phase == Phase::Compressing;
        top_Vz += h * (F_z - scene.P * scene.L * scene.L) / (compressing ? scene.compress_wall_mass : scene.wall_mass);
        if (compressing) top_Vz = std::clamp(top_Vz, -scene.compress_speed_max, scene.compress_speed_max);
    }

    // Velocity Verlet: half kick, drift, forces at the new positions (the velocity-dependent damping and
    // tangential increment use the half-step velocities, as in LAMMPS), half kick. Second order for the
    // conservative part; the top wall's z degree of freedom is integrated by the same scheme.
    //
    // advance(n) runs n steps on a team of T threads inside one OpenMP parallel region (T = 1: no region). Per
    // step, thread t:
    //   drift of its grains (the last thread also moves the top wall), announced (`drifted`) with its largest
    //   displacement -> waits for the drifts of the later threads (its rows' partners are theirs or its own) ->
    //   its rows, chunks descending: those with pairs whose partner is a later thread's (the boundary chunks,
    //   first) hand these pairs over, published after the last of them (~5 % of the pairs) -> thread 0's
    //   verdict (given before its rows) -> finish of the grains that no earlier thread reads -> the handed-over
    //   pairs of the threads before it -> finish of the rest of its particles: torque, second half kick (the
    //   last thread: wall force, wall kick), fused with the next step's kick and drift.
    // No barrier: each thread waits only for what it reads. A thread reads other blocks' positions and velocities
    // only in its chunks with foreign partners, after their owners announced the drift and before it publishes
    // its pairs; the owners move them again only after taking those pairs. So the threads run as a pipeline, a
    // later thread up to most of a step ahead of an earlier one, and one thread's hiccup need not stall the other.
    //
    // Rebuilds and blow-ups without a barrier. Thread t's rows are valid while no particle of blocks t, t + 1, ...
    // moved more than skin/2 since the rebuild (its partners are there): it knows that exactly after its waits,
    // and computes its rows only if so. Thread 0 sees every block's displacement and every thread's checks of the
    // last step before it starts its rows, and gives the team's verdict then: go on, rebuild, or blow-up.
    // On a rebuild the team leaves the region at that step; the later threads whose rows were valid have done
    // them (with the old list, whose every touching pair the new list has, in the same order: the trajectory does
    // not depend on when the list is made), and advance() finishes the step on one thread (finish_step_alone).
    // The rebuild steps and the results are those of one thread (rebuild when anything moved more than skin/2).
    enum class TeamExit { Done, Rebuild, Failure, Stopped };
    struct TeamResult {
        std::int64_t steps = 0;
        TeamExit exit = TeamExit::Done;
        std::uint32_t parity = 0;  // of the last force phase (where its checks are stored)
        // Rebuild: the threads from first_done on did their rows of the step in progress (T: none), which
        // then left its rows' largest overlap at parity done_parity
        std::size_t first_done = 0;
        std::uint32_t done_parity = 0;
    };

    // The observer of a Simulation::run call: after each of the call's steps s that is due (s a multiple of
    // `every`, s < n; the last one is left to the caller) the team meets at a barrier, the last thread calls it,
    // and the team meets again. Its exceptions are kept for the caller, and stop the run as false does.
    struct Sampler {
        std::int64_t every = 0, n = 0;
        Simulation::ObserverCall call = nullptr;
        void* observer = nullptr;
        const Simulation* sim = nullptr;
        bool stop = false;
        std::exception_ptr error;
        LineVector<WallProbe>* probes = nullptr;  // run_probed's record: emptied after each observer call
        [[nodiscard]] bool due(std::int64_t s) const noexcept { return s < n && s % every == 0; }
        void observe() noexcept {
            try {
                stop = !call(observer, *sim);
            } catch (...) {
                error = std::current_exception();
                stop = true;
            }
            if (probes != nullptr) probes->clear();
        }
    };

    // The end of a step that only the last thread does (it owns the top wall): wall force and kick, the wall
    // grains' velocities, the caller's per-step hook.
    template <class OnStep>
    void end_step_walls(OnStep& on_step) noexcept {
        wall_forces();
        kick_wall(0.5 * scene.dt);
        for (std::size_t p = n_grain + n_bottom; p < n_total; ++p) v[p] = Vector3d(V_x, 0.0, top_Vz);
        on_step();
    }

    // One thread's part of `steps` steps. `forces_first`: the current step's drift and rebuild check are done.
    // on_step() runs on the last thread after each step (the others may already be in the next one's drift).
    // `sampler` (may be null): the call's observer, `base` steps of the call done before these.
    template <class OnStep>
    TeamResult team_steps(std::size_t tid, std::size_t T, std::int64_t steps, bool forces_first,
                          OnStep& on_step, Sampler* sampler, std::int64_t base) noexcept {
        using clock = std::chrono::steady_clock;
        const double dt = scene.dt, h = 0.5 * dt, inv_m = 1.0 / scene.m;
        const bool last = tid + 1 == T;
        TeamSlot& me = slots[tid];
        // Busy time for rebalance(): the time in this call minus waits (T > 1 only).
        clock::time_point mark = T > 1 ? clock::now() : clock::time_point{};
        double waited = 0.0;
        auto count_busy = [&] {
            if (T == 1) return;
            const clock::time_point now = clock::now();
            me.busy_seconds += std::chrono::duration<double>(now - mark).count() - waited;
            mark = now;
            waited = 0.0;
        };
        auto stop_for = [](Verdict v) { return v == Verdict::Failure ? TeamExit::Failure : TeamExit::Rebuild; };
        std::uint32_t phases = 0;  // force phases in this region (the same count on every thread)
        bool drifted = false;      // this block's grains are kicked and moved for the coming step
        double m2_drifted = 0.0;   // and their largest squared displacement since the last rebuild
        for (std::int64_t k = 0;;) {
            const std::uint32_t q = phases & 1, next = phases + 1, qn = next & 1;
            const bool counted = forces_first;  // advance() counted this step (after its rebuild)
            double m2 = 0.0;  // forces_first: nothing moved since the rebuild
            if (!forces_first) {
                if (k == steps) {
                    count_busy();
                    return {k, TeamExit::Done, q};
                }
                // the grains' kick and drift: done by the last step's fused end-of-step pass, if there was one
                m2 = drifted ? m2_drifted
                             : kick_drift(plans[tid].g0, plans[tid].g1, h * inv_m, dt, box, rad.data(), h_inv_I.data(),
                                          v.data(), w.data(), f.data(), tq.data(), h_inv_I3.data(), x.data(),
                                          x_build.data());
                drifted = false;
                if (last) {
                    kick_wall(h);
                    top_X += dt * V_x;
                    top_Z += dt * top_Vz;
                    place_top_wall();
                    m2 = std::max(m2, wall_displacement2());
                }
            }
            if (T > 1) copy_mirror(tid);  // before the drift is announced (the earlier threads then read it)
            me.m2[qn] = m2;
            // Rebuild when anything that this step's rows reach moved more than skin/2 (two particles then
            // approach by at most one skin). A NaN also fails the test and the rebuild reports it.
            if (T == 1) {
                if (!(m2 <= rebuild_limit2)) return {k, TeamExit::Rebuild, q, 1, 0};
            } else {
                me.cpu.store(detail::current_cpu(), std::memory_order_relaxed);
                if (tid > 0) detail::publish(me.drifted, next);
                double m2_rows = m2;
                for (std::size_t u = tid + 1; u < T; ++u) {
                    waited += detail::wait_for(slots[u].drifted, next, &slots[u].cpu);
                    m2_rows = std::max(m2_rows, slots[u].m2[qn]);
                }
                if (tid == 0) {
                    const Verdict say = !forces_ok(T, q)               ? Verdict::Failure  // the last step's forces
                                        : !(m2_rows <= rebuild_limit2) ? Verdict::Rebuild
                                                                       : Verdict::Go;
                    me.verdict[qn] = say;
                    detail::publish(me.verdict_given, next);
                    if (say != Verdict::Go) {
                        count_busy();
                        // the later threads whose rows are valid do them: those after the last block that moved
                        std::size_t first_done = T;
                        while (first_done > 1 && slots[first_done - 1].m2[qn] <= rebuild_limit2) --first_done;
                        return {k, stop_for(say), q, first_done, qn};
                    }
                } else if (!(m2_rows <= rebuild_limit2)) {
                    // thread 0 saw it too: rebuild or blow-up
                    waited += detail::wait_for(slots[0].verdict_given, next, &slots[0].cpu);
                    count_busy();
                    return {k, stop_for(slots[0].verdict[qn]), q};
                }
            }
            forces_first = false;
            phases = next;
            me.h_max[qn] = pair_rows(tid, T, phases);
            // End of the step: torque, finiteness, second half kick; when another step follows in this call, fused
            // with that step's first half kick and drift of this block's grains (the same operations, one pass),
            // unless the observer is to see the state after this step.
            const bool observe = sampler != nullptr && sampler->due(base + k + 1);
            const bool fuse = k + 1 < steps && !observe;
            const Plan& pl = plans[tid];
            auto end_pass = [&](std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, double& m2_out) {
                return finish_kick_drift(g0, g1, w0, w1, h * inv_m, dt, box, rad.data(), h_inv_I.data(), rad3.data(),
                                         h_inv_I3.data(), f.data(), tq.data(), v.data(), w.data(), x.data(),
                                         x_build.data(), m2_out);
            };
            bool early_ok = true;  // the grains that no earlier thread reads, finished before the handed-over pairs
            double m2_early = 0.0;
            if (tid > 0) {
                waited += detail::wait_for(slots[0].verdict_given, phases, &slots[0].cpu);
                if (slots[0].verdict[qn] != Verdict::Go) {  // its rows are done (for the step after the rebuild)
                    count_busy();
                    return {k, stop_for(slots[0].verdict[qn]), q};
                }
                if (fuse) early_ok = end_pass(pl.g_read, pl.g1, 0, 0, m2_early);
                for (std::size_t u = tid; u-- > 0;) {
                    waited += detail::wait_for(slots[u].pairs_done, phases, &slots[u].cpu);
                    if (u == 0) {
                        // No earlier thread reads this block's part of the mirror any more in this step; the next
                        // drift's copy writes it: ask for those lines while applying the pairs.
                        for (const auto& [a, b] : pl.mirror)
                            for (const auto* m : {&xm, &vm, &wm}) detail::prefetch_for_write(m->data() + a, m->data() + b);
                    }
                    apply_deferred(deferred[u], split[tid], split[tid + 1], f.data(), tq.data());
                }
            }
            if (last && !counted) {  // the step goes ahead (T > 1: thread 0 said so)
                ++step_count;
                t += dt;
            }
            if (fuse) {
                const std::size_t g_late = tid > 0 ? pl.g_read : pl.g1;
                drifted = end_pass(pl.g0, g_late, pl.w0, pl.w1, m2_drifted) && early_ok;
                m2_drifted = std::max(m2_drifted, m2_early);
                me.finite[qn] = drifted;
            } else {
                me.finite[qn] = finish_rows(tid, true);
            }
            ++k;
            if (last) {
                end_step_walls(on_step);
                ++balance_steps;
            }
            if (observe) {
                if (T > 1) {
                    count_busy();
                    barrier.arrive_and_wait();  // every thread's finish is done: the state after step k
                }
                if (!forces_ok(T, qn)) return {k, TeamExit::Failure, qn};
                if (last) {
                    sampler->observe();
                    // the team is parked: the blocks can move here too (a call may not leave its region for long)
                    if (T > 1 && balance_steps >= rebalance_steps) {
                        rebalance(T);
                        if (plan_rebuild != rebuilds) make_plans(T);
                    }
                }
                if (T > 1) {
                    barrier.arrive_and_wait();  // the observer is done (its time is nobody's busy time)
                    mark = clock::now();
                }
                if (sampler->stop) return {k, TeamExit::Stopped, qn};
            }
            if (T == 1 && !forces_ok(1, qn)) return {k, TeamExit::Failure, qn};
        }
    }

    // The rest of a step whose team stopped for a rebuild after threads first, ..., T - 1 did their rows with the
    // old list (valid: see team_steps), on one thread with the new list: the handed-over pairs of those threads
    // (last to first), then the rows below theirs, chunks descending, partners' shares direct; so every particle
    // gets its one-thread sum (its row, then its column in descending i). Then every particle's finish and the
    // walls', and the blow-up checks (PhysicsFailure).
    template <class OnStep>
    void finish_step_alone(std::size_t T, std::size_t first, std::uint32_t done_parity, OnStep& on_step) {
        const std::size_t rows_to = split[first];
        double* fo = f[0].data();
        double* to = tq[0].data();
        // the bottom-wall grains, if the first thread owned them: no later thread zeroes their empty rows
        for (std::size_t q = 3 * std::size_t{plans[0].own.own_lo}; q < 3 * std::size_t{plans[0].own.own_hi}; ++q)
            fo[q] = to[q] = 0.0;
        for (std::size_t u = T - 1; u-- > first;) apply_deferred(deferred[u], 0, n_total, f.data(), tq.data());
        double h_max = 0.0;
        for (std::size_t u = first; u < T; ++u) h_max = std::max(h_max, slots[u].h_max[done_parity]);
        const detail::PairParams pp(law, box, scene.dt);
        const detail::PairArrays pa = pair_arrays();
        detail::PairBuffer& buf = buffers[0];
        buf.reserve(max_chunk_pairs);
        const detail::Ownership all{};  // no foreign partner
        for (std::size_t i1 = rows_to; i1 > 0;) {
            const std::size_t i0 = (i1 - 1) / detail::chunk_rows * detail::chunk_rows;
            h_max = std::max(h_max, detail::pair_chunk<false>(pp, pa, i0, i1, buf, all, deferred[0]));
            i1 = i0;
        }
        const double h = 0.5 * scene.dt;
        slots[0].h_max[0] = h_max;
        slots[0].finite[0] = finish_direct(0, n_grain, n_grain, n_total, true, h / scene.m, rad.data(), h_inv_I.data(),
                                           rad3.data(), h_inv_I3.data(), f.data(), tq.data(), v.data(), w.data());
        end_step_walls(on_step);
        check_forces(1, 0);
    }

    // Moves the block boundaries towards equal busy times of the threads (measured since the last call; the
    // threads wait for each other's data every step, so the step lasts as long as the busiest thread). The times include whatever slows one
    // core (interrupts, a neighbour's job) and the uneven extra work (cross pairs, walls), which a split by pair
    // counts cannot know. Results do not depend on the split.
    static constexpr std::int64_t rebalance_steps = 100;  // ~10 ms of steps: long enough to average jitter
    void rebalance(std::size_t T) noexcept {
        // chunks per call (128 rows): a preempted thread's time is not trusted far
        constexpr std::ptrdiff_t max_shift = 128 / static_cast<std::ptrdiff_t>(detail::chunk_rows);
        for (std::size_t u = 1; u < T; ++u) {
            const double Pa = slots[u - 1].busy_seconds, Pb = slots[u].busy_seconds;
            const double chunks = static_cast<double>(split[u + 1] - split[u - 1]) / detail::chunk_rows;
            if (!(Pa + Pb > 0.0) || chunks < 2.0) continue;
            const double per_chunk = (Pa + Pb) / chunks;
            // moving one chunk across changes Pa - Pb by about 2 per_chunk
            const auto shift = std::clamp<std::ptrdiff_t>(std::lround((Pa - Pb) / (2.0 * per_chunk)), -max_shift,
                                                          max_shift);
            const auto lo = static_cast<std::ptrdiff_t>(split[u - 1]);
            const auto hi = static_cast<std::ptrdiff_t>(std::min(split[u + 1], last_block_start()));
            const auto b = static_cast<std::ptrdiff_t>(split[u]) - shift * static_cast<std::ptrdiff_t>(detail::chunk_rows);
            const auto moved = static_cast<std::size_t>(std::clamp(b, lo, std::max(lo, hi)));
            if (moved != split[u]) plan_rebuild = -1;  // the plans follow the blocks
            split[u] = moved;
        }
        for (std::size_t u = 0; u < T; ++u) slots[u].busy_seconds = 0.0;
        balance_steps = 0;
    }

    // Returns the steps taken: n, or fewer if the sampler's observer stopped the run.
    template <class OnStep>
    std::int64_t advance(std::int64_t n, OnStep&& on_step, Sampler* sampler = nullptr) {
        // An observer of run() that steps the simulation would step it under the parked team.
        if (advancing) throw std::logic_error("Simulation stepped from inside the observer of its own run()");
        advancing = true;
        struct Clear {
            bool& b;
            ~Clear() { b = false; }
        } clear{advancing};
        bool forces_first = false;
        std::int64_t done = 0;
        while (done < n) {
            std::size_t T = team_size();
            layout(T);
            TeamResult r;
            if (T > 1) {
                bool full_team = true;
#pragma omp parallel num_threads(static_cast<int>(T))
                {
                    const auto tid = static_cast<std::size_t>(omp_get_thread_num());
                    if (static_cast<std::size_t>(omp_get_num_threads()) != T) {
                        if (tid == 0) full_team = false;  // fewer threads than asked: run on one below
                    } else {
                        const TeamResult mine = team_steps(tid, T, n - done, forces_first, on_step, sampler, done);
                        if (tid == 0) r = mine;  // every thread ends with the same exit; thread 0 knows who did rows
                    }
                }
                if (!full_team) {
                    T = 1;
                    layout(1);
                }
            }
            if (T == 1) r = team_steps(0, 1, n - done, forces_first, on_step, sampler, done);
            done += r.steps;
            if (r.exit == TeamExit::Failure || (r.exit != TeamExit::Rebuild && r.steps > 0)) check_forces(T, r.parity);
            forces_first = false;
            if (r.exit == TeamExit::Rebuild) {
                rebuild();
                ++step_count;
                t += scene.dt;
                forces_first = r.first_done == T;  // else later threads did their rows: the step ends here
                if (!forces_first) {
                    finish_step_alone(T, r.first_done, r.done_parity, on_step);
                    ++done;
                    if (sampler != nullptr && sampler->due(done)) {
                        sampler->observe();
                        if (sampler->stop) break;
                    }
                }
            }
            if (T > 1 && balance_steps >= rebalance_steps) rebalance(T);
            if (r.exit == TeamExit::Stopped) break;
        }
        return done;
    }

    void initialise_forces() {
        rebuild();
        layout(1);
        slots[0].h_max[0] = pair_rows(0, 1, 0);  // one block: nothing foreign
        slots[0].finite[0] = finish_rows(0, false);
        wall_forces();
        check_forces(1, 0);
    }

    [[nodiscard]] double kinetic_energy() const noexcept {
        double e = 0.0;
        for (std::size_t p = 0; p < n_grain; ++p)
            e += 0.5 * scene.m * v[p].squaredNorm() + 0.5 * w[p].squaredNorm() / inv_inertia[p];
        return e;
    }
};

// ------------------------------------------------------------------------------------ Simulation ----
Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Simulation::Simulation(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {
    std::mt19937_64 rng(scene.seed);
    impl_->insert_grains(rng);
    impl_->initialise_forces();
}

Simulation::Simulation(const Scene& scene, const GrainState& grains) : impl_(std::make_unique<Impl>(scene)) {
    impl_->take_grains(grains);
    impl_->initialise_forces();
}

Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

bool Simulation::prepare() {
    Impl& s = *impl_;
    if (!s.scene.walls) throw InvalidParameter("Scene.walls = false: prepare() needs walls; allowed: true");
    s.phase = Phase::Compressing;
    s.V_x = 0.0;
    const double PL2 = s.scene.P * s.scene.L * s.scene.L;
    const auto window = std::max<std::int64_t>(1, std::llround(10.0 / s.scene.dt));  // 10 time units
    const auto needed = static_cast<std::int64_t>(std::ceil(s.scene.settle_time / (10.0)));
    std::int64_t good_windows = 0;
    bool settled = false;
    const double t_end = s.t + s.scene.prepare_max_time;
    while (s.t < t_end) {
        double fz_sum = 0.0;
        s.advance(window, [&]() noexcept { fz_sum += s.F_z; });
        const double fz_mean = fz_sum / static_cast<double>(window);
        const double ke = s.kinetic_energy() / static_cast<double>(s.n_grain);
        const bool ok = std::abs(fz_mean - PL2) < s.scene.settle_pressure_tol * PL2 &&
                        ke < s.scene.settle_kinetic_energy * s.scene.P;
        good_windows = ok ? good_windows + 1 : 0;
        if (good_windows > needed) { settled = true; break; }
    }
    s.phase = Phase::Shearing;
    // The light preparation wall rattles at ~1e-3 d sqrt(k/m); carried over to the real wall mass that
    // momentum would be wall_mass/compress_wall_mass times larger and start a slow wall oscillation.
    s.top_Vz = 0.0;
    s.V_x = s.scene.V;
    s.slip_origin = s.top_X;
    for (std::size_t p = s.n_grain + s.n_bottom; p < s.n_total; ++p) s.v[p].x() = s.V_x;
    return settled;
}

void Simulation::step(std::int64_t n) {
    impl_->advance(n, []() noexcept {});
}

std::int64_t Simulation::run_observed(std::int64_t n, std::int64_t every, ObserverCall call, void* observer,
                                      bool probe) {
    if (n <= 0) return 0;
    Impl& m = *impl_;
    auto* log = probe ? &m.probe_log : nullptr;
    Impl::Sampler sampler{every, n, call, observer, this, false, nullptr, log};
    struct Clear {
        LineVector<WallProbe>& v;
        ~Clear() { v.clear(); }  // probes() is empty outside the observer, also after an exception
    } clear{m.probe_log};
    m.probe_log.clear();
    std::int64_t done = 0;
    if (probe) {
        m.probe_log.reserve(static_cast<std::size_t>(std::min(every, n)));  // not in the time loop
        // on the last thread, after each step's wall force and wall kick (no other thread writes what these read);
        // at most `every` records between two observer calls, so no allocation
        auto record = [this, &m]() noexcept {
            m.probe_log.push_back({steps(), time(), slip(), wall_velocity(), wall_force_x(), wall_force_z(),
                                   thickness(), mu()});
        };
        done = m.advance(n, record, &sampler);
    } else {
        done = m.advance(n, []() noexcept {}, &sampler);
    }
    if (sampler.error) std::rethrow_exception(sampler.error);
    if (!sampler.stop) call(observer, *this);  // after the last step
    return done;
}

std::span<const WallProbe> Simulation::probes() const noexcept { return impl_->probe_log; }

double Simulation::time() const noexcept { return impl_->t; }
std::int64_t Simulation::steps() const noexcept { return impl_->step_count; }
Phase Simulation::phase() const noexcept { return impl_->phase; }
double Simulation::slip() const noexcept { return impl_->top_X - impl_->slip_origin; }
double Simulation::wall_velocity() const noexcept { return impl_->V_x; }
void Simulation::set_wall_velocity(double V) {
    if (!std::isfinite(V)) throw InvalidParameter("wall velocity V = " + std::to_string(V) + " is invalid; allowed: finite");
    impl_->V_x = V;
    for (std::size_t p = impl_->n_grain + impl_->n_bottom; p < impl_->n_total; ++p) impl_->v[p].x() = V;
}
double Simulation::wall_velocity_z() const noexcept { return impl_->top_Vz; }
double Simulation::wall_force_x() const noexcept { return impl_->F_x; }
double Simulation::wall_force_z() const noexcept { return impl_->F_z; }
double Simulation::mu() const noexcept {
    return -impl_->F_x / (impl_->scene.P * impl_->scene.L * impl_->scene.L);
}
double Simulation::thickness() const noexcept { return impl_->scene.walls ? impl_->top_Z - 1.0 : 0.0; }
double Simulation::top_wall_z() const noexcept { return impl_->top_Z; }
double Simulation::bottom_wall_z() const noexcept { return 0.0; }
std::size_t Simulation::grains() const noexcept { return impl_->n_grain; }
std::size_t Simulation::wall_grains() const noexcept { return impl_->n_bottom + impl_->n_top; }
std::size_t Simulation::bottom_wall_grains() const noexcept { return impl_->n_bottom; }
std::span<const Vector3d> Simulation::positions() const noexcept { return impl_->x; }
std::span<const Vector3d> Simulation::velocities() const noexcept { return impl_->v; }
std::span<const Vector3d> Simulation::angular_velocities() const noexcept { return impl_->w; }
std::span<const double> Simulation::radii() const noexcept { return impl_->rad; }
std::span<const Vector3d> Simulation::forces() const noexcept { return impl_->f; }
std::span<const Vector3d> Simulation::torques() const noexcept { return impl_->tq; }
double Simulation::kinetic_energy() const noexcept { return impl_->kinetic_energy(); }
const Scene& Simulation::scene() const noexcept { return impl_->scene; }
std::int64_t Simulation::neighbour_rebuilds() const noexcept { return impl_->rebuilds; }

double Simulation::contacts_per_particle() const noexcept {
    const Impl& s = *impl_;
    std::size_t c = 0;
    for (std::size_t k = 0; k < s.pj.size(); ++k)
        if (s.touching[k]) c += s.is_wall(s.pj[k]) ? 1 : 2;  // pi < pj, so only pj can be a wall grain
    return s.n_grain ? static_cast<double>(c) / static_cast<double>(s.n_grain) : 0.0;
}

std::vector<ContactRecord> Simulation::contacts() const {
    const Impl& s = *impl_;
    s.sync_springs();
    std::vector<ContactRecord> out(s.pj.size());
    for (std::size_t k = 0; k < s.pj.size(); ++k) out[k] = ContactRecord{s.pi[k], s.pj[k], s.delta[k], s.touching[k] != 0};
    return out;
}

void Simulation::rebuild_neighbours() { impl_->rebuild(); }

// ------------------------------------------------------------------------------------ checkpoint ----
namespace {
constexpr char magic[8] = {'G', 'O', 'U', 'G', 'E', 'D', 'E', 'M'};
// Version 3 holds the scene's sliding rule (files of versions 1 and 2 are read with the paper's rule, the only one
// then); version 1 also held a per-pair force store, which is read and dropped.
constexpr std::uint32_t checkpoint_version = 3;

template <class T>
void put(std::ostream& o, const T& v) {
    o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T, class A>
void put_vec(std::ostream& o, const std::vector<T, A>& v) {
    put<std::uint64_t>(o, v.size());
    o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get(std::istream& in, T& v) {
    in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in) throw CheckpointError("checkpoint truncated");
}
template <class T, class A>
void get_vec(std::istream& in, std::vector<T, A>& v) {
    std::uint64_t n = 0;
    get(in, n);
    if (n > (std::uint64_t{1} << 34)) throw CheckpointError("checkpoint corrupt: array size " + std::to_string(n));
    v.resize(n);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in) throw CheckpointError("checkpoint truncated");
}

template <class Io, class S>
void scene_fields(Io&& io, S& s, std::uint32_t version) {
    io(s.L); io(s.H); io(s.n_grains); io(s.packing_fraction); io(s.walls); io(s.P); io(s.V); io(s.wall_mass);
    io(s.k); io(s.k_t); io(s.mu_e); io(s.zeta); io(s.m); io(s.dt); io(s.skin); io(s.seed); io(s.max_overlap);
    io(s.wall_jitter); io(s.insert_packing_fraction); io(s.prepare_max_time); io(s.settle_time);
    io(s.settle_pressure_tol); io(s.settle_kinetic_energy); io(s.compress_speed_max); io(s.compress_wall_mass);
    if (version >= 3) io(s.sliding_rule);
}
}  // namespace

void Simulation::save(std::ostream& o) const {
    const Impl& s = *impl_;
    o.write(magic, sizeof magic);
    put(o, checkpoint_version);
    scene_fields([&](const auto& f) { put(o, f); }, s.scene, checkpoint_version);
    put<std::uint64_t>(o, s.n_grain); put<std::uint64_t>(o, s.n_bottom); put<std::uint64_t>(o, s.n_top);
    put(o, s.top_X); put(o, s.top_Z); put(o, s.top_Vz); put(o, s.V_x); put(o, s.slip_origin);
    put(o, s.F_x); put(o, s.F_z); put(o, static_cast<std::uint8_t>(s.phase)); put(o, s.step_count); put(o, s.t);
    put(o, s.top_X_build); put(o, s.top_Z_build); put(o, s.rebuilds);
    put_vec(o, s.x); put_vec(o, s.v); put_vec(o, s.w); put_vec(o, s.f); put_vec(o, s.tq);
    put_vec(o, s.rad); put_vec(o, s.wall_local);
    s.sync_springs();
    put_vec(o, s.row_start); put_vec(o, s.pi); put_vec(o, s.pj); put_vec(o, s.delta);
    put_vec(o, s.touching);
    {
        std::vector<Vector3d> xb(s.n_total);  // stored as doubles (the format of version 2; exact)
        for (std::size_t p = 0; p < s.n_total; ++p)
            xb[p] = Vector3d(s.x_build[3 * p], s.x_build[3 * p + 1], s.x_build[3 * p + 2]);
        put_vec(o, xb);
    }
    if (!o) throw CheckpointError("checkpoint write failed");
}

Simulation Simulation::load(std::istream& in) {
    char m[8] = {};
    in.read(m, sizeof m);
    if (!in || std::memcmp(m, magic, sizeof m) != 0) throw CheckpointError("not a gouge DEM checkpoint (bad magic)");
    std::uint32_t version = 0;
    get(in, version);
    if (version < 1 || version > checkpoint_version)
        throw CheckpointError("unsupported checkpoint version " + std::to_string(version) + "; supported: 1 to " +
                              std::to_string(checkpoint_version));
    Scene scene;
    scene_fields([&](auto& f) { get(in, f); }, scene, version);
    std::unique_ptr<Impl> impl;
    try {
        impl = std::make_unique<Impl>(scene);
    } catch (const InvalidParameter& e) {
        throw CheckpointError(std::string("checkpoint corrupt: its scene is invalid: ") + e.what());
    }
    Impl& s = *impl;
    std::uint64_t ng = 0, nb = 0, nt = 0;
    get(in, ng); get(in, nb); get(in, nt);
    s.n_grain = ng; s.n_bottom = nb; s.n_top = nt; s.n_total = ng + nb + nt;
    std::uint8_t phase = 0;
    get(in, s.top_X); get(in, s.top_Z); get(in, s.top_Vz); get(in, s.V_x); get(in, s.slip_origin);
    get(in, s.F_x); get(in, s.F_z); get(in, phase); get(in, s.step_count); get(in, s.t);
    get(in, s.top_X_build); get(in, s.top_Z_build); get(in, s.rebuilds);
    if (phase > 2) throw CheckpointError("checkpoint corrupt: phase " + std::to_string(phase));
    s.phase = static_cast<Phase>(phase);
    get_vec(in, s.x); get_vec(in, s.v); get_vec(in, s.w); get_vec(in, s.f); get_vec(in, s.tq);
    get_vec(in, s.rad); get_vec(in, s.wall_local);
    get_vec(in, s.row_start); get_vec(in, s.pi); get_vec(in, s.pj); get_vec(in, s.delta);
    std::vector<Vector3d> pf, pc;  // version 1 only: read and dropped
    if (version == 1) { get_vec(in, pf); get_vec(in, pc); }
    get_vec(in, s.touching);
    std::vector<Vector3d> xb;
    get_vec(in, xb);
    const std::size_t np = s.pj.size();
    if (s.x.size() != s.n_total || s.v.size() != s.n_total || s.w.size() != s.n_total || s.f.size() != s.n_total ||
        s.tq.size() != s.n_total || s.rad.size() != s.n_total || s.wall_local.size() != nb + nt ||
        s.row_start.size() != s.n_total + 1 || s.pi.size() != np || s.delta.size() != np ||
        (version == 1 && (pf.size() != np || pc.size() != np)) || s.touching.size() != np ||
        xb.size() != s.n_total || s.row_start.back() != np)
        throw CheckpointError("checkpoint corrupt: inconsistent array sizes");
    for (index_t q : s.pj)
        if (q >= s.n_total) throw CheckpointError("checkpoint corrupt: pair index out of range");
    // rounded to float as at a rebuild (exact for files of this engine; older ones stored the doubles, whose
    // rounding the rebuild limit allows for)
    s.set_x_build(xb);
    s.set_inertia();
    s.reset_packed_lists();
    return Simulation(std::move(impl));
}

}  // namespace gouge::dem

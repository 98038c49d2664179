// SPDX-License-Identifier: MIT
// The integrator's three passes (kick_drift, finish_direct, finish_kick_drift) with each of their SIMD block
// passes (none, AVX2, AVX-512, and the widest: the engine's choice) against a scalar velocity-Verlet step written
// here from the passes' stated operations, bit for bit, on grains that cross the periodic faces, move more than
// half a box from their last rebuild position, and fill blocks of eight and four with a remainder.
#include <gouge/dem/box.hpp>

#include "integrator.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace gouge::dem;
using Eigen::Vector3d;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int d = 0; d < 3; ++d)
            if (!same_bits(a[i][d], b[i][d])) return false;
    return a.size() == b.size();
}

// Whether this CPU runs a set of block passes, asked here independently of the engine.
bool cpu_runs(detail::BlockLanes lanes) {
#if defined(__GNUC__) && defined(__x86_64__)
    if (lanes == detail::BlockLanes::avx2) return __builtin_cpu_supports("avx2");
    if (lanes == detail::BlockLanes::avx512) return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#endif
    return lanes == detail::BlockLanes::none || lanes == detail::BlockLanes::widest;
}
std::string name(detail::BlockLanes lanes) {
    switch (lanes) {
        case detail::BlockLanes::widest: return "widest";
        case detail::BlockLanes::none: return "none";
        case detail::BlockLanes::avx2: return "avx2";
        case detail::BlockLanes::avx512: return "avx512";
    }
    return "?";
}

// g grains then nw wall grains in a box of edge L; radii, inertia and their per-component copies as the engine
// keeps them (Particles).
struct State {
    PeriodicBox box{6.0};
    std::size_t g, nw;
    double h_inv_m = 0.025 / 0.7, dt = 0.05;
    std::vector<Vector3d> x, v, w, f, tq;
    std::vector<double> rad, h_inv_I, rad3, h_inv_I3;
    std::vector<float> x_build;
    State(std::size_t grains, std::size_t walls) : g(grains), nw(walls) {
        const std::size_t n = g + nw;
        std::mt19937_64 rng(2009);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double L = box.L;
        for (std::size_t i = 0; i < n; ++i) {
            // every third grain within a step of a face in x or y (or on it), some far from their rebuild position
            Vector3d p(u(rng) * L, u(rng) * L, 2.0 + 4.0 * u(rng));
            if (i % 3 == 0) p[i % 2] = i % 4 == 0 ? 0.02 * u(rng) : L - 0.02 * u(rng);
            if (i % 7 == 0) p[i % 2] = 0.0;
            x.push_back(p);
            v.emplace_back(2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0, 0.2 * u(rng) - 0.1);
            if (i % 3 == 0) v.back()[i % 2] = i % 4 == 0 ? -0.9 : 0.9;  // across the face this step
            w.emplace_back(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
            f.emplace_back(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
            tq.emplace_back(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
            if (i % 11 == 1) {  // a hair below 0 after the step (no force): x + L rounds to L, which wraps to 0
                x.back().x() = 0.0;
                v.back().x() = -1e-18;
                f.back().x() = 0.0;
            }
            const double R = i % 2 ? 0.35 : 0.5;
            rad.push_back(R);
            h_inv_I.push_back(0.025 / (0.4 * R * R));
            Vector3d b = p;
            if (i % 5 == 0) b[i % 2] = std::fmod(p[i % 2] + 0.55 * L, L);  // moved more than L/2 since the rebuild
            for (int d = 0; d < 3; ++d) {
                rad3.push_back(R);
                h_inv_I3.push_back(h_inv_I.back());
                x_build.push_back(static_cast<float>(b[d] + 0.01 * (u(rng) - 0.5)));
            }
        }
    }
};

// The drift of one grain's position component q (x, y wrapped into [0, L) as PeriodicBox::wrap_near) and its
// squared minimum-image displacement from the rebuild position, as integrator.hpp states them.
double drift(State& s, std::size_t i, int d) {
    const double L = s.box.L;
    double r = s.x[i][d] + s.dt * s.v[i][d];
    double e = r - static_cast<double>(s.x_build[3 * i + static_cast<std::size_t>(d)]);
    if (d < 2) {
        r = r >= L ? r - L : (r < 0.0 ? r + L : r);
        r = r >= L ? 0.0 : r;
        e = r - static_cast<double>(s.x_build[3 * i + static_cast<std::size_t>(d)]);
        e = e > 0.5 * L ? e - L : (e < -0.5 * L ? e + L : e);
    }
    s.x[i][d] = r;
    return e * e;
}
double drift_all(State& s) {
    double m2 = 0.0;
    for (std::size_t i = 0; i < s.g; ++i) {
        const double dx2 = drift(s, i, 0), dy2 = drift(s, i, 1), dz2 = drift(s, i, 2);
        m2 = std::max(m2, (dx2 + dy2) + dz2);
    }
    return m2;
}
double reference_kick_drift(State& s) {
    for (std::size_t i = 0; i < s.g; ++i)
        for (int d = 0; d < 3; ++d) {
            s.v[i][d] += s.h_inv_m * s.f[i][d];
            s.w[i][d] += s.h_inv_I[i] * s.tq[i][d];
        }
    return drift_all(s);
}
void reference_finish(State& s, bool kick) {
    for (std::size_t i = 0; i < s.g + s.nw; ++i)
        for (int d = 0; d < 3; ++d) {
            s.tq[i][d] = s.rad[i] * s.tq[i][d];
            if (kick && i < s.g) {
                s.v[i][d] += s.h_inv_m * s.f[i][d];
                s.w[i][d] += s.h_inv_I[i] * s.tq[i][d];
            }
        }
}
double reference_finish_kick_drift(State& s) {
    for (std::size_t i = 0; i < s.g + s.nw; ++i)
        for (int d = 0; d < 3; ++d) {
            s.tq[i][d] = s.rad[i] * s.tq[i][d];
            if (i < s.g) {
                const double a = s.h_inv_m * s.f[i][d], al = s.h_inv_I[i] * s.tq[i][d];
                s.v[i][d] = (s.v[i][d] + a) + a;
                s.w[i][d] = (s.w[i][d] + al) + al;
            }
        }
    return drift_all(s);
}

void check_same(const State& a, const State& b) {
    CHECK(same_bits(a.x, b.x));
    CHECK(same_bits(a.v, b.v));
    CHECK(same_bits(a.w, b.w));
    CHECK(same_bits(a.tq, b.tq));
    CHECK(same_bits(a.f, b.f));
}

}  // namespace

TEST_CASE("every block pass of the integrator gives the scalar step's bits", "[integrator]") {
    using detail::BlockLanes;
    for (const BlockLanes lanes : {BlockLanes::none, BlockLanes::avx2, BlockLanes::avx512, BlockLanes::widest}) {
        if (!cpu_runs(lanes)) {
            WARN("block passes " << name(lanes) << " skipped: this CPU does not run them");
            continue;
        }
        // 45 grains: five blocks of eight, one of four and one grain; 4 grains: one block of four only
        for (const std::size_t g : {std::size_t{45}, std::size_t{4}, std::size_t{1}}) {
            SECTION(name(lanes) + ", " + std::to_string(g) + " grains") {
                const State start(g, 7);
                const std::size_t n = g + 7;
                {
                    State s = start, ref = start;
                    const double m2 = detail::kick_drift(0, g, s.h_inv_m, s.dt, s.box, s.rad.data(), s.h_inv_I.data(),
                                                         s.v.data(), s.w.data(), s.f.data(), s.tq.data(), s.h_inv_I3.data(),
                                                         s.x.data(), s.x_build.data(), lanes);
                    CHECK(same_bits(m2, reference_kick_drift(ref)));
                    check_same(s, ref);
                    CHECK(m2 > 0.1 * s.box.L * s.box.L);  // the grains far from their rebuild position count
                }
                for (const bool kick : {true, false}) {
                    State s = start, ref = start;
                    CHECK(detail::finish_direct(0, g, g, n, kick, s.h_inv_m, s.rad.data(), s.h_inv_I.data(), s.rad3.data(),
                                                s.h_inv_I3.data(), s.f.data(), s.tq.data(), s.v.data(), s.w.data(), lanes));
                    reference_finish(ref, kick);
                    check_same(s, ref);
                }
                {
                    State s = start, ref = start;
                    double m2 = -1.0;
                    CHECK(detail::finish_kick_drift(0, g, g, n, s.h_inv_m, s.dt, s.box, s.rad.data(), s.h_inv_I.data(),
                                                    s.rad3.data(), s.h_inv_I3.data(), s.f.data(), s.tq.data(), s.v.data(),
                                                    s.w.data(), s.x.data(), s.x_build.data(), m2, lanes));
                    CHECK(same_bits(m2, reference_finish_kick_drift(ref)));
                    check_same(s, ref);
                }
                // a force that is not finite, in the blocks and in the walls: the finish passes report it
                for (const std::size_t bad : {std::size_t{0}, g - 1, n - 1}) {
                    State s = start;
                    s.f[bad].y() = std::numeric_limits<double>::quiet_NaN();
                    CHECK_FALSE(detail::finish_direct(0, g, g, n, true, s.h_inv_m, s.rad.data(), s.h_inv_I.data(),
                                                      s.rad3.data(), s.h_inv_I3.data(), s.f.data(), s.tq.data(), s.v.data(),
                                                      s.w.data(), lanes));
                    State t = start;
                    t.f[bad].z() = std::numeric_limits<double>::infinity();
                    double m2 = 0.0;
                    CHECK_FALSE(detail::finish_kick_drift(0, g, g, n, t.h_inv_m, t.dt, t.box, t.rad.data(), t.h_inv_I.data(),
                                                          t.rad3.data(), t.h_inv_I3.data(), t.f.data(), t.tq.data(),
                                                          t.v.data(), t.w.data(), t.x.data(), t.x_build.data(), m2, lanes));
                    CHECK(same_bits(t.x, start.x));  // nothing moved
                }
            }
        }
    }
}

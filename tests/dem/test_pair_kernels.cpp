// SPDX-License-Identifier: MIT
// Every compiled variant of the engine's pair kernel (portable loop, AVX2, AVX-512VL) against the public
// ContactLaw on hand-made contacts with carried tangential history: sticking, sliding, unloading, separating,
// across the periodic faces, for both sliding rules. The variants must give ContactLaw's bits, whichever one the
// engine's dispatch picks on this CPU.
#include <gouge/dem/box.hpp>
#include <gouge/dem/contact.hpp>

#include "pair/kernel.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace gouge::dem;
using Eigen::Vector3d;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const Vector3d& a, const Vector3d& b) {
    return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

// Whether this CPU runs a variant, asked here independently of the engine.
bool cpu_runs(const std::string& name) {
#if defined(__GNUC__) && defined(__x86_64__)
    if (name == "avx2") return __builtin_cpu_supports("avx2");
    if (name == "avx512vl") return __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
    if (name == "avx512")
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
#endif
    return name == "plain";
}

// n contacts, pair c = (2c, 2c + 1), in a box of edge L. Kinds by c mod 6: slow tangential slip (sticks, then
// slides), fast slip (slides at once), slip reversed against an old spring (unloads), a pair flying apart (its
// normal force clamps to zero, then it opens), a spring over the limit with no tangential motion (shortened
// along itself), a rolling pair; every third pair sits across a periodic face in x or y.
struct Contacts {
    double L = 6.0;
    std::vector<Vector3d> x, v, w, delta;
    std::vector<double> rad;
    explicit Contacts(std::size_t n) {
        std::mt19937_64 rng(12345);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        auto unit = [&] {
            Vector3d d(u(rng), u(rng), u(rng));
            return Vector3d(d.normalized());
        };
        for (std::size_t c = 0; c < n; ++c) {
            const double Ri = c % 2 ? 0.35 : 0.5, Rj = c % 3 ? 0.5 : 0.35;
            const Vector3d nrm = unit();
            const double h = 0.02 + 0.03 * (0.5 + 0.5 * u(rng));
            Vector3d xi(0.5 * L + u(rng), 0.5 * L + u(rng), 3.0 + u(rng));
            if (c % 3 == 1) xi.x() = 0.05;      // j's image across x = 0
            if (c % 3 == 2) xi.y() = L - 0.05;  // across y = L
            Vector3d xj = xi - (Ri + Rj - h) * nrm;
            for (int d = 0; d < 2; ++d) xj[d] -= L * std::floor(xj[d] / L);
            Vector3d t = nrm.cross(unit()).normalized();  // a tangent
            Vector3d vi = Vector3d::Zero(), wi = Vector3d::Zero(), wj = Vector3d::Zero(), d0 = Vector3d::Zero();
            switch (c % 6) {
                case 0: vi = 2e-3 * t; break;
                case 1:
                    vi = 0.2 * t + 1e-3 * nrm;
                    wj = 0.1 * unit();
                    break;
                case 2:
                    vi = -5e-3 * t;
                    d0 = 0.05 * t;
                    break;
                case 3:
                    vi = 0.3 * nrm + 1e-2 * t;
                    d0 = 0.02 * t;
                    break;
                case 4: d0 = 0.5 * t; break;
                case 5:
                    wi = (1e-2 / Ri) * nrm.cross(t);
                    vi = 1e-2 * t;
                    wj = 0.05 * unit();
                    break;
            }
            x.push_back(xi);
            x.push_back(xj);
            v.push_back(vi);
            v.push_back(Vector3d::Zero());
            w.push_back(wi);
            w.push_back(wj);
            rad.push_back(Ri);
            rad.push_back(Rj);
            delta.push_back(d0);
        }
    }
};

// `steps` force evaluations of n contacts by kernel k, the springs carried from one to the next and the grains
// moved by v dt in between; each compared bit for bit with ContactLaw on the same state and its own springs.
void check_against_law(detail::Kernel kernel, SlidingRule rule, std::size_t n, int steps) {
    Contacts s(n);
    const ContactLaw law{HookeanNormal{1.0, 1.0}, CundallStrack{0.2, 0.6, rule}};
    const PeriodicBox box{s.L};
    const double dt = 0.05;
    const std::size_t cap = (n + detail::pad - 1) / detail::pad * detail::pad;
    std::vector<detail::index_t> k(cap), j(cap);
    std::vector<std::uint8_t> r(cap);
    std::vector<double> sx(cap), sy(cap), sz(cap);
    for (std::size_t c = 0; c < cap; ++c) {  // the padding repeats the last pair, as the engine's packing does
        const std::size_t q = std::min(c, n - 1);
        k[c] = static_cast<detail::index_t>(q);
        r[c] = static_cast<std::uint8_t>(2 * q);
        j[c] = static_cast<detail::index_t>(2 * q + 1);
    }
    detail::PairBuffer buf;
    buf.reserve(cap);
    buf.use_packed(0, k.data(), r.data(), j.data(), sx.data(), sy.data(), sz.data());
    detail::PairArrays a{};
    a.x = s.x.data();
    a.v = s.v.data();
    a.w = s.w.data();
    a.rad = s.rad.data();
    const detail::PairParams p(law, box, dt);
    std::vector<Vector3d> ref = s.delta, carried = s.delta;
    int sliding = 0, sticking = 0, open = 0;
    for (int step = 0; step < steps; ++step) {
        for (std::size_t c = 0; c < cap; ++c) {  // the kernel's own springs of the last step
            const Vector3d& d = carried[std::min(c, n - 1)];
            sx[c] = d.x();
            sy[c] = d.y();
            sz[c] = d.z();
        }
        const double h_max = kernel(p, a, buf, n);
        double h_ref = 0.0;
        for (std::size_t c = 0; c < n; ++c) {
            const std::size_t i = 2 * c, jj = 2 * c + 1;
            const ContactGeometry g = make_geometry(box.minimum_image(s.x[i] - s.x[jj]), s.v[i] - s.v[jj], s.w[i], s.w[jj],
                                                    s.rad[i], s.rad[jj]);
            const PairResult e = law(g, ref[c], dt);
            const Vector3d F = buf.force(c);
            const Vector3d C = buf.arm_cross(c);
            const Vector3d D(sx[c], sy[c], sz[c]);
            if (!same_bits(F, e.force) || !same_bits(C, e.arm_cross) || !same_bits(D, e.delta)) {
                // one failure per variant and rule (the other variants are still checked)
                FAIL_CHECK("n = " << n << ", step " << step << ", contact " << c << " (kind " << c % 6
                                  << "): kernel F, c, Delta differ from ContactLaw's");
                return;
            }
            ref[c] = e.delta;
            carried[c] = D;
            h_ref = std::max(h_ref, g.overlap);
            sliding += e.sliding ? 1 : 0;
            sticking += e.sliding ? 0 : 1;
            open += g.overlap <= 0.0 ? 1 : 0;
        }
        if (!same_bits(h_max, h_ref)) {
            FAIL_CHECK("n = " << n << ", step " << step << ": largest overlap " << h_max << ", ContactLaw's " << h_ref);
            return;
        }
        for (std::size_t q = 0; q < s.x.size(); ++q) {
            s.x[q] += dt * s.v[q];
            for (int d = 0; d < 2; ++d) s.x[q][d] = box.wrap(s.x[q][d]);
        }
    }
    if (n >= 6) {  // every kind of contact is there: the cases were all visited
        CHECK(sliding > 0);
        CHECK(sticking > 0);
        CHECK(open > 0);
    }
}

}  // namespace

TEST_CASE("every compiled pair-kernel variant gives ContactLaw's bits, for both sliding rules", "[contact][kernel]") {
    const auto variants = detail::kernel_variants();
    std::vector<std::string> names;
    for (const auto& v : variants) names.emplace_back(v.name);
#if GOUGE_DEM_AVX2
    CHECK(names == std::vector<std::string>{"plain", "avx2", "avx512vl", "avx512"});
#else
    CHECK(names == std::vector<std::string>{"plain"});
#endif
    for (const auto& v : variants) {
        CHECK(v.supported == cpu_runs(v.name));
        if (!cpu_runs(v.name)) {
            WARN("kernel variant " << v.name << " skipped: this CPU does not run it");
            continue;
        }
        for (const SlidingRule rule : {SlidingRule::paper, SlidingRule::linear_history}) {
            SECTION(std::string(v.name) + ", " + std::string(name(rule))) {
                for (const std::size_t n : {std::size_t{1}, std::size_t{5}, std::size_t{37}})
                    check_against_law(v.kernel, rule, n, 40);
            }
        }
    }
}

// SPDX-License-Identifier: MIT
// Contact kernels with hand-placed spheres and no container: normal clamp, tangential velocity,
// stick -> slip at exactly mu_e|F_n|, slip reversal, rolling without slip, torque signs.
#include <gouge/dem/contact.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace gouge::dem;
using Eigen::Vector3d;

namespace {
// Sphere i resting on sphere j along +z with overlap h; i moves with v_i, w_i, j at rest.
ContactGeometry stacked(double h, const Vector3d& v_i, const Vector3d& w_i, double R_i = 0.5, double R_j = 0.5) {
    const Vector3d r_ij(0.0, 0.0, R_i + R_j - h);
    return make_geometry(r_ij, v_i, w_i, Vector3d::Zero(), R_i, R_j);
}
}  // namespace

TEST_CASE("geometry: normal from j to i with overlap and approach velocity", "[contact]") {
    const ContactGeometry g = make_geometry(Vector3d(0.9, 0.0, 0.0), Vector3d(-0.2, 0.0, 0.0), Vector3d::Zero(),
                                            Vector3d::Zero(), 0.5, 0.5);
    CHECK(g.n.isApprox(Vector3d::UnitX()));
    CHECK(g.overlap == Approx(0.1));
    CHECK(g.v_n == Approx(-0.2));  // approaching
    CHECK(g.v_t.norm() == Approx(0.0).margin(1e-15));
}

TEST_CASE("tangential velocity equals the relative velocity of the two contact points", "[contact]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        const Vector3d r_ij = Vector3d(u(rng), u(rng), u(rng)).normalized() * 0.8;
        const Vector3d v_i(u(rng), u(rng), u(rng)), v_j(u(rng), u(rng), u(rng));
        const Vector3d w_i(u(rng), u(rng), u(rng)), w_j(u(rng), u(rng), u(rng));
        const double R_i = 0.35, R_j = 0.5;
        const ContactGeometry g = make_geometry(r_ij, v_i - v_j, w_i, w_j, R_i, R_j);
        // Independent path: material velocity of the surface point of each sphere on the line of centres.
        const Vector3d n = r_ij.normalized();
        const Vector3d vc_i = v_i + w_i.cross(-R_i * n);
        const Vector3d vc_j = v_j + w_j.cross(R_j * n);
        const Vector3d rel = vc_i - vc_j;
        const Vector3d expected = rel - n.dot(rel) * n;
        CHECK((g.v_t - expected).norm() < 1e-14);
        CHECK(std::abs(g.v_t.dot(g.n)) < 1e-14);
    }
}

TEST_CASE("normal force: Hookean plus damping and clamped repulsive", "[contact]") {
    const HookeanNormal law{1.0, 1.0};
    // Approaching: damping adds to the spring.
    CHECK(law.magnitude(stacked(0.01, Vector3d(0, 0, -0.02), Vector3d::Zero())) == Approx(0.01 + 0.02));
    // Separating slowly: spring minus damping.
    CHECK(law.magnitude(stacked(0.01, Vector3d(0, 0, 0.004), Vector3d::Zero())) == Approx(0.006));
    // Separating fast: k h - zeta v_n < 0 would attract; clamped to zero.
    CHECK(law.magnitude(stacked(0.01, Vector3d(0, 0, 0.05), Vector3d::Zero())) == 0.0);
}

TEST_CASE("projection onto the tangent plane keeps the magnitude", "[contact]") {
    const Vector3d n = Vector3d(1.0, 1.0, 0.0).normalized();
    const Vector3d d(0.3, 0.1, 0.2);
    const Vector3d p = project_to_tangent_plane(d, n);
    CHECK(std::abs(p.dot(n)) < 1e-15);
    CHECK(p.norm() == Approx(d.norm()).epsilon(1e-14));
    CHECK(project_to_tangent_plane(Vector3d::Zero(), n).norm() == 0.0);
}

TEST_CASE("oblique contact: stick then slip at exactly mu_e |F_n| and re-stick on reversal", "[contact]") {
    const double k = 1.0, k_t = 0.2, mu_e = 0.6, dt = 0.05, h = 0.01, u = 1e-3;
    const ContactLaw law{HookeanNormal{k, 1.0}, CundallStrack{k_t, mu_e}};
    const ContactGeometry g = stacked(h, Vector3d(u, 0.0, 0.0), Vector3d::Zero());  // v_n = 0: F_n = k h
    const double cap = mu_e * k * h;                                                // 0.006
    const int n_stick = static_cast<int>(std::floor(cap / (k_t * u * dt)));         // 600
    Vector3d delta = Vector3d::Zero();
    int first_slide = -1;
    for (int s = 1; s <= 900; ++s) {
        const PairResult r = law(g, delta, dt);
        delta = r.delta;
        const double expected = std::min(k_t * u * dt * s, cap);
        REQUIRE(r.f_n == Approx(k * h).epsilon(1e-15));
        REQUIRE(r.force.z() == Approx(k * h).epsilon(1e-15));
        REQUIRE(r.force.x() == Approx(-expected).epsilon(1e-9));  // opposes i's slip
        REQUIRE(std::abs(r.force.y()) < 1e-18);
        REQUIRE(std::hypot(r.force.x(), r.force.y()) <= cap * (1.0 + 1e-15));
        if (r.sliding && first_slide < 0) first_slide = s;
    }
    CHECK(first_slide >= n_stick);
    CHECK(first_slide <= n_stick + 1);
    CHECK(delta.x() == Approx(cap / k_t).epsilon(1e-14));  // spring held at the Coulomb limit
    // Reverse the slip: Delta·v_t < 0, the spring unloads linearly and the contact sticks again.
    const ContactGeometry back = stacked(h, Vector3d(-u, 0.0, 0.0), Vector3d::Zero());
    for (int s = 1; s <= 100; ++s) {
        const PairResult r = law(back, delta, dt);
        delta = r.delta;
        REQUIRE_FALSE(r.sliding);
        REQUIRE(r.force.x() == Approx(-(cap - k_t * u * dt * s)).epsilon(1e-9));
    }
}

TEST_CASE("sliding force follows the slip direction and the normal force", "[contact]") {
    const CundallStrack t{0.2, 0.6};
    const ContactGeometry g = stacked(0.01, Vector3d(0.3, 0.4, 0.0), Vector3d::Zero());
    const TangentialResult r = t(g, Vector3d::Zero(), 0.01, 1.0);  // one huge increment: immediately sliding
    CHECK(r.sliding);
    CHECK(r.force.x() == Approx(-0.006 * 0.6));
    CHECK(r.force.y() == Approx(-0.006 * 0.8));
    // Normal force gone (clamped to 0): no tangential force and the spring is released.
    const TangentialResult z = t(g, Vector3d(0.01, 0.0, 0.0), 0.0, 0.05);
    CHECK(z.force.norm() == 0.0);
    CHECK(z.delta.norm() == 0.0);
}

TEST_CASE("a sphere rolling without slip on a wall grain has v_t = 0 and the spring does no work", "[contact]") {
    const ContactLaw law{HookeanNormal{1.0, 1.0}, CundallStrack{0.2, 0.6}};
    for (double R_i : {0.35, 0.5}) {
        const double u = 0.01;
        // Rolling in +x on a surface below it (n = +z): contact point velocity v + w x (-R n) = 0
        // requires w = (0, u/R, 0).
        const ContactGeometry g = stacked(0.005, Vector3d(u, 0, 0), Vector3d(0, u / R_i, 0), R_i, 0.5);
        CHECK(g.v_t.norm() < 1e-17);  // zero up to the rounding of n
        Vector3d delta = Vector3d::Zero();
        double work = 0.0;
        for (int s = 0; s < 1000; ++s) {
            const PairResult r = law(g, delta, 0.05);
            work += (r.force - r.f_n * g.n).dot(g.v_t) * 0.05;
            delta = r.delta;
        }
        CHECK(delta.norm() < 1e-16);  // 1000 steps at rounding-level v_t; sliding would give 0.5
        CHECK(std::abs(work) < 1e-30);
        // The formula as printed in the paper, r'_ij - n(n·r'_ij) + (R_i w_i + R_j w_j)/(R_i + R_j) × r_ij,
        // does not vanish for rolling: it reports a slip of 2u (checked to make sure the test can tell).
        const Vector3d r_ij(0, 0, R_i + 0.5 - 0.005);
        const Vector3d printed = Vector3d(u, 0, 0) + (R_i * Vector3d(0, u / R_i, 0)).cross(r_ij) / (R_i + 0.5);
        CHECK(printed.norm() > 1.9 * u);
        // And a sliding sphere (no spin) does have v_t = its velocity.
        CHECK((stacked(0.005, Vector3d(u, 0, 0), Vector3d::Zero(), R_i).v_t - Vector3d(u, 0, 0)).norm() < 1e-16);
    }
}

TEST_CASE("torque on i is (-R_i n) x F_t and on j R_j/R_i times that", "[contact]") {
    const ContactLaw law{HookeanNormal{1.0, 0.0}, CundallStrack{0.2, 0.6}};
    const ContactGeometry g = stacked(0.01, Vector3d(1e-3, 0, 0), Vector3d::Zero(), 0.35, 0.5);
    const PairResult r = law(g, Vector3d::Zero(), 0.05);
    const Vector3d f_t = r.force - r.f_n * g.n;
    CHECK(f_t.x() < 0.0);
    const Vector3d tau_i = (-g.R_i * g.n).cross(f_t);
    CHECK((g.R_i * r.arm_cross - tau_i).norm() < 1e-18);
    // Friction at the bottom of i, pointing -x, spins i about +y (it starts to roll forward).
    CHECK(tau_i.y() > 0.0);
    // On j: force -F_t at arm +R_j n.
    const Vector3d tau_j = (g.R_j * g.n).cross(-f_t);
    CHECK((g.R_j * r.arm_cross - tau_j).norm() < 1e-18);
}

TEST_CASE("sliding rules: a spring at the limit turned against a new slip direction", "[contact]") {
    // Spring 1.5 times over the limit along +y, slip along +x: the paper's rule does not integrate (the contact
    // neither rolls nor unloads) and slides against the slip; linear_history integrates, then shortens the
    // spring along itself, and the force follows the spring.
    const double k_t = 0.2, mu_e = 0.6, f_n = 0.01, dt = 0.05, u = 0.1, cap = mu_e * f_n;
    const ContactGeometry g = stacked(0.01, Vector3d(u, 0.0, 0.0), Vector3d::Zero());
    const Vector3d old(0.0, 1.5 * cap / k_t, 0.0);
    const TangentialResult paper = CundallStrack{k_t, mu_e, SlidingRule::paper}(g, old, f_n, dt);
    CHECK(paper.sliding);
    CHECK(paper.force.x() == Approx(-cap));
    CHECK(paper.force.y() == 0.0);
    CHECK(paper.delta.x() == Approx(cap / k_t));
    const TangentialResult lammps = CundallStrack{k_t, mu_e, SlidingRule::linear_history}(g, old, f_n, dt);
    const Vector3d grown = old + dt * Vector3d(u, 0.0, 0.0);
    CHECK(lammps.sliding);
    CHECK(lammps.force.norm() == Approx(cap).epsilon(1e-14));
    CHECK((lammps.force + cap * grown.normalized()).norm() < 1e-16);          // along -Delta
    CHECK((lammps.delta - (cap / k_t) * grown.normalized()).norm() < 1e-15);  // on the limit
    CHECK((lammps.force + k_t * lammps.delta).norm() < 1e-17);                // F_t = -k_t Delta
}

TEST_CASE("sliding rules agree under a steady one-way slip", "[contact]") {
    const double k = 1.0, k_t = 0.2, mu_e = 0.6, dt = 0.05, h = 0.01, u = 1e-3;
    const ContactLaw paper{HookeanNormal{k, 1.0}, CundallStrack{k_t, mu_e, SlidingRule::paper}};
    const ContactLaw lammps{HookeanNormal{k, 1.0}, CundallStrack{k_t, mu_e, SlidingRule::linear_history}};
    const ContactGeometry g = stacked(h, Vector3d(u, 0.0, 0.0), Vector3d::Zero());
    Vector3d a = Vector3d::Zero(), b = Vector3d::Zero();
    for (int s = 0; s < 900; ++s) {  // sticks for ~600 steps, then slides
        const PairResult ra = paper(g, a, dt), rb = lammps(g, b, dt);
        REQUIRE((ra.force - rb.force).norm() < 1e-15);
        REQUIRE(ra.sliding == rb.sliding);
        a = ra.delta;
        b = rb.delta;
    }
    CHECK(a.x() == Approx(mu_e * k * h / k_t).epsilon(1e-14));
}

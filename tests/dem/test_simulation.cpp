// SPDX-License-Identifier: MIT
// Whole-engine tests on tiny systems: restitution, periodic images, momentum, neighbour list against
// brute force, history across rebuilds, checkpoint bit-identity, pressure balance, sheared friction, errors.
#include <gouge/dem/box.hpp>
#include <gouge/dem/simulation.hpp>
#include <gouge/experiments/prepare.hpp>

#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace gouge::dem;
using Eigen::Vector3d;

namespace {

Scene open_scene() {
    Scene s;
    s.walls = false;
    return s;
}

// Restitution coefficient of a head-on collision of two equal spheres with the repulsive-only clamp:
// h(t) = (v0/w) e^{-g t} sin(w t) until the force k h + zeta h' first vanishes at w t* = pi - atan2(zeta w,
// k - zeta g); after that the grains fly apart freely, so e = -h'(t*)/v0.
double clamped_restitution(double k, double zeta, double m_eff) {
    const double g = zeta / (2.0 * m_eff);
    const double w = std::sqrt(k / m_eff - g * g);
    const double ts = (std::acos(-1.0) - std::atan2(zeta * w, k - zeta * g)) / w;
    return -std::exp(-g * ts) * (std::cos(w * ts) - g / w * std::sin(w * ts));
}

double collide(double zeta, double dt) {
    Scene s = open_scene();
    s.zeta = zeta;
    s.dt = dt;
    const double v0 = 0.05;
    GrainState g;
    g.position = {Vector3d(4.0, 5.0, 5.0), Vector3d(5.2, 5.0, 5.0)};
    g.velocity = {Vector3d(v0, 0, 0), Vector3d(-v0, 0, 0)};
    g.radius = {0.5, 0.5};
    Simulation sim(s, g);
    sim.step(static_cast<std::int64_t>(std::ceil(15.0 / dt)));  // approach (2 time units), contact (< 3), leave
    const auto v = sim.velocities();
    REQUIRE(PeriodicBox{s.L}.minimum_image(sim.positions()[1] - sim.positions()[0]).x() > 1.0);
    return (v[1].x() - v[0].x()) / (2.0 * v0);
}

// Brute-force O(N^2) forces and torques from the public kernels and a fresh contact history.
void brute_force(const Simulation& sim, std::vector<Vector3d>& f, std::vector<Vector3d>& tq) {
    const Scene& s = sim.scene();
    const ContactLaw law{HookeanNormal{s.k, s.zeta}, CundallStrack{s.k_t, s.mu_e}};
    const PeriodicBox box{s.L};
    const auto x = sim.positions();
    const auto v = sim.velocities();
    const auto w = sim.angular_velocities();
    const auto r = sim.radii();
    const std::size_t n = x.size(), ng = sim.grains();
    f.assign(n, Vector3d::Zero());
    tq.assign(n, Vector3d::Zero());
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (i >= ng && j >= ng) continue;
            const Vector3d d = box.minimum_image(x[i] - x[j]);
            if (d.norm() >= r[i] + r[j]) continue;
            const PairResult p = law(make_geometry(d, v[i] - v[j], w[i], w[j], r[i], r[j]), Vector3d::Zero(), s.dt);
            f[i] += p.force;
            f[j] -= p.force;
            tq[i] += r[i] * p.arm_cross;
            tq[j] += r[j] * p.arm_cross;
        }
}

// A small settled packing, prepared once and handed out as fresh copies through a checkpoint.
// P = 0.01 (not 1e-3) so that compression and shear take ~sqrt(10) fewer steps at the same inertial number.
Scene small_scene() {
    Scene s;
    s.L = 4.0;
    s.H = 4.0;
    s.P = 0.01;
    s.seed = 42;
    s.settle_time = 20.0;
    s.settle_kinetic_energy = 1e-3;
    return s;
}

Simulation prepared() {
    static const std::string packing = [] {
        Simulation s(small_scene());
        REQUIRE(gouge::experiments::prepare(s).settled);
        std::ostringstream out(std::ios::binary);
        s.save(out);
        return out.str();
    }();
    std::istringstream in(packing, std::ios::binary);
    return Simulation::load(in);
}

GrainState grains_of(const Simulation& sim, std::uint64_t seed, double vel) {
    GrainState g;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-vel, vel);
    for (std::size_t p = 0; p < sim.grains(); ++p) {
        g.position.push_back(sim.positions()[p]);
        g.radius.push_back(sim.radii()[p]);
        g.velocity.emplace_back(u(rng), u(rng), u(rng));
        g.angular_velocity.emplace_back(u(rng), u(rng), u(rng));
    }
    return g;
}

}  // namespace

TEST_CASE("head-on collision: restitution equals the clamped damped-oscillator value", "[simulation]") {
    // Paper parameters: m_eff = 1/2, gamma = 1, omega = 1, k - zeta*gamma = 0 -> e = exp(-pi/2).
    CHECK(clamped_restitution(1.0, 1.0, 0.5) == Approx(std::exp(-std::acos(-1.0) / 2.0)).epsilon(1e-12));
    for (double zeta : {1.0, 0.3}) {
        const double e_exact = clamped_restitution(1.0, zeta, 0.5);
        const double e_unclamped = std::exp(-(zeta / 1.0) * std::acos(-1.0) / std::sqrt(2.0 - zeta * zeta));
        const double e1 = collide(zeta, 0.002);
        const double e2 = collide(zeta, 0.001);
        INFO("zeta " << zeta << " exact " << e_exact << " e(dt=0.002) " << e1 << " e(dt=0.001) " << e2);
        CHECK(e2 == Approx(e_exact).epsilon(1e-3));
        CHECK(std::abs(e2 - e_exact) < std::abs(e1 - e_exact) + 1e-9);      // converges with dt
        CHECK(std::abs(e2 - e_unclamped) > 20.0 * std::abs(e2 - e_exact));  // the clamp matters
    }
}

TEST_CASE("pair forces across each periodic face and corner equal the in-box forces", "[simulation]") {
    const Scene s = open_scene();
    auto forces = [&](const Vector3d& a, const Vector3d& b) {
        GrainState g;
        g.position = {a, b};
        g.radius = {0.5, 0.35};
        g.velocity = {Vector3d(0.01, -0.02, 0.003), Vector3d::Zero()};
        g.angular_velocity = {Vector3d(0.0, 0.02, -0.01), Vector3d(0.01, 0.0, 0.0)};
        Simulation sim(s, g);
        return std::pair{Vector3d(sim.forces()[0]), Vector3d(sim.torques()[1])};
    };
    for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy) {
            if (sx == 0 && sy == 0) continue;
            // Grain 0 near the face/corner (sx, sy); grain 1 displaced outward by (0.6, 0.4) per crossed axis,
            // i.e. stored wrapped on the opposite side. |r_01| = 0.748 < 0.85.
            const Vector3d a(sx == 0 ? 5.0 : (sx > 0 ? 9.9 : 0.1), sy == 0 ? 5.0 : (sy > 0 ? 9.9 : 0.1), 5.0);
            const Vector3d sep(sx == 0 ? 0.6 : 0.6 * sx, sy == 0 ? 0.4 : 0.4 * sy, 0.2);
            const auto [f, t] = forces(a, a + sep);                                        // crosses the boundary
            const auto [f_in, t_in] = forces(Vector3d(5, 5, 5), Vector3d(5, 5, 5) + sep);  // same pair inside
            INFO("face/corner " << sx << "," << sy);
            REQUIRE(f_in.norm() > 1e-2);
            CHECK((f - f_in).norm() < 1e-14);
            CHECK((t - t_in).norm() < 1e-14);
            CHECK(f_in.dot(sep) < 0.0);  // repulsive: grain 0 pushed away from grain 1
        }
}

TEST_CASE("momentum is conserved in a periodic box without walls", "[simulation]") {
    Scene s = open_scene();
    s.L = 5.0;
    s.n_grains = 120;
    s.insert_packing_fraction = 0.35;
    Simulation loose(s);
    Simulation sim(s, grains_of(loose, 3, 0.05));
    auto momentum = [&] {
        Vector3d p = Vector3d::Zero();
        for (std::size_t i = 0; i < sim.grains(); ++i) p += s.m * sim.velocities()[i];
        return p;
    };
    const Vector3d p0 = momentum();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.grains(); ++i) scale += s.m * sim.velocities()[i].norm();
    sim.step(1000);
    REQUIRE(sim.contacts().size() > 0);
    CHECK((momentum() - p0).norm() < 1e-13 * scale);
    CHECK(sim.kinetic_energy() < 0.5 * s.m * 0.05 * 0.05 * 3 * 120);  // collisions dissipate
}

TEST_CASE("neighbour-list forces equal brute-force O(N^2) forces with storage order shuffled", "[simulation]") {
    const Simulation base = prepared();
    const Scene s = base.scene();
    const GrainState g = grains_of(base, 11, 0.01);
    Simulation a(s, g);
    std::vector<Vector3d> f, tq;
    brute_force(a, f, tq);
    double fmax = 0.0;
    for (const auto& q : f) fmax = std::max(fmax, q.norm());
    REQUIRE(fmax > 1e-4);
    for (std::size_t p = 0; p < f.size(); ++p) {
        CHECK((a.forces()[p] - f[p]).norm() < 1e-12 * fmax);
        CHECK((a.torques()[p] - tq[p]).norm() < 1e-12 * fmax);
    }
    // Shuffled storage order.
    std::vector<std::size_t> perm(g.position.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), std::mt19937_64(5));
    GrainState h;
    for (std::size_t q : perm) {
        h.position.push_back(g.position[q]);
        h.velocity.push_back(g.velocity[q]);
        h.angular_velocity.push_back(g.angular_velocity[q]);
        h.radius.push_back(g.radius[q]);
    }
    Simulation b(s, h);
    for (std::size_t p = 0; p < perm.size(); ++p) {
        CHECK((b.forces()[p] - a.forces()[perm[p]]).norm() < 1e-12 * fmax);
        CHECK((b.torques()[p] - a.torques()[perm[p]]).norm() < 1e-12 * fmax);
    }
}

TEST_CASE("contact history survives neighbour-list rebuilds", "[simulation]") {
    Simulation sim = prepared();
    sim.set_wall_velocity(0.06);
    sim.step(200);
    const auto before = sim.contacts();
    std::size_t loaded = 0;
    for (const auto& c : before) loaded += c.touching && c.delta.norm() > 0 ? 1 : 0;
    REQUIRE(loaded > 10);
    sim.rebuild_neighbours();
    const auto after = sim.contacts();
    for (const auto& c : before) {
        if (!c.touching) continue;
        const auto it = std::find_if(after.begin(), after.end(),
                                     [&](const ContactRecord& r) { return r.i == c.i && r.j == c.j; });
        REQUIRE(it != after.end());
        CHECK(it->delta == c.delta);
    }
    // Rebuilding changes nothing physical: the trajectory with an extra rebuild is bit-identical.
    Simulation ref = prepared();
    ref.set_wall_velocity(0.06);
    ref.step(400);
    sim.step(200);
    for (std::size_t p = 0; p < sim.grains(); ++p) REQUIRE(sim.positions()[p] == ref.positions()[p]);
    CHECK(sim.top_wall_z() == ref.top_wall_z());
}

TEST_CASE("checkpoint: a loaded simulation continues bit-identically", "[simulation]") {
    const Scene s = small_scene();
    Simulation a = prepared();
    a.set_wall_velocity(0.06);
    a.step(150);
    std::stringstream buf(std::ios::in | std::ios::out | std::ios::binary);
    a.save(buf);
    Simulation b = Simulation::load(buf);
    CHECK(b.steps() == a.steps());
    CHECK(b.slip() == a.slip());
    a.step(300);
    b.step(300);
    for (std::size_t p = 0; p < a.positions().size(); ++p) {
        REQUIRE(a.positions()[p] == b.positions()[p]);
        REQUIRE(a.velocities()[p] == b.velocities()[p]);
        REQUIRE(a.angular_velocities()[p] == b.angular_velocities()[p]);
    }
    CHECK(a.top_wall_z() == b.top_wall_z());
    CHECK(a.wall_force_x() == b.wall_force_x());
    CHECK(a.neighbour_rebuilds() == b.neighbour_rebuilds());
    CHECK(b.scene().seed == s.seed);
    std::stringstream junk("not a checkpoint");
    CHECK_THROWS_AS(Simulation::load(junk), CheckpointError);
}

TEST_CASE("the sliding rule reaches the engine and its checkpoints", "[simulation]") {
    const Simulation base = prepared();
    auto sheared = [&](SlidingRule rule) {
        Scene s = small_scene();
        s.sliding_rule = rule;
        Simulation sim(s, grains_of(base, 7, 1e-3));
        sim.set_wall_velocity(0.06);
        sim.step(200);
        return sim;
    };
    Simulation paper = sheared(SlidingRule::paper);
    Simulation lammps = sheared(SlidingRule::linear_history);
    CHECK(lammps.scene().sliding_rule == SlidingRule::linear_history);
    bool differ = false;
    for (std::size_t p = 0; p < paper.positions().size(); ++p)
        differ = differ || paper.positions()[p] != lammps.positions()[p];
    CHECK(differ);
    // a checkpoint keeps the rule: the loaded run continues as the original
    std::stringstream buf(std::ios::in | std::ios::out | std::ios::binary);
    lammps.save(buf);
    Simulation back = Simulation::load(buf);
    CHECK(back.scene().sliding_rule == SlidingRule::linear_history);
    lammps.step(100);
    back.step(100);
    for (std::size_t p = 0; p < lammps.positions().size(); ++p) REQUIRE(lammps.positions()[p] == back.positions()[p]);
    CHECK(name(SlidingRule::linear_history) == "linear_history");
    CHECK(sliding_rule_named("paper") == SlidingRule::paper);
    CHECK_FALSE(sliding_rule_named("lammps").has_value());
}

TEST_CASE("the top wall balances P in a static packing", "[simulation]") {
    Simulation sim = prepared();
    const Scene& s = sim.scene();
    REQUIRE(sim.phase() == Phase::Shearing);
    sim.set_wall_velocity(0.0);
    const double PL2 = s.P * s.L * s.L;
    const double vz0 = sim.wall_velocity_z(), z0 = sim.top_wall_z();
    double f_prev = sim.wall_force_z(), trapezoid = 0.0, fz = 0.0;
    const std::int64_t n = sim.run(2000, [&](const Simulation& q) {
        trapezoid += 0.5 * (f_prev + q.wall_force_z()) - PL2;
        f_prev = q.wall_force_z();
        fz += q.wall_force_z();
    });
    // Exact: the wall's velocity-Verlet momentum balance M dV = dt * sum of trapezoidal (F_z - P L^2).
    CHECK(s.wall_mass * (sim.wall_velocity_z() - vz0) == Approx(s.dt * trapezoid).margin(1e-12 * PL2 * n * s.dt));
    // Physical: the settled packing carries P (the residual is a slow, small wall oscillation of this
    // 110-grain packing), the wall stays put and the grains are nearly at rest.
    CHECK(fz / static_cast<double>(n) / (s.L * s.L) == Approx(s.P).epsilon(0.03));
    CHECK(std::abs(sim.wall_velocity_z()) < 1e-3);
    CHECK(std::abs(sim.top_wall_z() - z0) < 0.02);
    CHECK(sim.kinetic_energy() / static_cast<double>(sim.grains()) < 1e-3 * s.P);
    CHECK(sim.thickness() == Approx(s.H).epsilon(0.1));  // target H reached with packing ~0.6
    CHECK(sim.contacts_per_particle() > 3.0);
}

TEST_CASE("a short sheared run gives a plausible friction coefficient", "[simulation]") {
    Simulation sim = prepared();
    const double V = 0.06;  // inertial number I = (V/H) d sqrt(m/P) ~ 0.15
    sim.set_wall_velocity(V);
    sim.step(1000);  // shear strain ~0.75: past the start-up peak
    double mu = 0.0;
    const std::int64_t n = sim.run(3000, [&](const Simulation& s) { mu += s.mu(); });
    mu /= static_cast<double>(n);
    INFO("mean mu " << mu << " slip " << sim.slip() << " H " << sim.thickness());
    CHECK(mu > 0.2);
    CHECK(mu < 0.6);
    CHECK(sim.slip() == Approx(V * 4000 * sim.scene().dt).epsilon(1e-9));
    CHECK(sim.thickness() > 4.0);  // dilatancy: the sheared layer is thicker than the settled one
}

namespace {
// The 3000-grain loose state of the thread tests: large enough for the engine to split the work (1024
// particles, 4096 listed pairs; at most one thread per 256 grains).
struct ThreadScene {
    Scene s;
    GrainState g;
    ThreadScene() {
        s.L = 8.0;
        s.n_grains = 3000;
        s.skin = 0.3;  // a longer list: keeps the pair count above 4096 in this loose packing
        Simulation loose(s);
        g = grains_of(loose, 9, 0.05);
    }
};

// Every per-particle array, bit for bit.
void require_same_state(const Simulation& a, const Simulation& b) {
    REQUIRE(a.steps() == b.steps());
    auto same = [](auto x, auto y) {
        REQUIRE(x.size() == y.size());
        for (std::size_t p = 0; p < x.size(); ++p) REQUIRE(x[p] == y[p]);
    };
    same(a.positions(), b.positions());
    same(a.velocities(), b.velocities());
    same(a.angular_velocities(), b.angular_velocities());
    same(a.forces(), b.forces());
    same(a.torques(), b.torques());
    REQUIRE(a.wall_force_x() == b.wall_force_x());
    REQUIRE(a.top_wall_z() == b.top_wall_z());
}

// Runs f with `threads` OpenMP threads, restoring the previous count.
template <class F>
auto with_threads(int threads, F&& f) {
    const int old = omp_get_max_threads();
    omp_set_num_threads(threads);
    auto r = f();
    omp_set_num_threads(old);
    return r;
}
}  // namespace

TEST_CASE("trajectories do not depend on the number of OpenMP threads", "[simulation]") {
    const ThreadScene ts;
    auto run_with = [&](int threads, std::int64_t chunk) {
        return with_threads(threads, [&] {
            Simulation sim(ts.s, ts.g);
            sim.set_wall_velocity(0.1);
            const std::int64_t r0 = sim.neighbour_rebuilds();
            for (int k = 0; k < 40; k += static_cast<int>(chunk)) sim.step(chunk);
            REQUIRE(sim.contacts().size() >= 4096);
            REQUIRE(sim.neighbour_rebuilds() > r0);  // the team leaves and re-enters its region for a rebuild
            return sim;
        });
    };
    const Simulation one = run_with(1, 40);
    SECTION("2 and 3 threads, in one call or step by step") {
        require_same_state(one, run_with(2, 40));
        require_same_state(one, run_with(3, 40));
        require_same_state(one, run_with(2, 1));
    }
    SECTION("switching the thread count mid-run") {
        Simulation sim(ts.s, ts.g);
        sim.set_wall_velocity(0.1);
        for (int threads : {2, 1, 3, 2})
            with_threads(threads, [&] {
                sim.step(10);
                return 0;
            });
        require_same_state(one, sim);
    }
    SECTION("long enough for the engine to move the block boundaries (by measured times)") {
        auto long_run = [&](int threads) {
            return with_threads(threads, [&] {
                Simulation sim(ts.s, ts.g);
                sim.set_wall_velocity(0.1);
                for (int k = 0; k < 6; ++k) sim.step(50);  // rebalancing every 100 steps, at the ends of calls
                return sim;
            });
        };
        require_same_state(long_run(1), long_run(2));
        auto observed_run = [&](int threads) {  // the blocks move inside run()'s region, at its observer
            return with_threads(threads, [&] {
                Simulation sim(ts.s, ts.g);
                sim.set_wall_velocity(0.1);
                sim.run(
                    300, [](const Simulation&) {}, 10);
                return sim;
            });
        };
        require_same_state(long_run(1), observed_run(2));
        require_same_state(long_run(1), observed_run(3));
    }
    SECTION("grains stored in random order: bottom-wall partners and handed-over pairs in every block") {
        // The engine stores grains roughly sorted by height, so the bottom wall's partners are in the first
        // block and it owns the bottom wall; shuffled, they are in every block and the bottom wall stays with
        // the last one, every chunk hands pairs over, and the forces on the walls must still come out the same.
        GrainState g = ts.g;
        std::vector<std::size_t> order(g.position.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
        for (std::size_t p = 0; p < order.size(); ++p) {
            g.position[p] = ts.g.position[order[p]];
            g.velocity[p] = ts.g.velocity[order[p]];
            g.angular_velocity[p] = ts.g.angular_velocity[order[p]];
            g.radius[p] = ts.g.radius[order[p]];
        }
        auto shuffled = [&](int threads) {
            return with_threads(threads, [&] {
                Simulation sim(ts.s, g);
                sim.set_wall_velocity(0.1);
                sim.step(40);
                return sim;
            });
        };
        const Simulation ref = shuffled(1);
        require_same_state(ref, shuffled(2));
        require_same_state(ref, shuffled(3));
    }
    SECTION("a rebuild that the first blocks' grains call for, after the later threads did their rows") {
        // The lowest quarter (or half) of the layer slides sideways under the rest of it, which is at rest, as is
        // the top wall: the first blocks' grains pass skin/2 first, while the last block's rows are still valid,
        // so the team stops after the later threads' rows and the step is finished on one thread with the new list
        // (on 3 threads after two threads' rows, or with the half after one thread's). Checked by hand (a print
        // in finish_step_alone) to take that path at steps 15, 30, 45 and 60 in each case.
        const std::size_t moving = GENERATE(4, 2);
        GrainState g = ts.g;
        for (std::size_t p = 0; p < g.position.size() / moving; ++p) g.velocity[p] += Vector3d(0.15, 0.0, 0.0);
        auto sliding = [&](int threads) {
            return with_threads(threads, [&] {
                Simulation sim(ts.s, g);
                sim.set_wall_velocity(0.0);
                const std::int64_t r0 = sim.neighbour_rebuilds();
                std::vector<std::int64_t> seen;
                sim.run(
                    60, [&](const Simulation& s) { seen.push_back(s.steps() + 1000 * s.neighbour_rebuilds()); }, 5);
                REQUIRE(sim.neighbour_rebuilds() - r0 >= 2);
                REQUIRE(seen.size() == 12);  // after steps 5, 10, ..., 55 (15, 30, 45: finished alone) and 60
                return std::pair{std::move(sim), seen};
            });
        };
        const auto ref = sliding(1);
        for (const int threads : {2, 3}) {
            const auto other = sliding(threads);
            require_same_state(ref.first, other.first);
            REQUIRE(ref.second == other.second);  // the observer saw the same steps and rebuilds
        }
    }
    SECTION("an observer called by the team sees the states of one thread stepping") {
        auto trace = [](const Simulation& s) {  // what an observer reads
            double sum = 0.0;
            for (const auto& p : s.positions()) sum += p.x() + 2.0 * p.y() + 3.0 * p.z();
            for (const auto& f : s.forces()) sum += f.x() - f.z();
            return std::vector<double>{static_cast<double>(s.steps()), s.wall_force_x(), s.top_wall_z(), sum};
        };
        std::vector<std::vector<double>> expected;  // one thread, stepping 3 at a time
        {
            Simulation sim(ts.s, ts.g);
            sim.set_wall_velocity(0.1);
            for (int k = 0; k < 40; k += 3) {
                sim.step(std::min(3, 40 - k));
                expected.push_back(trace(sim));
            }
        }
        for (const int threads : {1, 2, 3}) {
            with_threads(threads, [&] {
                Simulation sim(ts.s, ts.g);
                sim.set_wall_velocity(0.1);
                std::vector<std::vector<double>> seen;
                CHECK(sim.run(
                          40, [&](const Simulation& s) { seen.push_back(trace(s)); }, 3) == 40);
                INFO("threads " << threads);
                CHECK(seen == expected);
                require_same_state(one, sim);
                return 0;
            });
        }
    }
    SECTION("run_probed records every step's wall state as one thread stepping by one reads it") {
        auto read = [](const Simulation& s) {
            return std::vector<double>{static_cast<double>(s.steps()),
                                       s.time(),
                                       s.slip(),
                                       s.wall_velocity(),
                                       s.wall_force_x(),
                                       s.wall_force_z(),
                                       s.thickness(),
                                       s.mu()};
        };
        auto as_vector = [](const WallProbe& p) {
            return std::vector<double>{static_cast<double>(p.step),
                                       p.time,
                                       p.slip,
                                       p.wall_velocity,
                                       p.wall_force_x,
                                       p.wall_force_z,
                                       p.thickness,
                                       p.mu};
        };
        std::vector<std::vector<double>> expected;  // one thread, one step at a time
        {
            Simulation sim(ts.s, ts.g);
            sim.set_wall_velocity(0.1);
            for (int k = 0; k < 40; ++k) {
                sim.step(1);
                expected.push_back(read(sim));
            }
        }
        for (const int threads : {1, 2, 3}) {
            with_threads(threads, [&] {
                Simulation sim(ts.s, ts.g);
                sim.set_wall_velocity(0.1);
                std::vector<std::vector<double>> seen;
                std::vector<std::size_t> sizes;
                CHECK(sim.run_probed(
                          40,
                          [&](const Simulation& s) {
                              sizes.push_back(s.probes().size());
                              for (const WallProbe& p : s.probes()) seen.push_back(as_vector(p));
                              CHECK(s.probes().back().step == s.steps());  // the newest is the state the observer sees
                          },
                          7) == 40);
                INFO("threads " << threads);
                CHECK(seen == expected);
                CHECK(sizes == std::vector<std::size_t>{7, 7, 7, 7, 7, 5});
                CHECK(sim.probes().empty());
                require_same_state(one, sim);  // the trajectory of run()
                return 0;
            });
        }
    }
    SECTION("an observer that stops the run or throws, on 2 threads") {
        with_threads(2, [&] {
            Simulation stopped(ts.s, ts.g), thrown(ts.s, ts.g);
            stopped.set_wall_velocity(0.1);
            thrown.set_wall_velocity(0.1);
            const std::int64_t s0 = stopped.steps();
            int calls = 0;
            CHECK(stopped.run(
                      40, [&](const Simulation&) { return ++calls < 4; }, 5) == 20);
            CHECK(calls == 4);
            CHECK(stopped.steps() == s0 + 20);
            calls = 0;
            auto throws = [&](const Simulation&) {
                if (++calls == 3) throw std::runtime_error("observer failed");
            };
            CHECK_THROWS_WITH(thrown.run(40, throws, 4), "observer failed");
            CHECK(thrown.steps() == s0 + 12);  // stopped after the step it was called for
            Simulation nested(ts.s, ts.g);
            CHECK_THROWS_AS(nested.run(
                                10, [&](const Simulation&) { nested.step(1); }, 5),
                            std::logic_error);
            CHECK(nested.steps() == s0 + 5);
            stopped.step(20);
            thrown.step(28);
            require_same_state(one, stopped);
            require_same_state(one, thrown);
            return 0;
        });
    }
    SECTION("checkpoint and resume on 2 threads") {
        const Simulation resumed = with_threads(2, [&] {
            Simulation sim(ts.s, ts.g);
            sim.set_wall_velocity(0.1);
            sim.step(17);
            std::stringstream chk(std::ios::in | std::ios::out | std::ios::binary);
            sim.save(chk);
            Simulation back = Simulation::load(chk);
            back.step(23);
            return back;
        });
        require_same_state(one, resumed);
    }
}

TEST_CASE("trajectories do not depend on the Verlet skin (on when the list is rebuilt)", "[simulation]") {
    // The packed pairs (the touching ones, rows descending, j ascending) and their springs are the same whatever
    // else the list holds, so a longer skin (fewer rebuilds) or a rebuild forced at any step changes no bit.
    const ThreadScene ts;
    auto run_with = [&](double skin, bool forced) {
        Scene s = ts.s;
        s.skin = skin;
        Simulation sim(s, ts.g);
        sim.set_wall_velocity(0.1);
        for (int k = 0; k < 60; k += 5) {
            sim.step(5);
            if (forced && k % 15 == 0) sim.rebuild_neighbours();
        }
        return sim;
    };
    const Simulation a = run_with(0.3, false), b = run_with(0.1, false), c = run_with(0.6, true);
    REQUIRE(b.neighbour_rebuilds() > a.neighbour_rebuilds());
    REQUIRE(c.neighbour_rebuilds() >= 4);
    require_same_state(a, b);
    require_same_state(a, c);
    const auto ca = a.contacts(), cb = b.contacts();
    auto touching = [](const std::vector<ContactRecord>& v) {
        std::vector<ContactRecord> t;
        for (const auto& r : v)
            if (r.touching) t.push_back(r);
        return t;
    };
    const auto ta = touching(ca), tb = touching(cb);
    REQUIRE(ta.size() == tb.size());
    for (std::size_t q = 0; q < ta.size(); ++q) {
        REQUIRE(ta[q].i == tb[q].i);
        REQUIRE(ta[q].j == tb[q].j);
        REQUIRE(ta[q].delta == tb[q].delta);
    }
}

TEST_CASE("a blow-up on several threads names the same step and overlap as on one", "[simulation]") {
    const ThreadScene ts;
    auto failure = [&](int threads) {
        return with_threads(threads, [&] {
            Simulation sim(ts.s, ts.g);
            sim.step(15);                 // an ordinary start
            sim.set_wall_velocity(20.0);  // then the top wall rams the grains (d/2 per step sideways)
            try {
                sim.step(200);
            } catch (const PhysicsFailure& e) {
                return std::string(e.what()) + " | steps() = " + std::to_string(sim.steps());
            }
            return std::string("no PhysicsFailure");
        });
    };
    const std::string one = failure(1);
    INFO(one);
    CHECK_THAT(one, Catch::Contains("exceeds max_overlap"));
    CHECK(failure(2) == one);
    CHECK(failure(3) == one);
}

TEST_CASE("invalid parameters throw InvalidParameter naming the field and range", "[scene]") {
    auto message = [](auto mutate) {
        Scene s;
        mutate(s);
        try {
            validate(s);
        } catch (const InvalidParameter& e) {
            return std::string(e.what());
        }
        return std::string("no throw");
    };
    CHECK_THAT(message([](Scene& s) { s.dt = 0.0; }), Catch::Contains("Scene.dt = 0") && Catch::Contains("0 < dt"));
    CHECK_THAT(message([](Scene& s) { s.L = 2.5; }), Catch::Contains("Scene.L = 2.5") && Catch::Contains("L >= 3"));
    CHECK_THAT(message([](Scene& s) { s.mu_e = -0.1; }), Catch::Contains("mu_e"));
    CHECK_THAT(message([](Scene& s) { s.P = 0.0; }), Catch::Contains("Scene.P = 0"));
    CHECK_THAT(message([](Scene& s) { s.skin = 5.0; }), Catch::Contains("skin"));
    CHECK_THAT(message([](Scene& s) { s.k = std::nan(""); }), Catch::Contains("Scene.k"));
    CHECK_THAT(message([](Scene& s) { s.sliding_rule = static_cast<SlidingRule>(7); }),
               Catch::Contains("Scene.sliding_rule = 7") && Catch::Contains("paper (0) or linear_history (1)"));
    CHECK(message([](Scene&) {}) == "no throw");
    Scene bad;
    bad.dt = -1.0;
    CHECK_THROWS_AS(Simulation(bad), InvalidParameter);
    CHECK_THROWS_AS(validate(bad), std::invalid_argument);
    CHECK(grain_count(Scene{}) == 2048);
}

TEST_CASE("a blow-up throws PhysicsFailure naming the step and the cause", "[simulation]") {
    Scene s = open_scene();
    s.dt = 0.2;
    s.k = 1.0;
    GrainState g;
    g.position = {Vector3d(4.0, 5.0, 5.0), Vector3d(5.1, 5.0, 5.0)};
    g.velocity = {Vector3d(2.0, 0, 0), Vector3d(-2.0, 0, 0)};  // far too fast for k/m: deep overlap
    g.radius = {0.5, 0.5};
    Simulation sim(s, g);
    try {
        sim.step(10);
        FAIL("no PhysicsFailure");
    } catch (const PhysicsFailure& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("step ") && Catch::Contains("time step"));
    }
}

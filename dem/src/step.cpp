// SPDX-License-Identifier: MIT
// The time-stepping pipeline of a Simulation: the pair loop of a thread's rows, the team's steps without a barrier
// per step, the rebuilds and blow-up checks, on one thread or a team of OpenMP threads. See engine.hpp.
#include "engine.hpp"

#include <gouge/dem/errors.hpp>

#include "integrator.hpp"
#include "parallel/team.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gouge::dem {

using detail::index_t;
using Eigen::Vector3d;

Simulation::Impl::Impl(const Scene& s) : scene(s) {
    validate(scene);
    box.L = scene.L;
    law.normal = HookeanNormal{scene.k, scene.zeta};
    law.tangential = CundallStrack{scene.k_t, scene.mu_e, scene.sliding_rule};
}

void Simulation::Impl::rebuild() {
    list.rebuild(parts, box, scene.skin, step_count, store);
    walls.mark_rebuild();
}

detail::PairArrays Simulation::Impl::pair_arrays() noexcept {
    return {parts.x.data(),        parts.v.data(), parts.w.data(),          parts.rad.data(),
            list.row_start.data(), list.pj.data(), store.row_offset.data(), store.delta.data(),
            store.touching.data(), parts.f.data(), parts.tq.data(),         store.packed()};
}

double Simulation::Impl::pair_rows(std::size_t tid, std::size_t T, std::uint32_t phase) noexcept {
    const detail::PairParams pp(law, box, scene.dt);
    const detail::PairArrays pa = pair_arrays();
    detail::PairArrays pm = pa;  // for the chunks with foreign partners: positions and velocities from the mirror
    if (T > 1) pm.x = team.xm.data(), pm.v = team.vm.data(), pm.w = team.wm.data();
    const detail::Plan& pl = team.plans[tid];
    detail::PairBuffer& buf = team.buffers[tid];
    detail::DeferredPairs& out = team.deferred[tid];
    std::atomic<std::uint32_t>& done = team.slots[tid].pairs_done;
    {
        double* __restrict fo = parts.f[0].data();
        double* __restrict to = parts.tq[0].data();
        // the empty rows of another block that this thread owns (the bottom wall's, for the first thread)
        for (std::size_t q = 3 * std::size_t{pl.own.own_lo}; q < 3 * std::size_t{pl.own.own_hi}; ++q) fo[q] = to[q] = 0.0;
    }
    // The foreign partners' mirrored positions and velocities were just written by their owners: their cache
    // lines come from another core. Ask for all of them at once, so that the misses overlap.
    for (const index_t j : pl.partners) {
        __builtin_prefetch(team.xm[j].data());
        __builtin_prefetch(team.vm[j].data());
        __builtin_prefetch(team.wm[j].data());
    }
    // The later threads read this list of the last step (they applied it before their drift, which this
    // thread's rows waited for): ask for its lines back for writing, about as many as it will take again.
    if (tid + 1 < T) detail::prefetch_for_write(out.begin(), out.end());
    out.clear();
    if (tid + 1 < T && pl.publish_after == detail::Plan::none) detail::publish(done, phase);
    std::size_t fetched = 0;  // earlier threads whose published lists are prefetched
    double h_max = 0.0;
    for (std::size_t i1 = team.split[tid + 1]; i1 > team.split[tid];) {
        const std::size_t i0 = (i1 - 1) / detail::chunk_rows * detail::chunk_rows;
        h_max = std::max(h_max, team.chunk_foreign[i0 / detail::chunk_rows]
                                    ? detail::pair_chunk<true>(pp, pm, i0, i1, buf, pl.own, out)
                                    : detail::pair_chunk<false>(pp, pa, i0, i1, buf, pl.own, out));
        if (i0 == pl.publish_after) detail::publish(done, phase);
        for (; fetched < tid && team.slots[fetched].pairs_done.load(std::memory_order_acquire) == phase; ++fetched) {
            const char* e = reinterpret_cast<const char*>(team.deferred[fetched].end());
            for (const char* c = reinterpret_cast<const char*>(team.deferred[fetched].begin()); c < e; c += 64)
                __builtin_prefetch(c);
        }
        i1 = i0;
    }
    return h_max;
}

bool Simulation::Impl::finish_rows(std::size_t tid, bool kick) noexcept {
    const double h = 0.5 * scene.dt;
    const detail::Plan& pl = team.plans[tid];
    return detail::finish_direct(pl.g0, pl.g1, pl.w0, pl.w1, kick, h * (1.0 / scene.m), parts.rad.data(),
                                 parts.h_inv_I.data(), parts.rad3.data(), parts.h_inv_I3.data(), parts.f.data(),
                                 parts.tq.data(), parts.v.data(), parts.w.data());
}

void Simulation::Impl::check_forces(std::size_t T, std::uint32_t q) const {
    double h_max = 0.0;
    bool finite = true;
    for (std::size_t u = 0; u < T; ++u) {
        h_max = std::max(h_max, team.slots[u].h_max[q]);
        finite = finite && team.slots[u].finite[q];
    }
    if (!finite || !std::isfinite(h_max))
        throw PhysicsFailure("step " + std::to_string(step_count) + ": non-finite force; likely cause: time step dt = " +
                             std::to_string(scene.dt) + " too large for k/m, or pressure P too high");
    if (h_max > scene.max_overlap) {
        std::ostringstream os;
        os << "step " << step_count << ": overlap h = " << h_max << " d exceeds max_overlap = " << scene.max_overlap
           << " d; likely cause: time step dt = " << scene.dt << " too large for k/m, or pressure P = " << scene.P
           << " / wall velocity V = " << walls.V_x << " too high for k = " << scene.k;
        throw PhysicsFailure(os.str());
    }
}

bool Simulation::Impl::forces_ok(std::size_t T, std::uint32_t q) const noexcept {
    for (std::size_t u = 0; u < T; ++u)
        if (!team.slots[u].finite[q] || !(team.slots[u].h_max[q] <= scene.max_overlap)) return false;
    return true;
}

void Simulation::Impl::end_step_walls(StepHook on_step) noexcept {
    walls.sum_forces(parts);
    walls.kick(scene, phase, 0.5 * scene.dt);
    walls.set_top_velocity(parts);
    on_step();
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

Simulation::Impl::TeamResult Simulation::Impl::team_steps(std::size_t tid, std::size_t T, std::int64_t steps,
                                                          bool forces_first, StepHook on_step, Sampler* sampler,
                                                          std::int64_t base) noexcept {
    using clock = std::chrono::steady_clock;
    const double dt = scene.dt, h = 0.5 * dt, inv_m = 1.0 / scene.m;
    const bool last = tid + 1 == T;
    detail::TeamSlot& me = team.slots[tid];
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
    auto stop_for = [](detail::Verdict say) {
        return say == detail::Verdict::Failure ? TeamExit::Failure : TeamExit::Rebuild;
    };
    std::uint32_t phases = 0;  // force phases in this region (the same count on every thread)
    bool drifted = false;      // this block's grains are kicked and moved for the coming step
    double m2_drifted = 0.0;   // and their largest squared displacement since the last rebuild
    for (std::int64_t k = 0;;) {
        const std::uint32_t q = phases & 1, next = phases + 1, qn = next & 1;
        const bool counted = forces_first;  // advance() counted this step (after its rebuild)
        double m2 = 0.0;                    // forces_first: nothing moved since the rebuild
        if (!forces_first) {
            if (k == steps) {
                count_busy();
                return {k, TeamExit::Done, q};
            }
            // the grains' kick and drift: done by the last step's fused end-of-step pass, if there was one
            m2 = drifted ? m2_drifted
                         : detail::kick_drift(team.plans[tid].g0, team.plans[tid].g1, h * inv_m, dt, box, parts.rad.data(),
                                              parts.h_inv_I.data(), parts.v.data(), parts.w.data(), parts.f.data(),
                                              parts.tq.data(), parts.h_inv_I3.data(), parts.x.data(), list.x_build.data());
            drifted = false;
            if (last) {
                walls.kick(scene, phase, h);
                walls.top_X += dt * walls.V_x;
                walls.top_Z += dt * walls.top_Vz;
                walls.place_top(parts, box);
                m2 = std::max(m2, walls.displacement2());
            }
        }
        if (T > 1) team.copy_mirror(tid, parts);  // before the drift is announced (the earlier threads then read it)
        me.m2[qn] = m2;
        // Rebuild when anything that this step's rows reach moved more than skin/2 (two particles then
        // approach by at most one skin). A NaN also fails the test and the rebuild reports it.
        if (T == 1) {
            if (!(m2 <= list.rebuild_limit2)) return {k, TeamExit::Rebuild, q, 1, 0};
        } else {
            me.cpu.store(detail::current_cpu(), std::memory_order_relaxed);
            if (tid > 0) detail::publish(me.drifted, next);
            double m2_rows = m2;
            for (std::size_t u = tid + 1; u < T; ++u) {
                waited += detail::wait_for(team.slots[u].drifted, next, &team.slots[u].cpu);
                m2_rows = std::max(m2_rows, team.slots[u].m2[qn]);
            }
            if (tid == 0) {
                const detail::Verdict say = !forces_ok(T, q) ? detail::Verdict::Failure  // the last step's forces
                                            : !(m2_rows <= list.rebuild_limit2) ? detail::Verdict::Rebuild
                                                                                : detail::Verdict::Go;
                me.verdict[qn] = say;
                detail::publish(me.verdict_given, next);
                if (say != detail::Verdict::Go) {
                    count_busy();
                    // the later threads whose rows are valid do them: those after the last block that moved
                    std::size_t first_done = T;
                    while (first_done > 1 && team.slots[first_done - 1].m2[qn] <= list.rebuild_limit2) --first_done;
                    return {k, stop_for(say), q, first_done, qn};
                }
            } else if (!(m2_rows <= list.rebuild_limit2)) {
                // thread 0 saw it too: rebuild or blow-up
                waited += detail::wait_for(team.slots[0].verdict_given, next, &team.slots[0].cpu);
                count_busy();
                return {k, stop_for(team.slots[0].verdict[qn]), q};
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
        const detail::Plan& pl = team.plans[tid];
        auto end_pass = [&](std::size_t g0, std::size_t g1, std::size_t w0, std::size_t w1, double& m2_out) {
            return detail::finish_kick_drift(g0, g1, w0, w1, h * inv_m, dt, box, parts.rad.data(), parts.h_inv_I.data(),
                                             parts.rad3.data(), parts.h_inv_I3.data(), parts.f.data(), parts.tq.data(),
                                             parts.v.data(), parts.w.data(), parts.x.data(), list.x_build.data(), m2_out);
        };
        bool early_ok = true;  // the grains that no earlier thread reads, finished before the handed-over pairs
        double m2_early = 0.0;
        if (tid > 0) {
            waited += detail::wait_for(team.slots[0].verdict_given, phases, &team.slots[0].cpu);
            if (team.slots[0].verdict[qn] != detail::Verdict::Go) {  // its rows are done (for the step after the rebuild)
                count_busy();
                return {k, stop_for(team.slots[0].verdict[qn]), q};
            }
            if (fuse) early_ok = end_pass(pl.g_read, pl.g1, 0, 0, m2_early);
            for (std::size_t u = tid; u-- > 0;) {
                waited += detail::wait_for(team.slots[u].pairs_done, phases, &team.slots[u].cpu);
                if (u == 0) {
                    // No earlier thread reads this block's part of the mirror any more in this step; the next
                    // drift's copy writes it: ask for those lines while applying the pairs.
                    for (const auto& [a, b] : pl.mirror)
                        for (const auto* m : {&team.xm, &team.vm, &team.wm})
                            detail::prefetch_for_write(m->data() + a, m->data() + b);
                }
                detail::apply_deferred(team.deferred[u], team.split[tid], team.split[tid + 1], parts.f.data(),
                                       parts.tq.data());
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
            ++team.balance_steps;
        }
        if (observe) {
            if (T > 1) {
                count_busy();
                team.barrier.arrive_and_wait();  // every thread's finish is done: the state after step k
            }
            if (!forces_ok(T, qn)) return {k, TeamExit::Failure, qn};
            if (last) {
                sampler->observe();
                // the team is parked: the blocks can move here too (a call may not leave its region for long)
                if (T > 1 && team.balance_steps >= detail::Schedule::rebalance_steps) {
                    team.rebalance(T, parts.n_grain);
                    if (team.plan_rebuild != list.rebuilds) team.make_plans(T, list, parts);
                }
            }
            if (T > 1) {
                team.barrier.arrive_and_wait();  // the observer is done (its time is nobody's busy time)
                mark = clock::now();
            }
            if (sampler->stop) return {k, TeamExit::Stopped, qn};
        }
        if (T == 1 && !forces_ok(1, qn)) return {k, TeamExit::Failure, qn};
    }
}

void Simulation::Impl::finish_step_alone(std::size_t T, std::size_t first, std::uint32_t done_parity, StepHook on_step) {
    const std::size_t rows_to = team.split[first];
    double* fo = parts.f[0].data();
    double* to = parts.tq[0].data();
    // the bottom-wall grains, if the first thread owned them: no later thread zeroes their empty rows
    for (std::size_t q = 3 * std::size_t{team.plans[0].own.own_lo}; q < 3 * std::size_t{team.plans[0].own.own_hi}; ++q)
        fo[q] = to[q] = 0.0;
    for (std::size_t u = T - 1; u-- > first;)
        detail::apply_deferred(team.deferred[u], 0, parts.n_total, parts.f.data(), parts.tq.data());
    double h_max = 0.0;
    for (std::size_t u = first; u < T; ++u) h_max = std::max(h_max, team.slots[u].h_max[done_parity]);
    const detail::PairParams pp(law, box, scene.dt);
    const detail::PairArrays pa = pair_arrays();
    detail::PairBuffer& buf = team.buffers[0];
    buf.reserve(store.max_chunk_pairs);
    const detail::Ownership all{};  // no foreign partner
    for (std::size_t i1 = rows_to; i1 > 0;) {
        const std::size_t i0 = (i1 - 1) / detail::chunk_rows * detail::chunk_rows;
        h_max = std::max(h_max, detail::pair_chunk<false>(pp, pa, i0, i1, buf, all, team.deferred[0]));
        i1 = i0;
    }
    const double h = 0.5 * scene.dt;
    team.slots[0].h_max[0] = h_max;
    team.slots[0].finite[0] = detail::finish_direct(
        0, parts.n_grain, parts.n_grain, parts.n_total, true, h / scene.m, parts.rad.data(), parts.h_inv_I.data(),
        parts.rad3.data(), parts.h_inv_I3.data(), parts.f.data(), parts.tq.data(), parts.v.data(), parts.w.data());
    end_step_walls(on_step);
    check_forces(1, 0);
}

std::int64_t Simulation::Impl::advance(std::int64_t n, StepHook on_step, Sampler* sampler) {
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
        std::size_t T = team.team_size(list, parts);
        team.layout(T, list, parts, store.max_chunk_pairs);
        TeamResult r;
        if (T > 1) {
            bool full_team = true;
#pragma omp parallel num_threads(static_cast <int>(T))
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
                team.layout(1, list, parts, store.max_chunk_pairs);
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
        if (T > 1 && team.balance_steps >= detail::Schedule::rebalance_steps) team.rebalance(T, parts.n_grain);
        if (r.exit == TeamExit::Stopped) break;
    }
    return done;
}

void Simulation::Impl::initialise_forces() {
    rebuild();
    team.layout(1, list, parts, store.max_chunk_pairs);
    team.slots[0].h_max[0] = pair_rows(0, 1, 0);  // one block: nothing foreign
    team.slots[0].finite[0] = finish_rows(0, false);
    walls.sum_forces(parts);
    check_forces(1, 0);
}

}  // namespace gouge::dem

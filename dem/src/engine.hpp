// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): what a Simulation wires together, and the time-stepping pipeline that
// steps it (its definitions in step.cpp). The physics lives in the parts: particles.hpp (the arrays),
// insertion.hpp, walls.hpp (and the top wall's equation of motion), neighbour_list.hpp, contact_store.hpp,
// pair/ (the contact law and its host), integrator.hpp; the team's schedule in parallel/.
#pragma once

#include <gouge/dem/box.hpp>
#include <gouge/dem/contact.hpp>
#include <gouge/dem/scene.hpp>
#include <gouge/dem/simulation.hpp>

#include "contact_store.hpp"
#include "neighbour_list.hpp"
#include "pair/kernel.hpp"
#include "parallel/lines.hpp"
#include "parallel/schedule.hpp"
#include "particles.hpp"
#include "walls.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>

namespace gouge::dem {

/// A callback after each step, on the team's last thread (a plain function pointer: no allocation).
struct StepHook {
    void (*call)(void*) noexcept = nullptr;
    void* data = nullptr;
    void operator()() const noexcept {
        if (call != nullptr) call(data);
    }
    template <class F>
    [[nodiscard]] static StepHook of(F& f) noexcept {
        return {[](void* d) noexcept { (*static_cast<F*>(d))(); }, &f};
    }
};

struct Simulation::Impl {
    Scene scene;
    PeriodicBox box;
    ContactLaw law;

    detail::Particles parts;
    detail::Walls walls;
    // Written every step by the team's last thread, with the walls (which end on a cache line of their own).
    detail::LineVector<WallProbe> probe_log;  // run_probed's record since its observer's last call (last thread writes it)
    Phase phase = Phase::Created;
    std::int64_t step_count = 0;
    double t = 0.0;

    detail::NeighbourList list;
    detail::ContactStore store;
    detail::Schedule team;
    bool advancing = false;  // inside advance() (its observer must not step again)

    explicit Impl(const Scene& s);

    /// The neighbour list anew (history carried over), and the top wall's position at it.
    void rebuild();

    // ------------------------------------------------------------------------------------- forces ----
    // Summation order of the forces on particle p (the same for every thread count, so trajectories do not
    // depend on it): p's own row pairs (ascending j) from zero, then the pairs in which p is the partner j
    // subtracted in descending i. One thread gets it by visiting chunks and rows in descending order with
    // Newton's third law. With T threads, thread t visits its own block of rows the same way; its pairs whose
    // partner j belongs to a later thread u > t (see Schedule::make_plans) are deferred (detail::DeferredPairs, in
    // visiting order), and thread u applies the deferred lists of threads u - 1, ..., 0 in that order after its
    // own rows: pairs of lower rows come later, each list is in descending i, so every particle sees exactly the
    // one-thread sequence. The bottom-wall grains, when the first thread owns them, get all their pairs from its
    // rows.

    [[nodiscard]] detail::PairArrays pair_arrays() noexcept;

    // Pair forces of thread tid's rows (chunks descending), its foreign partners' shares into deferred[tid],
    // published (slots[tid].pairs_done = phase) after its last chunk that has one. Meanwhile the earlier threads'
    // published lists are prefetched for apply_deferred. Returns the largest overlap.
    double pair_rows(std::size_t tid, std::size_t T, std::uint32_t phase) noexcept;

    // Thread tid's end of a force evaluation: torque, finiteness, second half kick of its grains (kick).
    bool finish_rows(std::size_t tid, bool kick) noexcept;

    // Blow-up checks on the force evaluation of T threads stored at parity q: throws PhysicsFailure.
    void check_forces(std::size_t T, std::uint32_t q) const;

    [[nodiscard]] bool forces_ok(std::size_t T, std::uint32_t q) const noexcept;

    // ------------------------------------------------------------------------------------- stepping ----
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
        detail::LineVector<WallProbe>* probes = nullptr;  // run_probed's record: emptied after each observer call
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
    void end_step_walls(StepHook on_step) noexcept;

    // One thread's part of `steps` steps. `forces_first`: the current step's drift and rebuild check are done.
    // on_step() runs on the last thread after each step (the others may already be in the next one's drift).
    // `sampler` (may be null): the call's observer, `base` steps of the call done before these.
    TeamResult team_steps(std::size_t tid, std::size_t T, std::int64_t steps, bool forces_first, StepHook on_step,
                          Sampler* sampler, std::int64_t base) noexcept;

    // The rest of a step whose team stopped for a rebuild after threads first, ..., T - 1 did their rows with the
    // old list (valid: see team_steps), on one thread with the new list: the handed-over pairs of those threads
    // (last to first), then the rows below theirs, chunks descending, partners' shares direct; so every particle
    // gets its one-thread sum (its row, then its column in descending i). Then every particle's finish and the
    // walls', and the blow-up checks (PhysicsFailure).
    void finish_step_alone(std::size_t T, std::size_t first, std::uint32_t done_parity, StepHook on_step);

    // Returns the steps taken: n, or fewer if the sampler's observer stopped the run.
    std::int64_t advance(std::int64_t n, StepHook on_step, Sampler* sampler = nullptr);

    /// The first neighbour list and the forces of the initial state (before any step).
    void initialise_forces();
};

}  // namespace gouge::dem

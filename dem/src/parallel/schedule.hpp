// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the schedule of a time-stepping team of T threads. Thread t owns the
// particles [split[t], split[t + 1]), a whole number of chunks of chunk_rows rows: their drift, their rows of the
// pair loop and their finish. The last thread owns the wall grains and the walls' degrees of freedom; the
// bottom-wall grains belong to the first thread when no later block's row lists one. A pair whose partner belongs
// to a later thread (a foreign partner) is handed over to that thread (DeferredPairs), which adds it in the
// one-thread order, so every particle's sums are those of one thread: trajectories do not depend on T. The
// blocks move towards equal measured busy times (rebalance); results do not depend on where they are.
#pragma once

#include "neighbour_list.hpp"
#include "pair/kernel.hpp"
#include "parallel/lines.hpp"
#include "parallel/team.hpp"
#include "particles.hpp"

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace gouge::dem::detail {

/// Below these sizes a loop runs on one thread: fork/join and barrier costs exceed the work (and a spinning
/// OpenMP barrier on a shared, oversubscribed machine can cost a whole scheduler time slice).
inline constexpr std::ptrdiff_t parallel_min_particles = 1024;
inline constexpr std::ptrdiff_t parallel_min_pairs = 4096;

/// Thread 0's verdict on a step: go on, rebuild the list, or blow-up.
enum class Verdict : std::uint32_t { Go, Rebuild, Failure };

/// A thread's counters and results. Per-thread results are double-buffered by the parity of the force-phase
/// count: a value of phase p is read by the other threads after the counter that announces it, and the thread
/// writes phase p + 2's only after waits that order it behind those reads (see Simulation::Impl::team_steps).
struct alignas(64) TeamSlot {
    std::atomic<std::uint32_t> drifted{0};            ///< force phases whose drift (and m2) this thread has done
    std::atomic<std::uint32_t> pairs_done{0};         ///< force phases whose foreign pairs it has published
    std::atomic<std::uint32_t> verdict_given{0};      ///< thread 0's: force phases whose verdict it has given
    std::atomic<int> cpu{-1};                         ///< where the thread ran at its last step's start (wait_for)
    double m2[2] = {0.0, 0.0};                        ///< largest squared displacement since the rebuild (own grains)
    double h_max[2] = {0.0, 0.0};                     ///< largest overlap of a force phase (own rows)
    bool finite[2] = {true, true};                    ///< own forces of a force phase finite
    Verdict verdict[2] = {Verdict::Go, Verdict::Go};  ///< thread 0's: the team's verdict on a force phase
    double busy_seconds = 0.0;                        ///< time not spent waiting, since the last rebalance
};

/// What thread t owns and does besides its block (made by make_plans() for a list and a split of the blocks).
struct Plan {
    Ownership own;                     ///< its rows' foreign partners; rows it leaves to another thread
    std::size_t g0 = 0, g1 = 0;        ///< grains it kicks and moves
    std::size_t g_read = 0;            ///< [g0, g_read): its grains that earlier threads' rows read
    std::size_t w0 = 0, w1 = 0;        ///< wall grains whose torque and finiteness it finishes
    std::size_t publish_after = none;  ///< first row of its last chunk with a foreign partner
    std::vector<index_t> partners;     ///< its foreign partners, each once (prefetched first)
    /// particles [first, second) whose x, v, w it copies into the mirror after each drift (Schedule::xm)
    std::vector<std::pair<std::size_t, std::size_t>> mirror;
    static constexpr std::size_t none = ~std::size_t{0};
};

struct Schedule {
    std::vector<std::size_t> split;
    std::int64_t balance_steps = 0;  ///< steps timed since the last rebalance
    std::unique_ptr<TeamSlot[]> slots;
    std::size_t n_slots = 0;
    SpinBarrier barrier;
    std::vector<PairBuffer> buffers;      ///< per-thread scratch of the force loop
    std::vector<DeferredPairs> deferred;  ///< per-thread pairs with a foreign partner
    std::vector<Plan> plans;
    std::vector<std::uint8_t> chunk_foreign;  ///< chunk has a foreign partner (deferred by its thread's pass)
    /// The mirror: copies of x, v, w that a team's chunks with foreign partners read instead of the arrays
    /// themselves, each part written by the particles' owner after its drift. On a CPU where another core's read
    /// of a written line takes the line away from the writer, the owner of a block's lowest grains would otherwise
    /// lose their lines every step to the earlier thread that reads them, and miss on them in its own rows; with
    /// the mirror the owner's lines stay with it, and only the mirror's lines travel, once per step.
    LineVector<Eigen::Vector3d> xm, vm, wm;
    std::int64_t plan_rebuild = -1;  ///< list (rebuild count) the plans were made for (-1: to make)
    /// Steps between rebalances (~10 ms of steps: long enough to average jitter).
    static constexpr std::int64_t rebalance_steps = 100;

    /// Team size for the coming steps.
    [[nodiscard]] std::size_t team_size(const NeighbourList& N, const Particles& P) const noexcept;
    /// First row of the last block at the latest: it must hold the wall grains (whose rows are empty).
    [[nodiscard]] static std::size_t last_block_start(std::size_t n_grain) noexcept {
        return n_grain / chunk_rows * chunk_rows;
    }
    void layout(std::size_t T, const NeighbourList& N, const Particles& P, std::size_t max_chunk_pairs);
    void make_plans(std::size_t T, const NeighbourList& N, const Particles& P);
    /// Thread tid's part of the mirror, from its particles' current x, v, w.
    void copy_mirror(std::size_t tid, const Particles& P) noexcept;
    /// Moves the block boundaries towards equal busy times of the threads, measured since the last call.
    void rebalance(std::size_t T, std::size_t n_grain) noexcept;

private:
    void plan_mirror(std::size_t T, bool bottom0, const NeighbourList& N, const Particles& P);
    std::vector<std::uint8_t> partner_seen_;  // scratch of make_plans()
};

}  // namespace gouge::dem::detail

// SPDX-License-Identifier: MIT
// The team's schedule: blocks, plans, the mirror and the rebalance. See schedule.hpp.
#include "parallel/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gouge::dem::detail {

using Eigen::Vector3d;

// Team size for the coming steps: one thread below the sizes at which a split pays (and at most one block
// per 256 grains: smaller blocks are mostly boundary, whose pairs are deferred).
std::size_t Schedule::team_size(const NeighbourList& N, const Particles& P) const noexcept {
#ifdef _OPENMP
    const bool big = static_cast<std::ptrdiff_t>(N.pj.size()) >= parallel_min_pairs &&
                     static_cast<std::ptrdiff_t>(P.n_total) >= parallel_min_particles;
    const std::size_t most = std::max<std::size_t>(1, P.n_grain / 256);
    return big ? std::min(most, static_cast<std::size_t>(std::max(1, omp_get_max_threads()))) : 1;
#else
    return 1;
#endif
}

// Blocks for T threads: kept from the last call (balanced by rebalance()) if T is the same, else whole
// chunks with about equal numbers of listed pairs. Scratch for T threads (allocates only when something
// grew) and fresh counters.
void Schedule::layout(std::size_t T, const NeighbourList& N, const Particles& P, std::size_t max_chunk_pairs) {
    if (split.size() != T + 1 || split[T] != P.n_total) {
        split.assign(T + 1, 0);
        split[T] = P.n_total;
        const std::size_t pairs = N.row_start[P.n_total];
        std::size_t b = 0;
        for (std::size_t u = 1; u < T; ++u) {
            const std::size_t target = pairs * u / T;
            while (b < last_block_start(P.n_grain) && N.row_start[b] < target) b += chunk_rows;
            split[u] = b;
        }
        balance_steps = 0;
        for (std::size_t u = 0; u < n_slots; ++u) slots[u].busy_seconds = 0.0;
        plan_rebuild = -1;
    }
    if (buffers.size() < T) buffers.resize(T);
    if (deferred.size() < T) deferred.resize(T);
    for (std::size_t u = 0; u < T; ++u) buffers[u].reserve(max_chunk_pairs);
    if (plan_rebuild != N.rebuilds || plans.size() != T) make_plans(T, N, P);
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
// thread is foreign: deferred (DeferredPairs) to the partner's owner. A thread publishes its deferred
// pairs after its last chunk that has one (chunks descending: the boundary chunks come first).
void Schedule::make_plans(std::size_t T, const NeighbourList& N, const Particles& P) {
    plans.resize(T);
    const std::size_t nb0 = P.n_grain, nb1 = P.n_grain + P.n_bottom;
    bool bottom0 = T > 1 && P.n_bottom > 0;
    for (std::size_t m = N.row_start[std::min(split[1], P.n_total)]; bottom0 && m < N.row_start[P.n_grain]; ++m)
        bottom0 = !(N.pj[m] >= nb0 && N.pj[m] < nb1);
    chunk_foreign.assign((P.n_total + chunk_rows - 1) / chunk_rows, 0);
    partner_seen_.assign(P.n_total, 0);
    for (std::size_t u = 0; u < T; ++u) {
        Plan& pl = plans[u];
        const bool last = u + 1 == T;
        pl.own = {};
        pl.own.j_end = static_cast<index_t>(last ? P.n_total : split[u + 1]);
        if (bottom0 && u == 0) pl.own.own_lo = static_cast<index_t>(nb0), pl.own.own_hi = static_cast<index_t>(nb1);
        if (bottom0 && last) pl.own.keep_lo = static_cast<index_t>(nb0), pl.own.keep_hi = static_cast<index_t>(nb1);
        pl.g0 = std::min(split[u], P.n_grain);
        pl.g1 = std::min(split[u + 1], P.n_grain);
        pl.w0 = pl.w1 = 0;
        if (last)
            pl.w0 = bottom0 ? nb1 : nb0, pl.w1 = P.n_total;
        else if (bottom0 && u == 0)
            pl.w0 = nb0, pl.w1 = nb1;
        pl.publish_after = Plan::none;
        pl.partners.clear();
        std::size_t foreign = 0;
        for (std::size_t i0 = split[u]; i0 < split[u + 1]; i0 += chunk_rows) {
            const std::size_t i1 = std::min(split[u + 1], i0 + chunk_rows);
            bool any = false;
            for (index_t m = N.row_start[i0]; m < N.row_start[i1]; ++m) {
                if (!pl.own.foreign(N.pj[m])) continue;
                any = true;
                ++foreign;
                if (!partner_seen_[N.pj[m]]) {
                    partner_seen_[N.pj[m]] = 1;
                    pl.partners.push_back(N.pj[m]);
                }
            }
            chunk_foreign[i0 / chunk_rows] = any ? 1 : 0;
            if (any) pl.publish_after = std::min(pl.publish_after, i0);
        }
        for (const index_t j : pl.partners) partner_seen_[j] = 0;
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
    plan_mirror(T, bottom0, N, P);
    plan_rebuild = N.rebuilds;
}

// The mirror's parts (Plan::mirror): every particle that a chunk with foreign partners reads (its rows and their
// listed partners), copied by the particle's owner. Per owner, the hull of the grains that its own such chunks
// read and the hull of those that the other threads' read, and whole wall ranges when one of their grains is read.
void Schedule::plan_mirror(std::size_t T, bool bottom0, const NeighbourList& N, const Particles& P) {
    constexpr std::size_t empty = ~std::size_t{0};
    struct Hull {
        std::size_t lo = empty, hi = 0;
        void add(std::size_t p) noexcept { lo = std::min(lo, p), hi = std::max(hi, p + 1); }
    };
    std::vector<Hull> self(T), other(T);
    bool read_bottom = false, read_top = false;
    const std::size_t nb0 = P.n_grain, nb1 = P.n_grain + P.n_bottom;
    auto note = [&](std::size_t p, std::size_t reader) {
        if (p >= nb1)
            read_top = true;
        else if (p >= nb0)
            read_bottom = true;
        else {
            const std::size_t o = static_cast<std::size_t>(std::upper_bound(split.begin(), split.end(), p) - split.begin()) -
                                  1;
            (o == reader ? self[o] : other[o]).add(p);
        }
    };
    for (std::size_t u = 0; u < T; ++u)
        for (std::size_t i0 = split[u]; i0 < split[u + 1]; i0 += chunk_rows) {
            if (!chunk_foreign[i0 / chunk_rows]) continue;
            const std::size_t i1 = std::min(split[u + 1], i0 + chunk_rows);
            for (std::size_t i = i0; i < i1; ++i) note(i, u);
            for (index_t m = N.row_start[i0]; m < N.row_start[i1]; ++m) note(N.pj[m], u);
        }
    if (T > 1 && xm.size() != P.n_total) {
        xm.assign(P.n_total, Vector3d::Zero());
        vm.assign(P.n_total, Vector3d::Zero());
        wm.assign(P.n_total, Vector3d::Zero());
    }
    for (std::size_t u = 0; u < T; ++u) {
        auto& r = plans[u].mirror;
        r.clear();
        Hull a = self[u], b = other[u];
        if (a.lo != empty && b.lo != empty && a.lo <= b.hi && b.lo <= a.hi) a.add(b.lo), a.add(b.hi - 1), b = {};
        if (a.lo != empty) r.emplace_back(a.lo, a.hi);
        if (b.lo != empty) r.emplace_back(b.lo, b.hi);
        if (read_bottom && u == (bottom0 ? 0 : T - 1)) r.emplace_back(nb0, nb1);
        if (read_top && u == T - 1) r.emplace_back(nb1, P.n_total);
    }
}

// Thread tid's part of the mirror, from its particles' current x, v, w.
void Schedule::copy_mirror(std::size_t tid, const Particles& P) noexcept {
    for (const auto& [a, b] : plans[tid].mirror)
        for (const auto& [from, to] : {std::pair{&P.x, &xm}, std::pair{&P.v, &vm}, std::pair{&P.w, &wm}})
            std::copy(from->data() + a, from->data() + b, to->data() + a);
}

// (The threads wait for each other's data every step, so the step lasts as long as the busiest thread. The times
// include whatever slows one core, interrupts or a neighbour's job, and the uneven extra work, cross pairs and
// walls, which a split by pair counts cannot know.)
void Schedule::rebalance(std::size_t T, std::size_t n_grain) noexcept {
    // chunks per call (128 rows): a preempted thread's time is not trusted far
    constexpr std::ptrdiff_t max_shift = 128 / static_cast<std::ptrdiff_t>(chunk_rows);
    for (std::size_t u = 1; u < T; ++u) {
        const double Pa = slots[u - 1].busy_seconds, Pb = slots[u].busy_seconds;
        const double chunks = static_cast<double>(split[u + 1] - split[u - 1]) / chunk_rows;
        if (!(Pa + Pb > 0.0) || chunks < 2.0) continue;
        const double per_chunk = (Pa + Pb) / chunks;
        // moving one chunk across changes Pa - Pb by about 2 per_chunk
        const auto shift = std::clamp<std::ptrdiff_t>(std::lround((Pa - Pb) / (2.0 * per_chunk)), -max_shift, max_shift);
        const auto lo = static_cast<std::ptrdiff_t>(split[u - 1]);
        const auto hi = static_cast<std::ptrdiff_t>(std::min(split[u + 1], last_block_start(n_grain)));
        const auto b = static_cast<std::ptrdiff_t>(split[u]) - shift * static_cast<std::ptrdiff_t>(chunk_rows);
        const auto moved = static_cast<std::size_t>(std::clamp(b, lo, std::max(lo, hi)));
        if (moved != split[u]) plan_rebuild = -1;  // the plans follow the blocks
        split[u] = moved;
    }
    for (std::size_t u = 0; u < T; ++u) slots[u].busy_seconds = 0.0;
    balance_steps = 0;
}

}  // namespace gouge::dem::detail

// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): the synchronisation of the threads of one time-stepping team — a
// point-to-point "done" counter and a barrier, both waiting by spinning for a bounded time, then sleeping.
//
// Why not OpenMP's barriers: a time step takes ~100 µs, so a wait has to cost well under a microsecond when both
// threads are running. Spinning waits (OMP_WAIT_POLICY=ACTIVE) give that, but on a shared machine a waiter then
// spins through a whole scheduler time slice whenever its partner is descheduled; sleeping waits (PASSIVE) cost a
// futex wake-up per wait (tens of µs on a virtual machine). Here a waiter spins for at most spin_budget, which
// covers the load imbalance of one phase, then sleeps in std::atomic::wait (a futex on Linux); a notifier makes
// the system call only when someone sleeps (libstdc++ counts the sleepers). A waiter whose partner runs on its own
// CPU (more threads than free CPUs: the scheduler put both there) sleeps at once, since its spinning would only
// delay the partner it waits for.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif
#if defined(__linux__)
#include <sched.h>
#endif

namespace gouge::dem::detail {

/// Longest a waiter spins before it sleeps. Long enough for the usual imbalance between the threads' phases (a
/// few µs per step: the team runs as a pipeline, see Simulation::Impl::team_steps), short enough that a waiter
/// whose partner was descheduled gives its core away quickly. On the 2-vCPU benchmark host 20, 50 and 100 µs give
/// the same two-thread loops within the host's noise and 1000 µs makes them ~18 % slower (interleaved A/B runs,
/// bench/dem_vs_lammps/ab).
inline constexpr std::chrono::microseconds spin_budget{20};

/// The CPU the calling thread runs on, or -1 where the system does not tell (glibc: a read of the thread's rseq
/// area, or the vDSO's getcpu).
inline int current_cpu() noexcept {
#if defined(__linux__)
    return sched_getcpu();
#else
    return -1;
#endif
}

[[gnu::always_inline]] inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

/// Wait until `cell` holds `want` (acquire): spin up to spin_budget, then sleep until a notify. `writer_cpu` (may
/// be null): where the thread that will write `cell` last said it runs; if that is this thread's CPU, the spin
/// ends (checked every 64 spins, ~3 µs). With both threads of a two-thread team on one vCPU, a step takes 1.05 times
/// as long as on one thread with this check and 1.46 times without it. Returns the time waited in seconds (0
/// without reading the clock if `cell` already holds `want`).
inline double wait_for(const std::atomic<std::uint32_t>& cell, std::uint32_t want,
                       const std::atomic<int>* writer_cpu = nullptr) noexcept {
    std::uint32_t seen = cell.load(std::memory_order_acquire);
    if (seen == want) return 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (unsigned spins = 1;; ++spins) {
        cpu_relax();
        seen = cell.load(std::memory_order_acquire);
        if (seen == want) break;
        // the clock is read every 64 spins (a pause is ~10-140 cycles depending on the CPU)
        if (spins % 64 != 0) continue;
        if (std::chrono::steady_clock::now() - t0 > spin_budget) break;
        if (writer_cpu != nullptr) {
            const int there = writer_cpu->load(std::memory_order_relaxed);
            if (there >= 0 && there == current_cpu()) break;  // sharing a CPU: sleep, so that the writer runs
        }
    }
    while (seen != want) {
        cell.wait(seen, std::memory_order_acquire);
        seen = cell.load(std::memory_order_acquire);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

#if defined(__x86_64__) || defined(__i386__)
/// Whether the CPU has PREFETCHW (CPUID 8000_0001h ECX bit 8; Intel since Broadwell, AMD since K6-2).
inline const bool have_prefetchw = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __get_cpuid(0x80000001u, &a, &b, &c, &d) != 0 && (c & bit_PRFCHW) != 0;
}();
#endif

/// Ask for the cache lines of [begin, end) in the state for writing, all at once. For lines that another core has
/// just read (so holds a copy of): the writer's stores would otherwise wait for each line's invalidation in turn,
/// as they leave the store buffer; asked for ahead, the invalidations overlap. Only a hint: it changes no value.
inline void prefetch_for_write(const void* begin, const void* end) noexcept {
#if defined(__x86_64__) || defined(__i386__)
    if (!have_prefetchw) return;
#endif
    // from the line that holds `begin`, so that the line holding end - 1 is reached too
    const auto first = reinterpret_cast<std::uintptr_t>(begin) & ~std::uintptr_t{63};
    for (auto c = first; c < reinterpret_cast<std::uintptr_t>(end); c += 64) {
#if defined(__x86_64__) || defined(__i386__)
        // as inline assembly: GCC emits PREFETCHW for __builtin_prefetch(p, 1) only where -mprfchw is on
        asm volatile("prefetchw %0" : : "m"(*reinterpret_cast<const char*>(c)));
#else
        __builtin_prefetch(reinterpret_cast<const char*>(c), 1, 3);
#endif
    }
}

/// Publish `value` in `cell` and wake its sleepers, if any.
///
/// The store is sequentially consistent (on x86 an xchg: a full barrier), not merely release. libstdc++'s
/// notify_all() (GCC 12, bits/atomic_wait.h) makes the futex call only if its count of sleepers, read by a plain
/// load, is non-zero; a waiter counts itself with a locked add and then reads `cell`. After a release store (a plain
/// mov on x86) the count may be read before the store is visible to other cores (store-load reordering), so both
/// sides can miss each other: the waiter sleeps on the old value and nobody wakes it (a two-thread run then stands
/// still until a signal interrupts the futex wait; bench/team_wait stresses it). The full barrier closes the window (each side's write then precedes its read of the other's, so one of them sees it).
inline void publish(std::atomic<std::uint32_t>& cell, std::uint32_t value) noexcept {
    cell.store(value, std::memory_order_seq_cst);
    cell.notify_all();
}

/// Barrier of a fixed number of threads (reusable; generation counting). Everything a thread wrote before
/// arrive_and_wait() is visible to every thread after it.
class SpinBarrier {
public:
    void reset(unsigned threads) noexcept {
        threads_ = threads;
        arrived_.store(0, std::memory_order_relaxed);
        generation_.store(0, std::memory_order_relaxed);
    }
    void arrive_and_wait() noexcept {
        const std::uint32_t gen = generation_.load(std::memory_order_relaxed);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == threads_) {
            arrived_.store(0, std::memory_order_relaxed);  // ordered before the release below
            publish(generation_, gen + 1);
        } else {
            wait_for(generation_, gen + 1);
        }
    }

private:
    alignas(64) std::atomic<std::uint32_t> arrived_{0};
    alignas(64) std::atomic<std::uint32_t> generation_{0};
    unsigned threads_ = 1;
};

}  // namespace gouge::dem::detail

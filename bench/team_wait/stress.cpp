// SPDX-License-Identifier: MIT
// team_wait_stress: two threads hand a counter back and forth through the engine's point-to-point waits
// (dem/src/parallel/team.hpp: publish, wait_for) and a watchdog reports a round that stands still, which is a lost wake-up
// (the waiter sleeps in a futex on a value its partner has already replaced). Not a test: the race is rare.
//
//   team_wait_stress [ROUNDS]        default 6 000 000 (about 4 min on the 2-vCPU benchmark host)
//
// Each side does a little work between its wait and its publish, about a third of the rounds for 19-23 µs (around
// the 20 µs spin budget), so that many waits go to sleep just as the partner publishes. After 2 s without progress
// it prints "STALL at round R (a=.. b=..)" and exits 1 (a lost wake-up would never end by itself: a = b = R means
// the waiter sleeps although its value is there); a round that took 1-2 s also makes the exit code 1. Else "done
// R rounds", exit 0. With a release store in publish() it stalled after 1.28 M and 1.60 M rounds;
// with the full barrier it ran 6 M.
#include "../../dem/src/parallel/team.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <thread>

using gouge::dem::detail::publish;
using gouge::dem::detail::wait_for;

int main(int argc, char** argv) {
    const std::uint32_t rounds = argc > 1 ? static_cast<std::uint32_t>(std::strtoul(argv[1], nullptr, 10)) : 6000000u;
    alignas(64) std::atomic<std::uint32_t> a{0};
    alignas(64) std::atomic<std::uint32_t> b{0};
    alignas(64) std::atomic<std::uint32_t> progress{0};
    std::atomic<bool> done{false}, stalled{false};
    auto work = [](std::uint32_t r) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto us = std::chrono::microseconds((r * 2654435761u >> 28) % 3 == 0 ? 19 + r % 5 : 1);
        while (std::chrono::steady_clock::now() - t0 < us) {
        }
    };
    std::thread partner([&] {
        for (std::uint32_t r = 1; r <= rounds; ++r) {
            wait_for(a, r);
            work(r);
            publish(b, r);
        }
    });
    std::thread watchdog([&] {
        std::uint32_t last = 0;
        int still = 0;
        while (!done.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            const std::uint32_t p = progress.load();
            still = p == last ? still + 1 : 0;
            last = p;
            if (still == 2) stalled = true;
            if (still == 4) {
                std::printf("STALL at round %u (a=%u b=%u)\n", p + 1, a.load(), b.load());
                std::fflush(stdout);
                std::_Exit(1);  // the other threads may sleep for ever
            }
        }
    });
    for (std::uint32_t r = 1; r <= rounds; ++r) {
        work(r + 7);
        publish(a, r);
        wait_for(b, r);
        progress.store(r);
    }
    done = true;
    partner.join();
    watchdog.join();
    std::printf("done %u rounds%s\n", rounds, stalled ? " (with a stall)" : "");
    return stalled ? 1 : 0;
}

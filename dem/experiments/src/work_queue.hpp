// SPDX-License-Identifier: MIT
// A fixed pool of threads that take the next item of a list until it is done or the run stops (the sweep's
// cases, the campaign's layers). Internal to gouge::experiments.
#pragma once

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace gouge::experiments::detail {

// Calls work(item, worker) for items 0 .. n - 1 on min(workers, n) threads (at least one), each thread
// taking the next item not yet taken; stops handing out items once stopped() is true (it is read under the
// queue's lock). work must not throw. Returns when every started item has ended.
template <class Work, class Stopped>
void run_queue(std::size_t n, int workers, Work&& work, Stopped&& stopped) {
  std::mutex lock;
  std::size_t next = 0;
  auto worker = [&](int id) {
    for (;;) {
      std::size_t item = 0;
      {
        std::lock_guard<std::mutex> g(lock);
        if (next >= n || stopped()) return;
        item = next++;
      }
      work(item, id);
    }
  };
  const int threads = std::max(1, std::min(workers, static_cast<int>(std::min<std::size_t>(n, 1u << 20))));
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w) pool.emplace_back(worker, w);
  for (auto& t : pool) t.join();
}

}  // namespace gouge::experiments::detail

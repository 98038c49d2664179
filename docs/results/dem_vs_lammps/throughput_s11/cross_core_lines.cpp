// SPDX-License-Identifier: MIT
// Cross-core cache-line transfer cost: thread B writes N lines, then thread A reads them (with or without
// prefetching all first), alternating; reports ns per line for A's read pass.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>
#include <x86intrin.h>
int main(int argc, char** argv) {
  const int N = argc > 1 ? atoi(argv[1]) : 300, R = 20000; const bool pf = argc > 2 && atoi(argv[2]);
  std::vector<double> buf(N * 8 + 8);
  alignas(64) std::atomic<int> turn{0};
  double sink = 0; double tsum = 0;
  std::thread b([&] { for (int r = 0; r < R; ++r) { while (turn.load(std::memory_order_acquire) != 2 * r) _mm_pause();
      for (int i = 0; i < N; ++i) buf[i * 8] += 1.0; turn.store(2 * r + 1, std::memory_order_release); } });
  for (int r = 0; r < R; ++r) {
    while (turn.load(std::memory_order_acquire) != 2 * r + 1) _mm_pause();
    auto t0 = std::chrono::steady_clock::now();
    if (pf) for (int i = 0; i < N; ++i) __builtin_prefetch(&buf[i * 8]);
    double s = 0; for (int i = 0; i < N; ++i) s += buf[i * 8];
    auto t1 = std::chrono::steady_clock::now();
    sink += s; if (r > 100) tsum += std::chrono::duration<double>(t1 - t0).count();
    turn.store(2 * r + 2, std::memory_order_release);
  }
  b.join();
  std::printf("N=%d prefetch=%d: %.1f ns per line, %.2f us per pass (%g)\n", N, pf, tsum / (R - 101) / N * 1e9, tsum / (R - 101) * 1e6, sink > 0 ? 1.0 : 0.0);
}

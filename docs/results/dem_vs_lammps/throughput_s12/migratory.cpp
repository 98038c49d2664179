// SPDX-License-Identifier: MIT
// Does another core's read of lines this core wrote take them away? W writes N lines; R reads them (or not);
// W then walks the lines in a random dependent order (pointer chase): ns per line.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <thread>
#include <vector>
#include <x86intrin.h>
struct alignas(64) Line { std::size_t next; double payload; char pad[48]; };
int main(int argc, char** argv) {
  const int N = argc > 1 ? atoi(argv[1]) : 300, R = 20000; const int mode = argc > 2 ? atoi(argv[2]) : 1;  // 1: reader reads, 0: reader idle, 2: reader writes
  std::vector<Line> L(N);
  std::vector<std::size_t> perm(N); std::iota(perm.begin(), perm.end(), 0); std::shuffle(perm.begin() + 1, perm.end(), std::mt19937(1));
  for (int k = 0; k < N; ++k) L[perm[k]].next = perm[(k + 1) % N];
  alignas(64) std::atomic<int> turn{0};
  double sink = 0;
  std::thread rd([&] { double s = 0; for (int r = 0; r < R; ++r) { while (turn.load(std::memory_order_acquire) != 2 * r + 1) _mm_pause();
      if (mode == 1) for (int i = 0; i < N; ++i) s += L[i].payload;
      if (mode == 2) for (int i = 0; i < N; ++i) L[i].payload += 1.0;
      turn.store(2 * r + 2, std::memory_order_release); } sink += s; });
  double tsum = 0;
  for (int r = 0; r < R; ++r) {
    for (int i = 0; i < N; ++i) L[i].payload += 1.0;   // W writes
    turn.store(2 * r + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * r + 2) _mm_pause();
    auto t0 = std::chrono::steady_clock::now();
    std::size_t p = 0; double s = 0; for (int i = 0; i < N; ++i) { s += L[p].payload; p = L[p].next; }
    auto t1 = std::chrono::steady_clock::now();
    sink += s + p; if (r > 100) tsum += std::chrono::duration<double>(t1 - t0).count();
  }
  turn.store(2 * R + 1); rd.join();
  std::printf("N=%d reader=%s: writer's re-read %.1f ns per line (%g)\n", N, mode == 1 ? "reads" : mode == 2 ? "writes" : "idle", tsum / (R - 101) / N * 1e9, sink > 0 ? 1.0 : 0.0);
}

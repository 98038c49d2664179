// SPDX-License-Identifier: MIT
// Producer-consumer handoff of N lines: the writer writes them (optionally CLDEMOTE each), the reader then walks them
// in a random dependent order: ns per line of the reader's walk.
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
  const int N = argc > 1 ? atoi(argv[1]) : 300, R = 20000; const bool demote = argc > 2 && atoi(argv[2]);
  std::vector<Line> L(N);
  std::vector<std::size_t> perm(N); std::iota(perm.begin(), perm.end(), 0); std::shuffle(perm.begin() + 1, perm.end(), std::mt19937(1));
  for (int k = 0; k < N; ++k) L[perm[k]].next = perm[(k + 1) % N];
  alignas(64) std::atomic<int> turn{0};
  double sink = 0, tsum = 0;
  std::thread wr([&] { for (int r = 0; r < R; ++r) { while (turn.load(std::memory_order_acquire) != 2 * r) _mm_pause();
      for (int i = 0; i < N; ++i) L[i].payload += 1.0;
      if (demote) for (int i = 0; i < N; ++i) asm volatile("cldemote %0" : : "m"(*reinterpret_cast<const char*>(&L[i])));
      turn.store(2 * r + 1, std::memory_order_release); } });
  for (int r = 0; r < R; ++r) {
    while (turn.load(std::memory_order_acquire) != 2 * r + 1) _mm_pause();
    for (int d = 0; d < 2000; ++d) asm volatile("");  // give the demotes time
    auto t0 = std::chrono::steady_clock::now();
    std::size_t p = 0; double s = 0; for (int i = 0; i < N; ++i) { s += L[p].payload; p = L[p].next; }
    auto t1 = std::chrono::steady_clock::now();
    sink += s + p; if (r > 100) tsum += std::chrono::duration<double>(t1 - t0).count();
    turn.store(2 * r + 2, std::memory_order_release);
  }
  wr.join();
  std::printf("N=%d cldemote=%d: reader's walk %.1f ns per line (%g)\n", N, demote, tsum / (R - 101) / N * 1e9, sink > 0 ? 1.0 : 0.0);
}

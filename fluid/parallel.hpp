// SPDX-License-Identifier: MIT
// When a loop is worth a parallel region. Opening one costs a few microseconds on a quiet machine
// (the threads wake up and meet at a barrier); for small scenes that is more than the loop: a 2D
// channel of 552 particles (15k pairs) ran in 10 s on one thread and 15 s on two, a 3D one of 936
// particles (106k pairs) in 26 s on one and 16 s on two. Pair loops go parallel above 50k pairs,
// light per-particle loops above 20k particles.
//
// When another process holds one of the cores, every region also waits at its closing barrier for
// the thread that shares that core to be scheduled again: about a time slice, 1-3 ms on this
// machine, whatever the loop's size. Measured (bench_throughput --busy 1, dam break, 54k particles,
// 2 threads): with ~40 regions per step (each sorted field permuted in two, light loops parallel)
// a step took 2.7-3.7x its quiet time, the neighbour update 45-55 % of it. So the main pair loop
// measures whether its threads had their cores (ContentionProbe), and while one did not: the light
// loops, which gain little from a second thread, run serially instead of waiting at their barriers,
// and the pair loops hand out chunks dynamically, so that the thread with a core of its own takes
// the larger share (each particle's sums are its own: the results do not depend on the schedule).
// Fewer regions also help: the wrap, state check and pressure share one loop, and a scene without
// images is not sorted twice.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <ctime>

#include <omp.h>

namespace hemosph::fluid {

inline constexpr double kParallelPairs = 5e4;
inline constexpr std::int64_t kParallelParticleLoop = 20000;
inline constexpr int kPairChunk = 256;  // particles per dynamically scheduled chunk of a pair loop

// Whether a loop over `particles` that each sum over about `neighbours` others pays a region.
inline bool parallel_pair_loop(std::int64_t particles, double neighbours = 64.0) {
  return static_cast<double>(particles) * neighbours > kParallelPairs;
}

// Set by the last probed pair loop: one of its threads ran less than kContendedShare of the loop's
// time (another process held its core).
inline std::atomic<bool> g_cores_contended{false};
inline constexpr double kContendedShare = 0.8;

// Whether a light per-particle loop over n particles pays a region now.
inline bool parallel_light_loop(std::int64_t n) {
  return n > kParallelParticleLoop && !g_cores_contended.load(std::memory_order_relaxed);
}

// The schedule of the pair loops written schedule(runtime): static (each thread the same particles
// every time, which keeps its caches: 3 % faster on the quiet machine, channel 110k) while the cores
// are free, chunks of kPairChunk handed out dynamically while one is contended.
inline void choose_pair_schedule() {
  if (g_cores_contended.load(std::memory_order_relaxed))
    omp_set_schedule(omp_sched_dynamic, kPairChunk);
  else
    omp_set_schedule(omp_sched_static, 0);
}

// Each thread of a parallel loop reports the CPU time it got over the wall time it spent in the loop
// (a thread that waits for its core gets about half); finish() records whether any got less than
// kContendedShare.
class ContentionProbe {
 public:
  class Thread {
   public:
    explicit Thread(ContentionProbe& probe) : probe_(probe), wall0_(Clock::now()), cpu0_(cpu_seconds()) {}
    // Inlined wherever used: the vector pair loop's files (fluid/pair_loop.hpp) must not emit a copy.
    [[gnu::always_inline]] ~Thread() {
      const double wall = std::chrono::duration<double>(Clock::now() - wall0_).count();
      if (wall < 1e-4) return;  // too short to tell
      const double share = (cpu_seconds() - cpu0_) / wall;
      double seen = probe_.least_.load(std::memory_order_relaxed);
      while (share < seen && !probe_.least_.compare_exchange_weak(seen, share, std::memory_order_relaxed)) {
      }
    }
    Thread(const Thread&) = delete;
    Thread& operator=(const Thread&) = delete;

   private:
    ContentionProbe& probe_;
    std::chrono::steady_clock::time_point wall0_;
    double cpu0_;
  };
  void finish(int threads) const {
    if (threads > 1) g_cores_contended.store(least_.load() < kContendedShare, std::memory_order_relaxed);
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  std::atomic<double> least_{1.0};
};

}  // namespace hemosph::fluid

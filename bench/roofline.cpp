// SPDX-License-Identifier: MIT
// What this machine allows the pair loop (the roofline of docs/performance.md): the memory
// bandwidth (a STREAM-style triad over arrays far larger than the caches) and the arithmetic rate
// of independent multiply-adds on L1-resident data, compiled for the baseline x86-64 the project
// builds for (SSE2) and, through GCC target attributes with a runtime CPU check, for AVX2 and
// AVX-512 (the runtime dispatch the throughput issue asks for, measured before it is used). Also
// the rate of scalar square roots with divisions (one of each per pair). Median of repeats.
//   bench_roofline [--repeats R] [--threads T ...]
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kL1 = 2048;  // doubles per thread: 16 KiB, inside L1

// x[i] = x[i] * m + a four times per load and store, kL1 independent chains: 8 flops per element
// and pass, the arithmetic rather than the L1 ports the limit (no FMA contraction: the project
// compiles ISO C++, which keeps multiply and add apart).
inline void mul_add_passes(double* x, int passes) {
  const double m = 0.999999, a = 1e-7;
  for (int p = 0; p < passes; ++p)
    for (int i = 0; i < kL1; ++i) {
      double v = x[i];
      v = v * m + a;
      v = v * m + a;
      v = v * m + a;
      x[i] = v * m + a;
    }
}
// y[i] = 1 / sqrt(x[i] + y[i]): one square root and one division per element and pass, compiled as
// the pair loop's are (errno kept: scalar instructions).
inline void sqrt_div_passes(double* x, double* y, int passes) {
  for (int p = 0; p < passes; ++p)
    for (int i = 0; i < kL1; ++i) y[i] = 1.0 / __builtin_sqrt(x[i] + y[i]);
}

void mul_add_base(double* x, int passes) { mul_add_passes(x, passes); }
__attribute__((target("avx2"))) void mul_add_avx2(double* x, int passes) { mul_add_passes(x, passes); }
__attribute__((target("avx512f"))) void mul_add_avx512(double* x, int passes) { mul_add_passes(x, passes); }
void sqrt_div_base(double* x, double* y, int passes) { sqrt_div_passes(x, y, passes); }

struct Isa {
  const char* name;
  bool available;
  void (*mul_add)(double*, int);
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Operations per second over all threads for f(thread's arrays), median of repeats.
template <class F>
double rate(int threads, int repeats, double ops_per_call, F&& f) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    double seconds = 0.0;
#pragma omp parallel num_threads(threads) reduction(max : seconds)
    {
      std::vector<double> x(kL1, 1.0), y(kL1, 1.0);
      f(x.data(), y.data());  // warm
#pragma omp barrier
      const auto t0 = Clock::now();
      f(x.data(), y.data());
      seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      if (x[0] == 42.0 && y[0] == 42.0) std::abort();  // keep the results alive
    }
    rates.push_back(threads * ops_per_call / seconds);
  }
  return median(rates);
}

double triad_bandwidth(int threads, int repeats) {
  const std::size_t n = std::size_t{1} << 23;  // 3 arrays of 64 MiB
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
  std::vector<double> rates;
  for (int r = 0; r <= repeats; ++r) {
    const auto t0 = Clock::now();
    const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::int64_t i = 0; i < ni; ++i) a[i] = b[i] + 3.0 * c[i];
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (r > 0) rates.push_back(3.0 * 8.0 * static_cast<double>(n) / s);  // the first touches the pages
  }
  volatile double sink = a[n / 2];  // the stores are used
  (void)sink;
  return median(rates);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  std::vector<int> threads;
  for (int k = 1; k < argc; ++k) {
    const std::string s = argv[k];
    if (s == "--repeats" && k + 1 < argc) {
      repeats = std::atoi(argv[++k]);
    } else if (s == "--threads") {
      while (k + 1 < argc && argv[k + 1][0] != '-') threads.push_back(std::atoi(argv[++k]));
    } else {
      fmt::print(stderr, "usage: bench_roofline [--repeats R] [--threads T ...]\n");
      return s == "--help" ? 0 : 2;
    }
  }
  if (threads.empty()) threads = {1, omp_get_num_procs()};
  __builtin_cpu_init();
  const Isa isas[] = {{"x86-64 (SSE2, the build)", true, mul_add_base},
                      {"AVX2", __builtin_cpu_supports("avx2") != 0, mul_add_avx2},
                      {"AVX-512", __builtin_cpu_supports("avx512f") != 0, mul_add_avx512}};
  const int passes = 5000;
  fmt::print("{:<26} {:>7} {:>16}\n", "instruction set", "threads", "mul+add GFLOP/s");
  for (const Isa& isa : isas) {
    if (!isa.available) {
      fmt::print("{:<26} not on this CPU\n", isa.name);
      continue;
    }
    for (int t : threads) {
      const double flops = rate(t, repeats, 8.0 * kL1 * passes, [&](double* x, double*) { isa.mul_add(x, passes); });
      fmt::print("{:<26} {:>7} {:>16.3g}\n", isa.name, t, 1e-9 * flops);
    }
  }
  for (int t : threads) {
    const double roots =
        rate(t, repeats, 1.0 * kL1 * passes / 10, [&](double* x, double* y) { sqrt_div_base(x, y, passes / 10); });
    fmt::print("square root + division (scalar, as in the pair loop), {} thread(s): {:.3g} per s\n", t, roots);
  }
  for (int t : threads)
    fmt::print("triad bandwidth, {} thread(s): {:.3g} GB/s\n", t, 1e-9 * triad_bandwidth(t, repeats));
}

// SPDX-License-Identifier: MIT
// Cost split of a coupled step, fluid / coupling / Bullet: one red blood cell (492 vertices) in a
// 12 um periodic box of fluid (13.3k particles, dp = 0.5 um), the scene of the cell coupling tests.
// Times each part of `steps` coupled steps, `repeats` times, and prints the median per step:
//   fluid     Solver::advance (neighbours, two rate evaluations, integration)
//   coupling  CouplingLayer::collect (marker forces in marker order, ledger) + publish
//   bullet    CouplingLayer::advance (node loads, membrane sub-steps in Bullet)
// Usage: bench_coupling [steps=50] [repeats=3] [substep_safety=1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <omp.h>

#include "tests/coupling/cell_in_box.hpp"

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 50;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const double safety = argc > 3 ? std::atof(argv[3]) : 1.0;
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  std::vector<double> fluid, coupling, bullet;
  int substeps = 0;
  std::size_t particles = 0;
  for (int r = 0; r < repeats; ++r) {
    auto box = hemosph::test::make_cell_box(hemosph::fluid::ViscosityModel::morris_1997, safety);
    auto& p = box->solver->particles();
    particles = p.n_real;
    double f = 0, c = 0, b = 0;
    for (int k = 0; k < steps; ++k) {
      const auto t0 = Clock::now();
      const double dt = box->solver->advance(1e9);
      const auto t1 = Clock::now();
      box->layer.collect(p);
      const auto t2 = Clock::now();
      box->layer.advance(box->solver->rates_time(), dt, p);
      const auto t3 = Clock::now();
      box->layer.publish(p);
      const auto t4 = Clock::now();
      f += seconds(t0, t1), c += seconds(t1, t2) + seconds(t3, t4), b += seconds(t2, t3);
    }
    substeps = box->cell->last_substeps();
    fluid.push_back(f / steps), coupling.push_back(c / steps), bullet.push_back(b / steps);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double F = median(fluid), C = median(coupling), B = median(bullet), T = F + C + B;
  std::printf(
      "coupled step, 1 cell (492 vertices, %d membrane sub-steps) + %zu particles, %d threads, median of %d x %d "
      "steps:\n",
      substeps, particles, omp_get_max_threads(), repeats, steps);
  std::printf("  fluid    %8.3f ms  %5.1f %%\n", 1e3 * F, 100 * F / T);
  std::printf("  coupling %8.3f ms  %5.1f %%\n", 1e3 * C, 100 * C / T);
  std::printf("  bullet   %8.3f ms  %5.1f %%\n", 1e3 * B, 100 * B / T);
  return 0;
}

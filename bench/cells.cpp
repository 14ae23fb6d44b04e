// SPDX-License-Identifier: MIT
// Cost of the red blood cell module (bodies/cells): one membrane step per cell at each mesh
// resolution (one thread), then populations of 20 and 100 cells of ~500 vertices with contact, on
// 1 and 2 threads (cells advance in parallel, one Bullet world each). Median of repeats.
//   build/bench/bench_cells [--repeats 5] [--steps 200]
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bodies/cells/cell_population.hpp"
#include "bodies/cells/evans_fung_1972.hpp"

namespace hb = hemosph::bodies;

namespace {

template <class F>
double median_seconds(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// One cell alone, one thread, at each mesh resolution (with and without membrane viscosity).
void single_cells(const hb::MembraneModel& model, int repeats, int steps) {
  fmt::print("one cell, one thread ({} steps, median of {}):\n", steps, repeats);
  fmt::print("{:>9} {:>10} {:>12} {:>14} {:>16}\n", "vertices", "dt (us)", "ms/step", "us/node-step",
             "ms/step eta_m on");
  omp_set_num_threads(1);
  for (int f : {5, 7, 10, 14}) {
    const hb::MembraneMesh mesh = hb::make_evans_fung_mesh(f);
    hb::RedBloodCell cell(mesh, model);
    const double dt = cell.stable_time_step();
    cell.load()[0] = Eigen::Vector3d(0.02, 0, 0);  // a small load so the shape keeps changing
    cell.load()[1] = Eigen::Vector3d(-0.02, 0, 0);
    const double t = median_seconds(repeats, [&] {
      for (int k = 0; k < steps; ++k) cell.step(dt);
    });
    hb::MembraneModel viscous = model;
    viscous.membrane_viscosity = 1e-6;
    hb::RedBloodCell vcell(mesh, viscous);
    vcell.load()[0] = Eigen::Vector3d(0.02, 0, 0);
    vcell.load()[1] = Eigen::Vector3d(-0.02, 0, 0);
    const int vsteps = std::max(10, steps / 10);
    const double tv = median_seconds(repeats, [&] {
      for (int k = 0; k < vsteps; ++k) vcell.step(dt);
    });
    fmt::print("{:>9} {:>10.3f} {:>12.4f} {:>14.4f} {:>16.3f}\n", mesh.vertices.size(), dt, 1e3 * t / steps,
               1e6 * t / steps / mesh.vertices.size(), 1e3 * tv / vsteps);
  }
}

// Populations with contact, on one and two threads.
void populations(const hb::MembraneModel& model, const hb::MembraneMesh& mesh, int repeats, int steps) {
  fmt::print("\npopulations of 492-vertex cells with contact (range 0.3 um), vessel R = 10 um, haematocrit 0.15:\n");
  fmt::print("{:>6} {:>8} {:>12} {:>12} {:>10} {:>14} {:>28}\n", "cells", "threads", "ms/step", "ms/cell-step",
             "speed-up", "contact pairs", "split gather/contact/cells %");
  for (int n : {20, 100}) {
    hb::Lumen lumen;
    lumen.radius = 10.0;
    lumen.length = n * mesh.volume() / (0.15 * 3.14159265 * 100.0);
    const auto placed = hb::place_cells(mesh, lumen, 0.15, 12345, 0.2);
    if (!placed.error.empty()) fmt::print("  {}\n", placed.error);
    double t1 = 0.0;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      hb::CellPopulation pop(mesh, model, placed.cells, hb::CellContact(0.3, 0.1));
      const double dt = pop.stable_time_step();
      for (int k = 0; k < 5; ++k) pop.step(dt);  // warm-up
      const int s = std::max(10, steps / 10);
      const auto before = pop.stage_seconds();
      const double t = median_seconds(repeats, [&] {
        for (int k = 0; k < s; ++k) pop.step(dt);
      });
      const auto& after = pop.stage_seconds();
      const double g = after.gather - before.gather, c = after.contact - before.contact, w = after.cells - before.cells;
      const double sum = g + c + w;
      if (threads == 1) t1 = t;
      fmt::print("{:>6} {:>8} {:>12.3f} {:>12.4f} {:>10.2f} {:>14} {:>12.0f}/{:.0f}/{:.0f}\n", pop.size(), threads,
                 1e3 * t / s, 1e3 * t / s / pop.size(), t1 / t, pop.contact_pairs(), 100 * g / sum, 100 * c / sum,
                 100 * w / sum);
    }
  }
}

// In the coupled solver the membrane sub-steps inside one fluid step with the fluid and contact
// forces held (coupling issue): the gather and contact stages are paid once per fluid step.
void sub_stepped(const hb::MembraneModel& model, const hb::MembraneMesh& mesh, int repeats, int steps) {
  hb::Lumen lumen;
  lumen.radius = 10.0;
  lumen.length = 100 * mesh.volume() / (0.15 * 3.14159265 * 100.0);
  const auto placed = hb::place_cells(mesh, lumen, 0.15, 12345, 0.2);
  omp_set_num_threads(2);
  hb::CellPopulation pop(mesh, model, placed.cells, hb::CellContact(0.3, 0.1));
  const double dt = pop.stable_time_step();
  const int sub = 5, s = std::max(4, steps / 50);
  pop.step(dt * sub, sub);
  const double t = median_seconds(repeats, [&] {
    for (int k = 0; k < s; ++k) pop.step(dt * sub, sub);
  });
  fmt::print("{:>6} {:>8} {:>12.3f} per membrane step with {} sub-steps per contact update\n", pop.size(), 2,
             1e3 * t / (s * sub), sub);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5, steps = 200;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
  }
  const hb::MembraneModel model;
  single_cells(model, repeats, steps);
  const hb::MembraneMesh mesh = hb::make_evans_fung_mesh(7);
  populations(model, mesh, repeats, steps);
  sub_stepped(model, mesh, repeats, steps);
  return 0;
}

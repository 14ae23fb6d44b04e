// SPDX-License-Identifier: MIT
// What a step costs each rank of a run across ranks (issue 22; the inputs of the scaling model in
// docs/scaling.md): per rank its particles and halo, the wall seconds of a step (median over
// repeats of a block of steps, the ranks synchronised around each block), the part of it spent in
// the exchange (halo refreshes, migration, reductions: waiting for a slower rank included), and the
// halo bytes and messages it sent per step. Without mpirun it runs the case on one process and
// prints its rate, the reference of the ratios.
//   [mpirun -np N] bench_rank_costs CASE.yaml [--steps S] [--warmup W] [--repeats R] [--set key=value]...
//     [--csv FILE]   (appends one row per rank: case, ranks, threads, rank, particles, halo, step_s,
//                     exchange_s, pack_s, halo_bytes, messages, refreshes; the last five per step)
//     [--frames DIR]  (also times writing one snapshot frame, median of the repeats, into DIR: every
//                      rank its own particles into one file collectively (parallel HDF5), and the
//                      former way, every particle gathered to rank 0 which writes the file alone)
#include <fmt/format.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/output/snapshot_writer.hpp"
#include "app/ranks/rank_group.hpp"
#include "app/scene.hpp"
#include "fluid/decomposition/mpi_slabs.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Row {  // one rank's costs, per step
  double particles = 0, halo = 0, step_s = 0, exchange_s = 0, pack_s = 0, bytes = 0, messages = 0, refreshes = 0;
  double frame_collective_s = 0, frame_gathered_s = 0;  // one snapshot frame (--frames)
};

// Seconds of f, median of `repeats`, the ranks synchronised around each.
template <class F>
double timed(int repeats, bool ranked, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    if (ranked) MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = std::chrono::steady_clock::now();
    f();
    if (ranked) MPI_Barrier(MPI_COMM_WORLD);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return median(t);
}

template <int D>
Row measure(const hemosph::app::CaseReader& reader, const hemosph::app::MpiSession& mpi, int steps, int warmup,
            int repeats, const std::string& frames) {
  auto scene = hemosph::app::build_scene<D>(reader);
  auto& solver = *scene->solver;
  std::shared_ptr<hemosph::fluid::MpiSlabs<D>> x;
  if (mpi.size() > 1) {
    x = std::make_shared<hemosph::fluid::MpiSlabs<D>>(MPI_COMM_WORLD, 0);
    solver.set_exchange(x);
  }
  solver.initialize();
  const auto sync = [&] {
    if (mpi.size() > 1) MPI_Barrier(MPI_COMM_WORLD);
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (int s = 0; s < warmup; ++s) solver.advance(inf);
  std::vector<double> step_s, exchange_s, pack_s, bytes, messages, refreshes;
  for (int r = 0; r < repeats; ++r) {
    const hemosph::fluid::ExchangeCounters c0 = x ? x->counters() : hemosph::fluid::ExchangeCounters{};
    sync();
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) solver.advance(inf);
    sync();
    step_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps);
    const hemosph::fluid::ExchangeCounters c1 = x ? x->counters() : hemosph::fluid::ExchangeCounters{};
    exchange_s.push_back((c1.seconds - c0.seconds) / steps);
    pack_s.push_back((c1.pack_seconds - c0.pack_seconds) / steps);
    bytes.push_back(static_cast<double>(c1.halo_bytes - c0.halo_bytes) / steps);
    messages.push_back(static_cast<double>(c1.halo_messages - c0.halo_messages) / steps);
    refreshes.push_back(static_cast<double>(c1.halo_refreshes - c0.halo_refreshes) / steps);
  }
  const auto& p = solver.particles();
  Row row{static_cast<double>(p.n_real),
          static_cast<double>(p.n_halo),
          median(step_s),
          median(exchange_s),
          median(pack_s),
          median(bytes),
          median(messages),
          median(refreshes)};
  if (!frames.empty()) {
    namespace fs = std::filesystem;
    const bool ranked = mpi.size() > 1;
    const std::string together = (fs::path(frames) / "collective").string();
    const std::string alone = (fs::path(frames) / "gathered").string();
    if (mpi.rank() == 0) fs::create_directories(together), fs::create_directories(alone);
    if (ranked) MPI_Barrier(MPI_COMM_WORLD);
    hemosph::app::SnapshotWriter collective(together, std::nullopt, ranked ? x->communicator() : MPI_COMM_NULL);
    row.frame_collective_s = timed(repeats, ranked, [&] { collective.write(p, solver.time(), solver.step_count()); });
    std::optional<hemosph::app::SnapshotWriter> serial;
    if (mpi.rank() == 0) serial.emplace(alone);
    hemosph::fluid::ParticleSet<D> all;
    row.frame_gathered_s = timed(repeats, ranked, [&] {
      if (ranked) hemosph::fluid::gather_particles(x->communicator(), p, all, 0);
      if (serial) serial->write(ranked ? all : p, solver.time(), solver.step_count());
    });
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hemosph::app;
  const MpiSession mpi;
  std::string file, csv;
  int steps = 20, warmup = 5, repeats = 3;
  std::string frames;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else if (a == "--warmup" && i + 1 < argc)
      warmup = std::atoi(argv[++i]);
    else if (a == "--repeats" && i + 1 < argc)
      repeats = std::atoi(argv[++i]);
    else if (a == "--set" && i + 1 < argc)
      sets.emplace_back(argv[++i]);
    else if (a == "--csv" && i + 1 < argc)
      csv = argv[++i];
    else if (a == "--frames" && i + 1 < argc)
      frames = argv[++i];
    else
      file = a;
  }
  if (file.empty() || steps < 1 || repeats < 1) {
    if (mpi.rank() == 0)
      fmt::print(stderr,
                 "usage: [mpirun -np N] bench_rank_costs CASE.yaml [--steps S] [--warmup W] [--repeats R] "
                 "[--set k=v]... [--csv FILE] [--frames DIR]\n");
    return 2;
  }
  Row row;
  try {
    const CaseReader reader(file, sets);
    row = with_dimension(reader.dimension(),
                         [&]<int D>() { return measure<D>(reader, mpi, steps, warmup, repeats, frames); });
  } catch (const std::exception& e) {
    fmt::print(stderr, "rank {}: {}\n", mpi.rank(), e.what());
    if (mpi.active()) MPI_Abort(MPI_COMM_WORLD, 2);
    return 2;
  }
  std::vector<Row> rows(static_cast<std::size_t>(mpi.size()));
  if (mpi.size() > 1)
    MPI_Gather(&row, sizeof(Row), MPI_BYTE, rows.data(), sizeof(Row), MPI_BYTE, 0, MPI_COMM_WORLD);
  else
    rows[0] = row;
  if (mpi.rank() != 0) return 0;
  fmt::print("{} on {} rank(s) x {} thread(s), {} repeats of {} steps (after {}):\n", file, mpi.size(),
             omp_get_max_threads(), repeats, steps, warmup);
  fmt::print("{:>4} {:>10} {:>8} {:>12} {:>12} {:>8} {:>12} {:>12} {:>9} {:>9}\n", "rank", "particles", "halo",
             "step s", "exchange s", "share", "of it pack s", "halo B/step", "msg/step", "refr/step");
  double total = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& w = rows[r];
    total += w.particles;
    fmt::print("{:>4} {:>10.0f} {:>8.0f} {:>12.4g} {:>12.4g} {:>7.1f}% {:>12.4g} {:>12.4g} {:>9.3g} {:>9.3g}\n", r,
               w.particles, w.halo, w.step_s, w.exchange_s, 100.0 * w.exchange_s / w.step_s, w.pack_s, w.bytes,
               w.messages, w.refreshes);
  }
  fmt::print("particle-steps/s over all ranks: {:.4g}\n", total / rows[0].step_s);
  if (!frames.empty())
    fmt::print(
        "one snapshot frame of {:.0f} particles: {:.4g} s written by every rank together, {:.4g} s gathered to "
        "rank 0 and written there ({:.3g}x)\n",
        total, rows[0].frame_collective_s, rows[0].frame_gathered_s,
        rows[0].frame_gathered_s / rows[0].frame_collective_s);
  if (!csv.empty()) {
    std::FILE* f = std::fopen(csv.c_str(), "a");
    if (!f) {
      fmt::print(stderr, "cannot append to {}\n", csv);
      return 4;
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const Row& w = rows[r];
      fmt::print(f, "{},{},{},{},{:.0f},{:.0f},{:.6g},{:.6g},{:.6g},{:.6g},{:.4g},{:.4g}\n", file, mpi.size(),
                 omp_get_max_threads(), r, w.particles, w.halo, w.step_s, w.exchange_s, w.pack_s, w.bytes, w.messages,
                 w.refreshes);
    }
    std::fclose(f);
  }
  return 0;
}

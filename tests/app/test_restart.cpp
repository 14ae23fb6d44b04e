// SPDX-License-Identifier: MIT
// Checkpoint and restart: a run to 2T, and a run to T continued from its checkpoint to 2T, end in
// the same state bit for bit (same thread count: the checkpoint carries the cell grid, so every sum
// runs in the same order) and write the same probe rows, for a 2D cavity with a sliding lid, the
// same with implicit viscosity, the quick 75 % stenosis (vessel probes, flow-rate controller), red
// blood cells in the quick 75 % capillary stenosis, and a
// porous matrix carrying a diffusing solute.
// Broken checkpoints are refused with a message naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/case/case_record.hpp"
#include "app/case/reader.hpp"
#include "app/output/checkpoint.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  auto d = fs::temp_directory_path() / "hemosph_test_restart" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Final {
  std::vector<double> state;               // position, velocity, density in id order
  std::string probes;                      // probes.csv without its comment line
  std::string frame_times;                 // the <Time> lines of snapshots.xdmf and cells.xdmf
  std::map<std::string, std::string> csv;  // every CSV of the folder, without comment lines
  std::string observers;                   // the observers' parts of summary.json (cells, vessel, suspension)
};

std::string time_lines(const fs::path& xdmf) {
  std::ifstream in(xdmf);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.find("<Time Value=") != std::string::npos) out += line + "\n";
  return out;
}

template <int D>
Final run(const std::string& case_file, std::vector<std::string> sets, double end, const fs::path& dir,
          const std::string& restart = "") {
  sets.push_back("time.end=" + std::to_string(end) + " s");
  const CaseReader r(case_file, sets);
  auto scene = build_scene<D>(r);
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.progress = false;
  opt.restart = restart;
  std::ostringstream log;
  opt.log = &log;
  const auto o = run_scene<D>(*scene, opt);
  EXPECT_TRUE(o.completed) << o.error;
  Final f;
  const auto& p = scene->solver->particles();
  // Particles in id order (open boundaries create and remove them: ids are unique, not 0..n-1).
  std::vector<std::size_t> row(p.n_real);
  for (std::size_t i = 0; i < p.n_real; ++i) row[i] = i;
  std::sort(row.begin(), row.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (std::size_t k = 0; k < p.n_real; ++k) {
    f.state.push_back(static_cast<double>(p.id[row[k]]));
    const std::size_t i = row[k];
    for (int a = 0; a < D; ++a) f.state.push_back(p.position[i][a]);
    for (int a = 0; a < D; ++a) f.state.push_back(p.velocity[i][a]);
    f.state.push_back(p.density[i]);
    if (p.solute.active()) f.state.push_back(p.solute[i]);
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    std::ifstream in(e.path());
    std::string& text = f.csv[e.path().filename().string()];
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') text += line + "\n";
  }
  f.probes = f.csv["probes.csv"];
  std::ifstream summary(dir / "summary.json");
  const auto j = nlohmann::json::parse(summary);
  for (const char* part : {"cells", "vessel", "suspension", "cell_inflow"})
    if (j.contains(part)) f.observers += std::string(part) + ": " + j[part].dump() + "\n";
  f.frame_times = "snapshots:\n" + time_lines(dir / "snapshots.xdmf") + "cells:\n" + time_lines(dir / "cells.xdmf");
  return f;
}

template <int D>
void expect_restart_is_exact(const std::string& case_file, const std::vector<std::string>& sets, double T) {
  const Final straight = run<D>(case_file, sets, 2.0 * T, scratch("straight"));
  const fs::path dir = scratch("restarted");
  (void)run<D>(case_file, sets, T, dir);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.h5"));
  const Final restarted = run<D>(case_file, sets, 2.0 * T, dir, (dir / "checkpoint.h5").string());
  ASSERT_EQ(straight.state.size(), restarted.state.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < straight.state.size(); ++k) differ += straight.state[k] != restarted.state[k];
  EXPECT_EQ(differ, 0u) << "values differing after the restart";
  EXPECT_EQ(straight.probes, restarted.probes);
  // One continued set of files (issue 24 item 4): the frames of the straight run, and no second file;
  // every CSV (vessel, wall profile, cells, traffic, suspension, drug crossing) row for row.
  EXPECT_EQ(straight.frame_times, restarted.frame_times);
  for (const auto& [name, text] : straight.csv) EXPECT_EQ(text, restarted.csv.at(name)) << name;
  // The observers' summaries, built from their checkpointed states (peaks, congestion statistics).
  EXPECT_EQ(straight.observers, restarted.observers);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find("_from_step_"), std::string::npos) << e.path();
}

const std::string kCases = HEMOSPH_SOURCE_DIR "/cases/";

}  // namespace

// A checkpoint written before a key existed lacks it: the same physics while the case leaves that
// key at its schema default, other physics (named) once it does not.
TEST(Restart, AKeyNewerThanTheCheckpointCountsAtItsDefault) {
  const CaseRecord saved{"", {{"time.cfl_acoustic", "0.40000000000000002"}}, {}};
  CaseRecord now{"", {{"time.cfl_acoustic", "0.40000000000000002"}, {"time.cfl_advection", "0.25"}}, {}};
  EXPECT_TRUE(physics_differences(saved, now).empty());
  now.keys[1].second = "0.29999999999999999";
  const auto d = physics_differences(saved, now);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("time.cfl_advection: (absent) in the checkpoint"), std::string::npos) << d[0];
}

TEST(Restart, CavityContinuesBitForBit) {
  expect_restart_is_exact<2>(kCases + "examples/lid_driven_cavity_2d.yaml",
                             {"particles.spacing=40 um", "output.interval=1 ms", "output.probe_interval=0.25 ms"},
                             4e-3);
}

TEST(Restart, ImplicitViscosityContinuesBitForBit) {
  expect_restart_is_exact<2>(kCases + "examples/lid_driven_cavity_2d.yaml",
                             {"particles.spacing=40 um", "methods.implicit_viscosity=true", "output.interval=1 ms",
                              "output.probe_interval=0.25 ms"},
                             4e-3);
}

TEST(Restart, PairsOnceContinuesBitForBit) {
  // Each pair once: the restored lists rebuild the same slabs from the listed positions, so every
  // particle receives its shares in the same order.
  expect_restart_is_exact<2>(kCases + "examples/lid_driven_cavity_2d.yaml",
                             {"particles.spacing=40 um", "methods.pairs=once", "methods.wall_model=dynamic",
                              "output.interval=1 ms", "output.probe_interval=0.25 ms"},
                             4e-3);
}

TEST(Restart, OpenChannelContinuesBitForBit) {
  // Inlet and outlet buffers: particles are created and removed on the way (about 10 cross each
  // plane by T), so the checkpoint carries a particle count of its own, the buffers' ledger and the
  // next id; the ids compared above are the same set.
  // (The sound speed of the example's accuracy rule, 0.9 m/s, is not what this tests: the slower
  // 0.18 m/s of its drop keeps the test at a fifth of the steps.)
  expect_restart_is_exact<2>(kCases + "examples/open_channel_2d.yaml",
                             {"output.interval=0.05 s", "output.probe_interval=0.01 s", "fluid.sound_speed=0.18 m/s"},
                             0.1);
}

TEST(Restart, NonReflectingOutletContinuesBitForBit) {
  // The non-reflecting outlet's level and plane speed are state: the checkpoint carries them. (The
  // open Poiseuille channel: the outlet refuses a reversing inflow such as the heartbeat example's;
  // at 1 mm/s some 160 particles cross each plane by T, 324 by 2 T.)
  // A validation case does not restart (its monitor accumulates): a copy without the section.
  std::ifstream in(kCases + "validation/poiseuille_open_2d.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string yaml = text.str();
  const fs::path plain = scratch("plain_case") / "poiseuille_open_2d.yaml";
  fs::create_directories(plain.parent_path());
  std::ofstream(plain) << yaml.substr(0, yaml.find("\nvalidation:"));
  expect_restart_is_exact<2>(
      plain.string(),
      {"open_boundaries.outlet.non_reflecting=true", "output.interval=0.05 s", "output.probe_interval=0.01 s"}, 0.1);
}

TEST(Restart, IncompressibleContinuesBitForBit) {
  // isph: the pressure is state (the incremental projection continues from it) and the checkpoint
  // keeps it. The cavity at Re = 1 (lid 1 mm/s): isph is for creeping flow (docs/isph.md).
  expect_restart_is_exact<2>(kCases + "examples/lid_driven_cavity_2d.yaml",
                             {"particles.spacing=40 um", "methods.integrator=isph", "methods.wall_model=dynamic",
                              "methods.implicit_viscosity=true", "methods.shifting=lind_2012",
                              "walls[3].velocity=[1 mm/s, 0]", "output.interval=1 ms", "output.probe_interval=0.25 ms"},
                             4e-3);
}

TEST(Restart, StenosisContinuesBitForBit) {
  expect_restart_is_exact<3>(kCases + "vessels/stenosis_75_quick.yaml",
                             {"output.interval=0.02 ms", "output.probe_interval=0.01 ms"}, 4e-5);
}

TEST(Restart, CellsInAStenosisContinueBitForBit) {
  // Three Bullet cells: the checkpoint carries every membrane node's position and velocity, and
  // cells.csv continues; the markers (in the state compared) are the membrane vertices.
  expect_restart_is_exact<3>(kCases + "vessels/stenosis_75_cells_quick.yaml",
                             {"output.interval=0.02 ms", "output.probe_interval=0.01 ms"}, 4e-5);
}

TEST(Restart, CellsThroughAnInletContinueBitForBit) {
  // cells.inflow: the first cell entered at the first step (fluid removed, the pool parked past the
  // outlet); the checkpoint carries the cells' modes, the conveyor and the counters, and
  // cell_inflow.csv continues row for row.
  expect_restart_is_exact<3>(kCases + "cells/rbc_capillary_inflow.yaml",
                             {"vessel.length=12 um", "output.interval=0.02 ms", "output.probe_interval=0.01 ms"}, 4e-5);
}

TEST(Restart, ImmersedCellContinuesBitForBit) {
  // An immersed-boundary cell under isph (no markers): the checkpoint carries the nodes and the
  // pressure; the spread, the weights and the node drag are recomputed from them, and cells.csv
  // continues row for row.
  expect_restart_is_exact<3>(
      kCases + "cells/rbc_capillary_isph.yaml",
      {"particles.spacing=0.8um", "cell.vertices=252", "output.interval=0.02 ms", "output.probe_interval=0.01 ms"},
      4e-5);
}

TEST(Restart, PorousMatrixWithSoluteContinuesBitForBit) {
  // Obstacle grains (one body) and a diffusing solute: the solute is part of the checkpointed state.
  const fs::path dir = fs::temp_directory_path() / "hemosph_test_restart" / "porous_case";
  fs::create_directories(dir);
  const fs::path file = dir / "porous_solute.yaml";
  std::ofstream(file) << R"(dimension: 2
domain: {min: [0 mm, 0 mm], max: [0.8 mm, 0.8 mm], periodic: [x, y]}
porous_matrix: {porosity: 0.5, grain_radius: 80 um, gap: 30 um, seed: 3}
particles: {spacing: 10 um, smoothing_ratio: 1.0, kernel: quintic}
fluid: {density: 1000 kg/m^3, kinematic_viscosity: 1.0e-6 m^2/s}
body_force: {mean: [1.0e-4 m/s^2, 0]}
solute: {diffusivity: 1e-8 m^2/s, initial: 42.67 mol/m^3, region: {min: [0 mm, 0 mm], max: [0.4 mm, 0.8 mm]}}
output: {interval: 0.2 ms, probe_interval: 0.1 ms}
time: {end: 1 ms}
)";
  expect_restart_is_exact<2>(file.string(), {}, 1e-3);
}

TEST(Restart, BrokenCheckpointsAreRefused) {
  const fs::path dir = scratch("broken");
  const std::string case_file = kCases + "examples/lid_driven_cavity_2d.yaml";
  (void)run<2>(case_file, {"particles.spacing=40 um", "output.interval=0.5 ms"}, 1e-3, dir);
  (void)run<2>(case_file, {"particles.spacing=40 um", "output.interval=0.5 ms"}, 2e-3, dir,
               (dir / "checkpoint.h5").string());
  auto message = [&](const fs::path& file) {
    const CaseReader r(case_file, {"particles.spacing=40 um"});
    auto scene = build_scene<2>(r);
    typename hemosph::fluid::Solver<2>::Grid grid;
    try {
      read_checkpoint(file.string(), *scene, grid);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // Truncated: half of a valid checkpoint.
  const auto size = fs::file_size(dir / "checkpoint.h5");
  fs::copy_file(dir / "checkpoint.h5", dir / "truncated.h5");
  fs::resize_file(dir / "truncated.h5", size / 2);
  EXPECT_NE(message(dir / "truncated.h5").find("truncated.h5"), std::string::npos) << message(dir / "truncated.h5");
  EXPECT_EQ(message(dir / "truncated.h5").find("accepted"), std::string::npos);
  // Foreign: an HDF5 file that is not a checkpoint (the snapshots), and a text file.
  EXPECT_NE(message(dir / "snapshots.h5").find("not a hemosph checkpoint"), std::string::npos)
      << message(dir / "snapshots.h5");
  EXPECT_NE(message(dir / "probes.csv").find("not an HDF5 file"), std::string::npos) << message(dir / "probes.csv");
  EXPECT_NE(message(dir / "missing.h5").find("not found"), std::string::npos);
  // Another case: other particle count.
  {
    const CaseReader r(case_file, {"particles.spacing=50 um"});
    auto scene = build_scene<2>(r);
    typename hemosph::fluid::Solver<2>::Grid grid;
    EXPECT_THROW(read_checkpoint((dir / "checkpoint.h5").string(), *scene, grid), std::runtime_error);
  }
  // The previous checkpoint is kept beside the newest.
  EXPECT_TRUE(fs::exists(dir / "checkpoint.prev.h5"));
  EXPECT_TRUE(fs::exists(dir / "checkpoint.h5"));
}

// Issue 24 item 2: a checkpoint records its case's keys after the overrides; a restart with other
// physics is refused naming each key that differs, and only the keys that cannot change what was
// computed (end time, output schedule, checks) may change.
TEST(Restart, ACheckpointOfOtherPhysicsIsRefusedNamingTheKeys) {
  const fs::path dir = scratch("foreign");
  const std::string case_file = kCases + "examples/lid_driven_cavity_2d.yaml";
  const std::vector<std::string> base = {"particles.spacing=40 um", "output.interval=0.5 ms"};
  (void)run<2>(case_file, base, 1e-3, dir);
  auto message = [&](std::vector<std::string> sets) {
    sets.insert(sets.begin(), base.begin(), base.end());
    const CaseReader r(case_file, sets);
    auto scene = build_scene<2>(r);
    typename hemosph::fluid::Solver<2>::Grid grid;
    try {
      read_checkpoint((dir / "checkpoint.h5").string(), *scene, grid);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string integrator = message({"methods.integrator=verlet", "time.cfl_acoustic=0.2"});
  EXPECT_NE(integrator.find("2 keys differ"), std::string::npos) << integrator;
  EXPECT_NE(integrator.find("methods.integrator: symplectic in the checkpoint, verlet now"), std::string::npos)
      << integrator;
  EXPECT_NE(integrator.find("time.cfl_acoustic: 0.40000000000000002 in the checkpoint, 0.20000000000000001 now"),
            std::string::npos)
      << integrator;
  EXPECT_NE(integrator.find("--set particles.spacing=40 um --set output.interval=0.5 ms"), std::string::npos)
      << integrator;
  // The same physics written in other units is the same physics.
  EXPECT_EQ(message({"particles.spacing=0.04 mm"}), "accepted");
  const std::string viscosity = message({"fluid.kinematic_viscosity=2e-6 m^2/s"});
  EXPECT_NE(viscosity.find("fluid.kinematic_viscosity"), std::string::npos) << viscosity;
  // What may change: the end, the output schedule and the checks.
  EXPECT_EQ(message({"time.end=5 ms", "output.interval=0.25 ms", "output.probe_interval=0.1 ms",
                     "checks.density_band=0.1", "time.max_steps=100000"}),
            "accepted");
}

// A restart with a new probe interval continues at the multiples of the new interval.
TEST(Restart, ANewProbeIntervalContinuesOnItsOwnMultiples) {
  const fs::path dir = scratch("new_interval");
  const std::string case_file = kCases + "examples/lid_driven_cavity_2d.yaml";
  (void)run<2>(case_file, {"particles.spacing=40 um", "output.interval=1 ms", "output.probe_interval=0.5 ms"}, 2e-3,
               dir);
  const Final f = run<2>(case_file, {"particles.spacing=40 um", "output.interval=1 ms", "output.probe_interval=0.2 ms"},
                         3e-3, dir, (dir / "checkpoint.h5").string());
  std::vector<double> times;
  std::istringstream rows(f.probes);
  std::string header;
  std::getline(rows, header);
  for (std::string line; std::getline(rows, line);) times.push_back(std::stod(line.substr(0, line.find(','))));
  // 0, 0.5, ..., 2 ms on the old schedule (5 rows), then 2.2, ..., 3 ms on the new one (5 rows);
  // times are stepped onto exactly, within the loop's landing tolerance (1e-9 of the end).
  ASSERT_EQ(times.size(), 10u) << f.probes;
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(times[k], 0.5e-3 * static_cast<double>(k), 1e-12);
  for (std::size_t k = 5; k < 10; ++k) EXPECT_NEAR(times[k], 2e-3 + 0.2e-3 * static_cast<double>(k - 4), 1e-12);
}

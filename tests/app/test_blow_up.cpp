// SPDX-License-Identifier: MIT
// Blow-up detection: a run that goes wrong stops with a message saying what, when and where, keeps
// what it wrote (probes, frames, summary) and its last good checkpoint, which loads. Cases: a sound
// speed far too low for the flow (density band), fluid falling out of a box without a floor (a
// particle leaving the domain), and a step limit collapsing (checks.dt_floor).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/output/checkpoint.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;
namespace fs = std::filesystem;

namespace {

const std::string kCavity = HEMOSPH_SOURCE_DIR "/cases/examples/lid_driven_cavity_2d.yaml";

RunOutcome run_2d(const CaseReader& r, const fs::path& dir) {
  fs::remove_all(dir);
  auto scene = build_scene<2>(r);
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  return run_scene<2>(*scene, opt);
}

fs::path scratch() {
  return fs::temp_directory_path() / "hemosph_test_blow_up" /
         ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// What a stopped run must leave: probe rows, a summary that says stopped with the error, frames.
void expect_kept(const fs::path& dir, const std::string& error) {
  std::ifstream probes(dir / "probes.csv");
  int rows = 0;
  for (std::string line; std::getline(probes, line);) rows += !line.empty() && line[0] != '#';
  EXPECT_GE(rows, 2) << "probe header and at least the first row";
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "stopped");
  EXPECT_EQ(j["error"], error);
  EXPECT_TRUE(fs::exists(dir / "snapshots.h5"));
}

}  // namespace

TEST(BlowUp, SoundSpeedTooLowStopsAtTheDensityBandWithTheLastGoodCheckpoint) {
  // The lid moves at 0.1 m/s; c0 = 5 mm/s is Mach 20: the fluid piles up against the side wall.
  const CaseReader r(kCavity, {"particles.spacing=40 um", "fluid.sound_speed=5 mm/s", "time.end=50 ms",
                               "output.interval=1 ms", "output.checkpoint_steps=3"});
  const auto o = run_2d(r, scratch());
  ASSERT_FALSE(o.completed);
  ASSERT_GT(o.steps, 3u) << "stopped before the first checkpoint: " << o.error;
  EXPECT_NE(o.error.find("outside rho0"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("checks.density_band"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("particle id"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("Mach"), std::string::npos) << o.error;
  expect_kept(scratch(), o.error);
  // The last checkpoint is one of the good states before the stop, and it loads.
  auto scene = build_scene<2>(r);
  typename hemosph::fluid::Solver<2>::Grid grid;
  EXPECT_NO_THROW(read_checkpoint((scratch() / "checkpoint.h5").string(), *scene, grid));
  EXPECT_LT(scene->solver->time(), o.simulated_time);
}

TEST(BlowUp, FluidFallingThroughAMissingFloorIsLocated) {
  const CaseReader r = CaseReader::from_string(
      "name: no_floor\ndimension: 2\ndomain: {min: [0, 0], max: [0.1 m, 0.1 m]}\nparticles: {spacing: 5 mm}\n"
      "fluid: {region: {min: [0, 0.05 m], max: [0.05 m, 0.1 m]}}\ngravity: [0, -9.81 m/s^2]\n"
      "walls: [{side: x_min}, {side: x_max}]\nmethods: {viscosity: artificial, artificial_alpha: 0.1}\n"
      "time: {end: 1 s}\noutput: {interval: 0.05 s}\n",
      (scratch().string() + ".yaml"));
  const auto o = run_2d(r, scratch());
  ASSERT_FALSE(o.completed);
  EXPECT_NE(o.error.find("left the domain through the y_min side"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("fluid particle id"), std::string::npos) << o.error;
  // Free fall from 5 cm below the top half: out after about sqrt(2 * 0.05 / 9.81) = 0.10 s.
  EXPECT_GT(o.simulated_time, 0.05);
  EXPECT_LT(o.simulated_time, 0.2);
  expect_kept(scratch(), o.error);
}

TEST(BlowUp, CollapsingStepLimitStops) {
  const CaseReader r(kCavity,
                     {"particles.spacing=40 um", "time.end=2 ms", "output.interval=1 ms", "checks.dt_floor=0.99"});
  const auto o = run_2d(r, scratch());
  ASSERT_FALSE(o.completed);
  EXPECT_NE(o.error.find("time step collapsed"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("acoustic limit"), std::string::npos) << o.error;
  expect_kept(scratch(), o.error);
}

TEST(BlowUp, AnOutputThatCannotBeWrittenStopsTheRunAndSaysWhich) {
  // probes.csv on a full disk: /dev/full takes the open and fails every write.
  const fs::path dir = scratch();
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "probes.csv");
  auto scene =
      build_scene<2>(CaseReader(kCavity, {"particles.spacing=40 um", "time.end=2 ms", "output.interval=1 ms"}));
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  const auto o = run_scene<2>(*scene, opt);
  EXPECT_FALSE(o.completed);
  EXPECT_EQ(o.failure, hemosph::app::ExitStatus::output_failed);
  EXPECT_NE(o.error.find("probes.csv"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("could not be written"), std::string::npos) << o.error;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "stopped");
  EXPECT_TRUE(fs::exists(dir / "snapshots.h5"));
}

TEST(BlowUp, FluidThroughAVesselWallIsLocated) {
  // One fluid particle of the quick 75 % stenosis put among the wall particles, 1.5 spacings
  // outside the wall surface of the straight part: the first step reports it.
  const CaseReader r(HEMOSPH_SOURCE_DIR "/cases/vessels/stenosis_75_quick.yaml",
                     {"time.end=0.1 ms", "output.interval=0.05 ms"});
  auto scene = build_scene<3>(r);
  auto& p = scene->solver->particles();
  const double dp = scene->solver->model().dp, R0 = scene->layout.vessel->radius;
  std::size_t moved = 0;
  while (!p.is_fluid(moved)) ++moved;
  p.position[moved] = hemosph::fluid::Vec<3>(0.5 * dp, R0 + 1.5 * dp, 0.0);
  RunOptions opt;
  opt.out_dir = scratch().string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  const auto o = run_scene<3>(*scene, opt);
  ASSERT_FALSE(o.completed);
  EXPECT_NE(o.error.find("penetrated the vessel wall"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("fluid particle id " + std::to_string(moved)), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("step 1"), std::string::npos) << o.error;
}

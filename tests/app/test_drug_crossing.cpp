// SPDX-License-Identifier: MIT
// The needle and the depth-plane counts (solute.needle, solute.depth_plane): drug particles are
// the fluid particles inside the needle's triangle at the start (as many as its area holds), none
// is below the plane at the start, and under a downward flow the count and the concentration it
// means (dose shared by the drug particles over the volume below) grow; drug_crossing.csv holds a
// row per probe.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;
namespace fs = std::filesystem;

TEST(DrugCrossing, NeedleParticlesAndCountsBelowThePlane) {
  const fs::path dir = fs::temp_directory_path() / "hemosph_test_drug_crossing";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "needle.yaml";
  // A needle 200 um long, 100 um base, tip at y = -0.2 mm; plane at -0.25 mm; fluid pushed down
  // uniformly (periodic box, no matrix): the whole fluid accelerates, g t^2 / 2 = 0.1 mm by the end,
  // so the needle's lower half crosses the plane and nothing wraps around the periodic box.
  std::ofstream(file) << R"(dimension: 2
domain: {min: [-0.2 mm, -0.6 mm], max: [0.2 mm, 0 mm], periodic: [x, y]}
particles: {spacing: 10 um, smoothing_ratio: 1.0, kernel: quintic}
fluid: {density: 999 kg/m^3, dynamic_viscosity: 1 mPa*s, sound_speed: 0.02 m/s}
body_force: {mean: [0, -0.014 m/s^2]}
methods: {implicit_viscosity: true}
solute:
  diffusivity: 1.38e-8 m^2/s
  initial: 42.67 mol/m^3
  needle: {tip: [0 mm, -0.2 mm], length: 200 um, base_diameter: 100 um}
  depth_plane: -0.25 mm
  dose: 1e-10 mol
  effective_concentration: 1e-6 mol/m^3
time: {end: 0.12 s}
output: {interval: 0.04 s, probe_interval: 0.01 s}
)";
  const CaseReader r(file.string());
  auto s = build_scene<2>(r);
  ASSERT_TRUE(s->solute.has_value());
  // Triangle area 0.5 * 100 um * 200 um = 1e-8 m^2 = 100 lattice cells of 10 um.
  EXPECT_NEAR(static_cast<double>(s->solute->drug_count), 100.0, 15.0);
  RunOptions opt;
  opt.out_dir = (dir / "run").string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  const auto o = run_scene<2>(*s, opt);
  ASSERT_TRUE(o.completed) << o.error;
  std::ifstream csv(dir / "run" / "drug_crossing.csv");
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(csv, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
    rows.push_back(v);
  }
  ASSERT_GE(rows.size(), 12u);      // t = 0 and every 10 ms
  EXPECT_EQ(rows.front()[1], 0.0);  // none below the plane at the start
  EXPECT_GT(rows.back()[1], 0.0);   // the flow carried the tip below the plane (6 at the end, measured)
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_GE(rows[k][1], rows[k - 1][1]);  // a rigid descent: never fewer
  // Concentration = fraction * dose / V_below, V_below = 0.35 mm x 0.4 mm (per metre of depth).
  const double expected = rows.back()[2] * 1e-10 / (0.35e-3 * 0.4e-3);
  EXPECT_NEAR(rows.back()[3], expected, 1e-5 * expected);  // the CSV carries 6 significant digits
}

// SPDX-License-Identifier: MIT
// The study's quick stenosis cases (cases/vessels/stenosis_{25,75}_quick.yaml, 3D, R0/5, 2 ms at peak
// forcing, the same 2 mm/s mean flow): they run, the flow-rate target holds, and the wall pressure
// along the vessel carries the pressure drop the lubrication estimate gives for the measured flow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"
#include "app/validation/lubrication.hpp"

using namespace hemosph;

namespace {

// The last row of a CSV written by the vessel probes, by column name.
std::map<std::string, double> last_row(const std::string& path) {
  std::ifstream in(path);
  std::string line, header, last;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty())
      header = line;
    else
      last = line;
  }
  std::map<std::string, double> row;
  std::stringstream h(header), v(last);
  for (std::string name, value; std::getline(h, name, ',') && std::getline(v, value, ',');)
    row[name] = std::stod(value);
  return row;
}

struct Result {
  double flow_rate, peak_above_outlet, expected_drop, target;
};

Result run_case(const std::string& name) {
  const std::string file = HEMOSPH_SOURCE_DIR "/cases/vessels/" + name + ".yaml";
  const app::CaseReader reader(file);
  auto scene = app::build_scene<3>(reader);
  const auto v = *scene->layout.vessel;
  const double mu = scene->scales.kinematic_viscosity * scene->solver->model().rho0;
  const double target = *scene->run.target_flow_rate;
  app::RunOptions opt;
  opt.out_dir = (std::filesystem::temp_directory_path() / "hemosph_test_vessels" / name).string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  const auto outcome = app::run_scene<3>(*scene, opt);
  EXPECT_TRUE(outcome.completed) << outcome.error;
  const auto row = last_row(opt.out_dir + "/vessel.csv");
  // The outlet is the last axial bin's centre; the peak sits in the first bin, at its centre.
  const double dx = v.length / scene->run.axial_bins;
  const double from = row.at("peak_wall_pressure_x_m"), to = v.length - 0.5 * dx, n = 4000;
  double resistance = 0.0;
  for (int k = 0; k < n; ++k)
    resistance += app::lubrication::resistance(v.R(from + (k + 0.5) * (to - from) / n), mu, true);
  resistance *= (to - from) / n;
  // The outlet bin's mean pressure is held at the reference pressure by the probes.
  return {row.at("flow_rate"), row.at("peak_wall_pressure_Pa") - *scene->run.reference_pressure,
          resistance * row.at("flow_rate"), target * 1.5};  // at peak forcing the target is 1.5x the mean (+50 %)
}

}  // namespace

TEST(Vessels, StenosisQuickCasesCarryTheLubricationPressureDrop) {
  const Result r25 = run_case("stenosis_25_quick"), r75 = run_case("stenosis_75_quick");
  for (const auto& [name, r] : {std::pair{"25 %", r25}, std::pair{"75 %", r75}}) {
    std::printf("  %s: Q = %.4g (target %.4g), peak wall pressure %.4g Pa above the outlet, lubrication %.4g Pa\n",
                name, r.flow_rate, r.target, r.peak_above_outlet, r.expected_drop);
    // The controller starts at t = R0^2/nu = 0.34 ms from a lubrication feed-forward that is 14 % off
    // at R0/5 (the 75 % throat holds 2.5 particles); by 2 ms it is within 4 % (measured 0.03 % and 3.7 %).
    EXPECT_NEAR(r.flow_rate / r.target, 1.0, 0.05) << name;
    // At R0/5 the measured drop is 4.7 % (25 %) and 4.5 % (75 %) under the estimate; 15 % leaves room for
    // the resolution while a missing mean-gradient term or a wrong reference would be off by 100 %.
    EXPECT_NEAR(r.peak_above_outlet / r.expected_drop, 1.0, 0.15) << name;
  }
  EXPECT_GT(r75.peak_above_outlet, 2.0 * r25.peak_above_outlet);
}

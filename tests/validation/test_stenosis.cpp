// SPDX-License-Identifier: MIT
// Stenosis geometry and the lubrication estimate: the cosine profile matches the published
// geometry (stenosis_varghese2007_geometry.csv is for s0 = 0.25), the excess-pressure integral
// reproduces the published lubrication column of stenosis_pressure_drop_estimates.csv, and the quick
// channel cases stay within 5 % of the estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/validate.hpp"
#include "app/validation/lubrication.hpp"

using namespace hemosph;

namespace {
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::vector<double> r;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

TEST(Stenosis, CosineProfileMatchesVarghese2007) {
  bodies::VesselProfile v;  // D = 1, the throat at x = 2, L_s = 2 D, s0 = 0.25 (75 % area)
  v.radius = 0.5;
  v.length = 4.0;
  v.center = 2.0;
  v.stenosis_length = 2.0;
  v.s0 = 0.25;
  const auto rows = read_csv(HEMOSPH_SOURCE_DIR "/cases/validation/reference/stenosis_varghese2007_geometry.csv");
  ASSERT_GT(rows.size(), 50u);
  for (const auto& r : rows) EXPECT_NEAR(v.R(2.0 + r[0]) / v.radius, r[1], 1e-7) << "x/D = " << r[0];
  EXPECT_DOUBLE_EQ(v.throat_radius(), 0.25);
}

TEST(Stenosis, LubricationIntegralMatchesThePublishedTable) {
  const auto rows = read_csv(HEMOSPH_SOURCE_DIR "/cases/validation/reference/stenosis_pressure_drop_estimates.csv");
  ASSERT_GT(rows.size(), 20u);
  for (const auto& r : rows) {
    const double area = r[0] / 100.0, Re = r[2], published = r[3] * Re;  // column: excess / (rho U^2)
    bodies::VesselProfile v;
    v.radius = 1.0;
    v.length = 8.0;  // the stenosis (L_s = 2 D0 = 4) and straight tube around it, which adds nothing
    v.center = 4.0;
    v.stenosis_length = 4.0;
    v.s0 = 0.5 * (1.0 - std::sqrt(1.0 - area));
    // The midpoint rule on 4000 points is exact to 1e-7 here; the table has 8 digits.
    EXPECT_NEAR(app::lubrication::tube_excess_coefficient(v) / published, 1.0, 2e-6) << r[0] << " % at Re " << Re;
  }
}

namespace {
void expect_quick_case_passes(const std::string& name) {
  const auto r = app::run_validation_case(HEMOSPH_SOURCE_DIR "/cases/validation/" + name + ".yaml", false,
                                          (std::filesystem::temp_directory_path() / "hemosph_test_validation" /
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name())
                                              .string());
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows.size(), 3u);
  for (const auto& row : r.rows) {
    std::printf("  %-70s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
    EXPECT_TRUE(row.pass) << row.metric;
  }
}
}  // namespace

// Measured at R0/10: flow rate 0.26 % and 0.87 %, excess pressure drop 1.1 % and 1.0 % off the
// estimate for 25 % and 75 %; the tolerance is 5 %.
TEST(Stenosis, Channel25QuickCasePasses) { expect_quick_case_passes("stenosis_lubrication_25_2d"); }
TEST(Stenosis, Channel75QuickCasePasses) { expect_quick_case_passes("stenosis_lubrication_75_2d"); }

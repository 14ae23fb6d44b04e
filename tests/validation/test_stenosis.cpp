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

#include "tests/validation/quick_case.hpp"
#include "app/validation/lubrication.hpp"
#include "app/validation/reference_csv.hpp"

using namespace hemosph;

namespace {
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::vector<std::vector<double>> rows;
  for (const auto& cells : app::read_reference_csv(path)) {
    rows.emplace_back();
    for (const auto& c : cells) rows.back().push_back(std::stod(c));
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


// Measured at R0/10: flow rate 0.26 % and 0.87 %, excess pressure drop 1.1 % and 1.0 % off the
// estimate for 25 % and 75 %; the tolerance is 5 %.
TEST(Stenosis, Channel25QuickCasePasses) { expect_quick_case_passes("stenosis_lubrication_25_2d", 3); }
TEST(Stenosis, Channel75QuickCasePasses) { expect_quick_case_passes("stenosis_lubrication_75_2d", 3); }

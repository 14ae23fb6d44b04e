// SPDX-License-Identifier: MIT
// Hydrostatic column with dynamic boundary particles: the quick validation case passes (wall
// pressure within the documented 5 % of rho g (H + dp/2); wall force equal to the fluid weight).
#include <gtest/gtest.h>

#include <filesystem>

#include "app/validate.hpp"

using namespace hemosph::app;

TEST(Hydrostatic, QuickCasePasses) {
  const auto r = run_validation_case(HEMOSPH_SOURCE_DIR "/cases/validation/hydrostatic_2d.yaml", false,
                                     (std::filesystem::temp_directory_path() / "hemosph_test_validation" /
                                      ::testing::UnitTest::GetInstance()->current_test_info()->name())
                                         .string());
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows.size(), 5u);
  for (const auto& row : r.rows) {
    std::printf("  %-60s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
    EXPECT_TRUE(row.pass) << row.metric;
  }
}

TEST(Hydrostatic, QuickCasePassesWithVerlet) {
  // Verlet with its halved acoustic step (time_step.hpp) holds the column as well as symplectic.
  const auto r = run_validation_case(HEMOSPH_SOURCE_DIR "/cases/validation/hydrostatic_2d.yaml", false,
                                     (std::filesystem::temp_directory_path() / "hemosph_test_validation" /
                                      ::testing::UnitTest::GetInstance()->current_test_info()->name())
                                         .string(),
                                     {"methods.integrator=verlet"});
  ASSERT_TRUE(r.error.empty()) << r.error;
  for (const auto& row : r.rows) {
    std::printf("  %-60s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
    EXPECT_TRUE(row.pass) << row.metric;
  }
}

// SPDX-License-Identifier: MIT
// Runs a case of cases/validation in its quick variant (as `hemosph validate` does), in a folder of
// its own per test (ctest runs tests in parallel), prints every row and expects each to pass.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/validate.hpp"

// The quick variant's rows (printed), in a folder of the test's own.
inline hemosph::app::ValidationResult run_quick_case(const std::string& name,
                                                     const std::vector<std::string>& sets = {}) {
  auto r = hemosph::app::run_validation_case(HEMOSPH_SOURCE_DIR "/cases/validation/" + name + ".yaml", false,
                                             (std::filesystem::temp_directory_path() / "hemosph_test_validation" /
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name())
                                                 .string(),
                                             sets);
  for (const auto& row : r.rows)
    std::printf("  %-70s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
  return r;
}

inline void expect_quick_case_passes(const std::string& name, std::size_t rows,
                                     const std::vector<std::string>& sets = {}) {
  const auto r = hemosph::app::run_validation_case(HEMOSPH_SOURCE_DIR "/cases/validation/" + name + ".yaml", false,
                                                   (std::filesystem::temp_directory_path() / "hemosph_test_validation" /
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name())
                                                       .string(),
                                                   sets);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows.size(), rows);
  for (const auto& row : r.rows) {
    std::printf("  %-70s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
    EXPECT_TRUE(row.pass) << row.metric << " = " << row.value << " > " << row.tolerance;
  }
}

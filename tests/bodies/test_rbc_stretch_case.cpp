// SPDX-License-Identifier: MIT
// The optical-tweezers validation case (cases/cells/rbc_stretch.yaml) in its quick variant (252
// vertices): every force level inside the union of the two digitisations' error bars of Mills et
// al. (2004), area within 1 %, volume within 2 %, a physical shear modulus, and the recovery time
// after release within the measured 0.1-0.3 s.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "app/validate.hpp"

TEST(RbcStretchCase, QuickVariantPassesEveryRow) {
  const auto r =
      hemosph::app::run_validation_case(HEMOSPH_SOURCE_DIR "/cases/cells/rbc_stretch.yaml", false,
                                        (std::filesystem::temp_directory_path() / "hemosph_test_rbc_stretch").string());
  ASSERT_TRUE(r.error.empty()) << r.error;
  // 13 force levels x (D_A, D_T) + 2 RMS reports + area, volume, modulus, convergence + recovery, mass scaling.
  ASSERT_EQ(r.rows.size(), 13u * 2 + 2 + 4 + 2);
  int informational = 0;
  for (const auto& row : r.rows) {
    std::printf("  %-40s %.4g  %s\n", row.metric.c_str(), row.value, row.reference.c_str());
    if (row.informational) {
      ++informational;
      continue;
    }
    EXPECT_TRUE(row.pass) << row.metric << " = " << row.value << " (" << row.reference << ")";
  }
  EXPECT_EQ(informational, 2);
}

// SPDX-License-Identifier: MIT
// The drug-particle cases through `hemosph validate`'s path, quick variants: the slab against the
// exact erfc solution with wall images, the matrix's effective diffusivity under the
// Hashin-Shtrikman bound, and both microneedles (no particle inside a grain, porosity on target,
// the study's figures reported), and Taylor dispersion of drug particles carried by an SPH channel
// flow.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/validate.hpp"

namespace {

hemosph::app::ValidationResult quick(const std::string& path) {
  auto r = hemosph::app::run_validation_case(HEMOSPH_SOURCE_DIR "/" + path, false,
                                             (std::filesystem::temp_directory_path() / "hemosph_test_porous" /
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name())
                                                 .string());
  for (const auto& row : r.rows)
    std::printf("  %-66s %.4g (%s, tolerance %g)\n", row.metric.c_str(), row.value, row.reference.c_str(),
                row.tolerance);
  return r;
}

void expect_passes(const hemosph::app::ValidationResult& r, std::size_t rows) {
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows.size(), rows);
  for (const auto& row : r.rows) EXPECT_TRUE(row.pass || row.informational) << row.metric << " = " << row.value;
}

// 5 output times, each within 4 binomial standard deviations of the exact fraction.
TEST(DrugWalkCases, SlabMatchesTheErfcSolution) { expect_passes(quick("cases/validation/drug_walk_erfc_2d.yaml"), 5); }

// D_e / D under the bound, tortuosity reported, none inside a grain, porosity within 0.02.
TEST(DrugWalkCases, MatrixDiffusivityUnderTheHashinShtrikmanBound) {
  const auto r = quick("cases/porous/drug_walk_matrix_2d.yaml");
  expect_passes(r, 4);
  // Measured 0.184 (10 000 particles, 2 trials): well inside (0, bound 0.336); a walk that
  // ignored the grains would give porosity x 1 = 0.5 and fail the bound.
}

TEST(DrugWalkCases, Microneedle2dRunsWithTheStudysFigures) {
  expect_passes(quick("cases/porous/microneedle_2d.yaml"), 4);
}

TEST(DrugWalkCases, Microneedle3dRunsWithTheStudysFigures) {
  // Quick: 60 s, so the 120 s figure of the study is not reported.
  expect_passes(quick("cases/porous/microneedle_3d.yaml"), 4);
}

}  // namespace

TEST(DrugWalkCases, TaylorDispersionInTheSphChannelFlow) {
  // The fluid solver runs the channel flow, the drug rides its frozen velocity: D_eff / D against
  // Taylor-Aris at Pe = 10 (2.911). Measured 2.928 with 20 000 particles (0.6 %), 2.952 with the
  // quick variant's 5000 (1.4 %), whose statistics set the tolerance to 12 % (4 sigma): still far
  // from the 1.0 of a drug that ignored the flow.
  const auto r = quick("cases/validation/taylor_dispersion_2d.yaml");
  expect_passes(r, 2);
  EXPECT_GT(r.rows[0].value, 2.0);
}

// SPDX-License-Identifier: MIT
// Start-up Poiseuille and Couette flow (Morris, Fox & Zhu 1997) against the published series
// (cases/validation/reference/morris1997_startup_poiseuille_couette.csv): the series implementation
// reproduces the table, the quick validation cases pass every row, and the error falls with the
// spacing at second order.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/validate.hpp"
#include "app/validation/morris_1997.hpp"

using namespace hemosph::app;

namespace {
const std::string kCases = HEMOSPH_SOURCE_DIR "/cases/validation/";
// Each test writes under its own folder: ctest runs them in parallel.
std::string out_dir() {
  return (std::filesystem::temp_directory_path() / "hemosph_test_validation" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name())
      .string();
}

void expect_all_rows_pass(const ValidationResult& r) {
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_FALSE(r.rows.empty());
  for (const auto& row : r.rows) {
    std::printf("  %-50s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
    EXPECT_TRUE(row.pass) << row.metric << " = " << row.value << " > " << row.tolerance;
  }
}
}  // namespace

TEST(Morris1997, SeriesReproducesThePublishedTable) {
  const auto rows = morris1997::read_reference(kCases + "reference/morris1997_startup_poiseuille_couette.csv");
  ASSERT_EQ(rows.size(), 574u);  // 2 flows x 7 times x 41 points
  const double L = 1e-3, nu = 1e-6, F = 2e-4, V0 = 2.5e-5, u_max = 2.5e-5;
  int outliers = 0;
  for (const auto& r : rows) {
    const double y = r.y_over_L * L;
    const double u =
        r.flow == "poiseuille" ? morris1997::poiseuille(y, r.t, L, F, nu) : morris1997::couette(y, r.t, L, V0, nu);
    // The table has 8 significant digits: every row agrees to 2e-8 u_max but one, Couette at
    // t = 0.0225 s, y/L = 0.5, listed as 4.605104e-07 where the series (summed to 1e-18) gives
    // 4.605531e-07, a difference of 1.7e-6 u_max that looks like a transcription slip in the table.
    if (r.flow == "couette" && r.t == 0.0225 && r.y_over_L == 0.5) {
      EXPECT_NEAR(u, r.u, 2e-6 * u_max);
      ++outliers;
      continue;
    }
    EXPECT_NEAR(u, r.u, 1e-7 * u_max) << r.flow << " t = " << r.t << " y/L = " << r.y_over_L;
  }
  EXPECT_EQ(outliers, 1);
}

TEST(Morris1997, PoiseuilleQuickCasePasses) {
  expect_all_rows_pass(run_validation_case(kCases + "poiseuille_2d.yaml", false, out_dir()));
}

TEST(Morris1997, CouetteQuickCasePasses) {
  expect_all_rows_pass(run_validation_case(kCases + "couette_2d.yaml", false, out_dir()));
}

// Output times within the match tolerance (1e-9 of the end time) of the reference times
// (3 x 0.0749999999 s beside 0.225 s): each reference time gives one row (before, two).
// Issue 24 item 11.
TEST(Morris1997, AnOutputTimeBesideAReferenceTimeIsOneRow) {
  const auto r = run_validation_case(kCases + "couette_2d.yaml", false, out_dir(), {"output.interval=0.0749999999 s"});
  expect_all_rows_pass(r);
  std::size_t transient = 0;
  for (const auto& row : r.rows) transient += row.metric.rfind("L2 velocity error at", 0) == 0;
  EXPECT_EQ(transient, 6u);  // the reference's Couette times up to the end: 0.0225 ... 0.9 s
}

TEST(Morris1997, PoiseuilleConvergesAtSecondOrder) {
  // Error of the start-up profile at t = 0.225 s at L/10, L/20, L/40 (quintic kernel, h = dp).
  std::vector<double> errors;
  for (const char* dp : {"100 um", "50 um", "25 um"}) {
    const auto r = run_validation_case(kCases + "poiseuille_2d.yaml", true, out_dir(),
                                       {std::string("particles.spacing=") + dp, "time.end=0.225 s"});
    ASSERT_TRUE(r.error.empty()) << r.error;
    double e = std::nan("");
    for (const auto& row : r.rows)
      if (row.metric.find("t = 0.225 s") != std::string::npos && row.metric.find("steady") == std::string::npos)
        e = row.value;
    ASSERT_TRUE(std::isfinite(e));
    errors.push_back(e);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("  L2 error %.4g -> %.4g: observed order %.2f\n", errors[k - 1], errors[k], order);
    // Measured 2.0 and 2.1; a first-order wall error (e.g. a slip) would give about 1.
    EXPECT_GT(order, 1.7);
  }
  EXPECT_LT(errors.back(), 2e-3);  // measured 9.0e-4 at L/40
}

TEST(Morris1997, OtherMethodsPassThePoiseuilleQuickCase) {
  // The same quick case (L/20) with the other integrator, density and viscosity models: each stays
  // within the 1 % tolerance (measured: Verlet 0.45 %, summation 0.46 %, laminar + SPS 0.45 %,
  // linear EOS 0.45 % at steady state).
  for (const char* set : {"methods.integrator=verlet", "methods.density=summation", "methods.viscosity=laminar_sps",
                          "fluid.eos=linear"}) {
    std::printf("%s\n", set);
    expect_all_rows_pass(run_validation_case(kCases + "poiseuille_2d.yaml", false, out_dir(), {set}));
  }
}

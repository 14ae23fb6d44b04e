// SPDX-License-Identifier: MIT
// The drug-particle cases through `hemosph validate`'s path, quick variants: the slab against the
// exact erfc solution with wall images, the matrix's effective diffusivity under the
// Hashin-Shtrikman bound, both microneedles (no particle inside a grain, porosity on target, not
// faster than free diffusion; the study's figures reported), the microneedles without grains against
// the exact diffusion between reflecting walls, and Taylor dispersion of drug particles carried by an SPH channel
// flow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/porous/advection_diffusion_1d.hpp"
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

// The study's microneedles: none inside a grain, porosity on target, and at every output time a
// fraction below the plane no larger than free diffusion from the same start heights allows (4
// binomial sigma); the study's figures and the concentration are information (they fix nothing:
// docs/porous.md says why ours differ).
void expect_microneedle(const hemosph::app::ValidationResult& r, std::size_t outputs, std::size_t informational) {
  expect_passes(r, 2 + outputs + informational);
  std::size_t diffusion = 0, info = 0;
  for (const auto& row : r.rows) {
    diffusion += row.metric.find("not above diffusion without grains") != std::string::npos && !row.informational;
    info += row.informational;
  }
  EXPECT_EQ(diffusion, outputs);
  EXPECT_EQ(info, informational);
}

TEST(DrugWalkCases, Microneedle2dIsNoFasterThanFreeDiffusion) {
  // 6 outputs (5 s to 30 s); the study's 30 s figure and the concentration reported.
  expect_microneedle(quick("cases/porous/microneedle_2d.yaml"), 6, 2);
}

TEST(DrugWalkCases, Microneedle3dIsNoFasterThanFreeDiffusion) {
  // Quick: 60 s, 3 outputs; the study's 120 s figure is not reached (its 60 s one is, if listed).
  const auto r = quick("cases/porous/microneedle_3d.yaml");
  std::size_t info = 0;
  for (const auto& row : r.rows) info += row.informational;
  expect_microneedle(r, 3, info);
}

// Without grains the fraction below the plane is fixed by diffusion between the reflecting skin
// surface and the bottom: every output time within 4 binomial sigma of the image solution averaged
// over the particles' start heights (a walk with a wrong step variance, a wrong reflection or a
// lost particle fails it). Quick variants: 10 000 walkers, so 4 sigma is 0.007 on the exact 0.034 at
// 30 s in 2D (a diffusivity 20 % off moves it by more) and 0.013 on 0.124 at 60 s in 3D. Measured
// with 60 000 walkers: 0.0333 vs 0.0338 (2D, 30 s), 0.1255 vs 0.1242 (3D, 60 s).
TEST(DrugWalkCases, MicroneedleWithoutGrainsMatchesDiffusionWithImages2d) {
  const auto r = quick("cases/porous/microneedle_diffusion_2d.yaml");
  expect_passes(r, 6 + 2);  // 6 output times; the study's 30 s figure and the concentration
  std::size_t exact = 0;
  for (const auto& row : r.rows)
    if (row.metric.find("diffusion only") != std::string::npos) {
      ++exact;
      EXPECT_FALSE(row.informational);
      if (row.metric.find(" 30 s") != std::string::npos) {
        EXPECT_GT(row.value, 0.02);  // the drug has crossed
      }
    }
  EXPECT_EQ(exact, 6u);
}

TEST(DrugWalkCases, MicroneedleWithoutGrainsMatchesDiffusionWithImages3d) {
  const auto r = quick("cases/porous/microneedle_diffusion_3d.yaml");
  std::size_t exact = 0;
  for (const auto& row : r.rows) exact += row.metric.find("diffusion only") != std::string::npos && !row.informational;
  EXPECT_EQ(exact, 3u);
  ASSERT_TRUE(r.error.empty()) << r.error;
  for (const auto& row : r.rows) EXPECT_TRUE(row.pass || row.informational) << row.metric << " = " << row.value;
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

TEST(DrugWalkCases, InjectionThroughAContinuumMediumMatchesTheVolumeAveragedEquation) {
  // The 2D injection with the dermis as a Darcy-Brinkman continuum (quick: 2 x 1200 particles): the
  // SPH flow carries the Darcy speed 23 um/s, the drug rides it at that over the porosity 0.5 and
  // diffuses at D / 1.73. Rows: the Peclet number (information), the walk's fraction below the plane
  // at 10, 20 and 30 s against the 1D volume-averaged equation (4 binomial sigma), the study's
  // figure (information). Measured -0.002, -0.004, -0.012 against 0.016, 0.268, 0.587; a drug that
  // rode the Darcy speed itself (no 1 / porosity) would sit near 0.05 at 30 s, one that diffused at
  // D instead of D / 1.73 would double the 10 s fraction.
  const auto r = quick("cases/porous/microneedle_injection_continuum_2d.yaml");
  expect_passes(r, 5);
  std::size_t continuum = 0;
  for (const auto& row : r.rows)
    continuum += row.metric.find("1D volume-averaged equation") != std::string::npos && !row.informational;
  EXPECT_EQ(continuum, 3u);
  // The pore speed: 23 um/s over 0.5, to the flow's 0.1 % settling (Pe = v L / D, L = 1.35 mm).
  EXPECT_NEAR(r.rows[0].value * 1.38e-8 / 1.35e-3, 46e-6, 0.005 * 46e-6);
  // The rows' reference is built from the walk's own v and D_p; against one built here from the
  // case's numbers (46 um/s, 1.38e-8 / 1.73 m^2/s) the walk's crossing curve must agree as well, so
  // that a walk reading the porosity or the tortuosity wrongly fails here (4 sigma + 0.005 again).
  hemosph::app::drug_walk::AdvectionDiffusion1D ref(0.0, 3.4e-3, 3.3e-3, 3.4e-3, -46e-6, 1.38e-8 / 1.73);
  std::ifstream csv(std::filesystem::temp_directory_path() / "hemosph_test_porous" /
                    "InjectionThroughAContinuumMediumMatchesTheVolumeAveragedEquation" /
                    "microneedle_injection_continuum_2d" / "drug_crossing.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::size_t checked = 0;
  while (std::getline(csv, line)) {
    double t = 0.0, b1 = 0.0, b2 = 0.0, mean = 0.0, sd = 0.0, fraction = 0.0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &t, &b1, &b2, &mean, &sd, &fraction) != 6) continue;
    if (std::abs(t - 10.0) > 1e-9 && std::abs(t - 20.0) > 1e-9 && std::abs(t - 30.0) > 1e-9) continue;
    ref.advance_to(t, 0.01);
    const double expected = ref.fraction_below(2e-3);
    EXPECT_NEAR(fraction, expected, 4.0 * std::sqrt(std::max(expected * (1.0 - expected), 1e-3) / 2400.0) + 0.005)
        << "t = " << t;
    ++checked;
  }
  EXPECT_EQ(checked, 3u);
}

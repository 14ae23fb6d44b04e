// SPDX-License-Identifier: MIT
// The Womersley solutions (app/validation/womersley) reproduce the published tables
// cases/validation/reference/womersley_{profiles,flowrate_wss}.csv for channel and pipe at every
// tabulated alpha and phase, and reduce to Poiseuille flow as alpha -> 0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/validation/womersley.hpp"

using namespace hemosph::app::womersley;

namespace {
const std::string kRef = HEMOSPH_SOURCE_DIR "/cases/validation/reference/";
double at_phase(std::complex<double> z, double phase_deg) {
  return std::real(z * std::polar(1.0, phase_deg * std::numbers::pi / 180.0));
}
}  // namespace

TEST(Womersley, BesselSeriesMatchesKnownValues) {
  // J0(1) = 0.7651976866, J1(1) = 0.4400505857; J0(i) = I0(1) = 1.2660658778.
  EXPECT_NEAR(std::real(bessel_j0(1.0)), 0.7651976865579666, 1e-14);
  EXPECT_NEAR(std::real(bessel_j1(1.0)), 0.4400505857449335, 1e-14);
  EXPECT_NEAR(std::real(bessel_j0({0.0, 1.0})), 1.2660658777520082, 1e-14);
}

TEST(Womersley, ProfilesMatchThePublishedTable) {
  const auto rows = read_profiles(kRef + "womersley_profiles.csv");
  ASSERT_GT(rows.size(), 2000u);
  for (const auto& r : rows)  // the table has 8 significant digits
    ASSERT_NEAR(at_phase(velocity(r.geometry, r.alpha, r.x), r.phase_deg), r.u, 2e-7)
        << (r.geometry == Geometry::pipe ? "pipe" : "channel") << " alpha " << r.alpha << " phase " << r.phase_deg
        << " x " << r.x;
}

TEST(Womersley, FlowRateAndWallShearMatchThePublishedTable) {
  const auto rows = read_integrals(kRef + "womersley_flowrate_wss.csv");
  ASSERT_GT(rows.size(), 200u);
  for (const auto& r : rows) {
    ASSERT_NEAR(at_phase(flow_rate(r.geometry, r.alpha), r.phase_deg), r.flow_rate, 2e-7)
        << r.alpha << " " << r.phase_deg;
    ASSERT_NEAR(at_phase(wall_shear_stress(r.geometry, r.alpha), r.phase_deg), r.wall_shear_stress, 2e-7)
        << r.alpha << " " << r.phase_deg;
  }
}

TEST(Womersley, QuasiSteadyLimit) {
  for (auto g : {Geometry::channel, Geometry::pipe}) {
    EXPECT_NEAR(std::abs(velocity(g, 1e-3, 0.0) - 1.0), 0.0, 1e-6);
    EXPECT_NEAR(std::abs(velocity(g, 1e-3, 0.5) - 0.75), 0.0, 1e-6);
    EXPECT_NEAR(std::abs(wall_shear_stress(g, 1e-3) - 1.0), 0.0, 1e-6);
  }
}

#include "tests/validation/quick_case.hpp"

// Amplitude within 2 %, phase within 2 deg, for centre-line velocity, flow rate and wall shear
// stress, and the profile within 4 % at every one of 24 phases (measured values printed; see
// docs/validation.md).
TEST(Womersley, ChannelAlpha3QuickCasePasses) { expect_quick_case_passes("womersley_channel_2d", 8); }
TEST(Womersley, ChannelAlpha05QuickCasePasses) { expect_quick_case_passes("womersley_channel_lowalpha_2d", 8); }
TEST(Womersley, PipeAlpha3QuickCasePasses) { expect_quick_case_passes("womersley_pipe_3d", 8); }

// An output interval within the match tolerance (1e-9 of the end time) of the sample times (T/24):
// each sample is taken once (before, frames and samples were both taken: 47 samples in the last
// period instead of 24, and the case failed). Issue 24 item 11.
TEST(Womersley, AnOutputTimeBesideASampleTimeIsOneSample) {
  expect_quick_case_passes("womersley_channel_2d", 8, {"output.interval=0.0333333333 s"});
}

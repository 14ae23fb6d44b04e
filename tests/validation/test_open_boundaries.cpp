// SPDX-License-Identifier: MIT
// The open-ended quick variants pass their rows (docs/open_boundaries.md): the open channel
// (cases/validation/poiseuille_open_2d.yaml: profile, pressure gradient, outlet pressure, mass
// balance), the open 75 % stenosis (stenosis_open_75_2d.yaml: pressure drop vs Stokes) and the open
// Womersley channel (womersley_open_channel_2d.yaml). Each also checks a figure its table only
// reports: the flow the inlet feeds arrives, and an oscillating inflow drives no mean gradient.
#include <cmath>
#include <string>

#include "tests/validation/quick_case.hpp"

namespace {

// Every row passes; returns the value of the row whose metric starts with `prefix`.
double rows_pass_and_value(const hemosph::app::ValidationResult& r, std::size_t rows, const std::string& prefix) {
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.rows.size(), rows);
  double value = std::nan("");
  for (const auto& row : r.rows) {
    EXPECT_TRUE(row.pass) << row.metric << " = " << row.value << " > " << row.tolerance;
    if (row.metric.rfind(prefix, 0) == 0) value = row.value;
  }
  return value;
}

}  // namespace

TEST(OpenBoundaries, PoiseuilleOpenChannelQuickCasePasses) {
  // The mean flow rate along the channel against U H: 1 % (measured 0.997; a single frame's is
  // +-3-5 %, this is the last quarter's mean).
  const double flow = rows_pass_and_value(run_quick_case("poiseuille_open_2d"), 6, "flow rate");
  EXPECT_NEAR(flow, 1.0, 0.01);
}

TEST(OpenBoundaries, Stenosis75OpenEndsQuickCasePasses) {
  // The pressure drop at the inlet's flow rate against the Stokes estimate (the periodic stenosis
  // row's reference) within the 5 %; the flow through the stenosis is the inlet's to 1 %
  // (measured 0.996).
  const double flow = rows_pass_and_value(run_quick_case("stenosis_open_75_2d"), 4, "flow rate");
  EXPECT_NEAR(flow, 1.0, 0.01);
}

TEST(OpenBoundaries, WomersleyOpenChannelQuickCasePasses) {
  // Womersley flow (alpha = 3) through an open channel, reversing every half period: the pressure
  // gradient's amplitude and phase against Womersley's for the prescribed flow rate, and the
  // profile. (At the sound speed before the 40 L / T rule it carried a fifth of the flow, 64 deg
  // off.) A zero-mean inflow drives no mean gradient: under 2 % of the amplitude 1.95 Pa/m
  // (measured 0.06 %).
  const double mean = rows_pass_and_value(run_quick_case("womersley_open_channel_2d"), 4, "mean pressure gradient");
  EXPECT_LT(std::abs(mean), 0.02 * 1.95);
}

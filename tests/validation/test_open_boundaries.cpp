// SPDX-License-Identifier: MIT
// The open-ended quick variants pass their rows (docs/open_boundaries.md): the open channel
// (cases/validation/poiseuille_open_2d.yaml: profile, pressure gradient, outlet pressure, mass
// balance), the open 75 % stenosis (stenosis_open_75_2d.yaml: pressure drop vs Stokes) and the open
// Womersley channel (womersley_open_channel_2d.yaml).
#include "tests/validation/quick_case.hpp"

TEST(OpenBoundaries, PoiseuilleOpenChannelQuickCasePasses) { expect_quick_case_passes("poiseuille_open_2d", 6); }

// The 75 % stenosis with open ends at the inlet's flow rate: the pressure drop against the Stokes
// estimate (the periodic stenosis row's reference), within the 5 %.
TEST(OpenBoundaries, Stenosis75OpenEndsQuickCasePasses) { expect_quick_case_passes("stenosis_open_75_2d", 4); }

// Womersley flow (alpha = 3) through an open channel, reversing every half period: the pressure
// gradient's amplitude and phase against Womersley's for the prescribed flow rate, and the profile.
// (At the sound speed before the 40 L / T rule it carried a fifth of the flow, 64 deg off.)
TEST(OpenBoundaries, WomersleyOpenChannelQuickCasePasses) { expect_quick_case_passes("womersley_open_channel_2d", 4); }

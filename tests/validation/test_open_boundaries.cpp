// SPDX-License-Identifier: MIT
// The open channel's quick variant passes its rows (cases/validation/poiseuille_open_2d.yaml:
// profile, pressure gradient, outlet pressure, mass balance; docs/open_boundaries.md).
#include "tests/validation/quick_case.hpp"

TEST(OpenBoundaries, PoiseuilleOpenChannelQuickCasePasses) { expect_quick_case_passes("poiseuille_open_2d", 6); }

// SPDX-License-Identifier: MIT
// Hydrostatic column with dynamic boundary particles: the quick validation case passes (wall particle
// pressure within the documented 5 % of rho g (H + dp/2), the wall pressure from forces, its noise,
// the force balance and no leakage), with either integrator.
#include "tests/validation/quick_case.hpp"

TEST(Hydrostatic, QuickCasePasses) { expect_quick_case_passes("hydrostatic_2d", 5); }

// Verlet with its halved acoustic step (time_step.hpp) holds the column as well as symplectic.
TEST(Hydrostatic, QuickCasePassesWithVerlet) {
  expect_quick_case_passes("hydrostatic_2d", 5, {"methods.integrator=verlet"});
}

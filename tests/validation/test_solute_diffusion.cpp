// SPDX-License-Identifier: MIT
// Darcy-Brinkman medium (fluid/darcy_brinkman.hpp) against the exact channel profile, a channel
// filled with a resolved matrix against Brinkman at the matrix's measured permeability, and
// diffusion of a solute carried by the fluid particles (fluid/solute_diffusion.hpp) against the
// exact periodic slab solution: the quick case within 1 % of the step, the amount conserved to
// round-off, and second-order convergence of the largest error from 50 um to 25 um.
#include <gtest/gtest.h>

#include <cmath>

#include "quick_case.hpp"

TEST(SoluteDiffusion, QuickCaseMatchesTheExactSlab) { expect_quick_case_passes("solute_diffusion_2d", 3); }

TEST(SoluteDiffusion, SecondOrderInTheSpacing) {
  const auto coarse = run_quick_case("solute_diffusion_2d", {"particles.spacing=50um"});
  const auto fine = run_quick_case("solute_diffusion_2d", {"particles.spacing=25um"});
  ASSERT_TRUE(coarse.error.empty() && fine.error.empty());
  const double order = std::log2(coarse.rows[0].value / fine.rows[0].value);
  std::printf("  max error %.3g -> %.3g: order %.2f\n", coarse.rows[0].value, fine.rows[0].value, order);
  // Measured 2.0 (0.47 % -> 0.12 %); the Laplacian of Cleary & Monaghan on a lattice is second order.
  EXPECT_GT(order, 1.7);
}

TEST(DarcyBrinkman, ChannelProfileMatchesBrinkman) {
  // Da = 0.01: Darcy plug with Brinkman wall layers of sqrt(K) = 50 um; measured 0.52 % (10 um),
  // 1.8 % (20 um) of the Darcy speed at worst.
  expect_quick_case_passes("brinkman_channel_2d", 2);
}

TEST(DarcyBrinkman, ChannelFilledWithTheMatrixMeetsBrinkmanAtItsMeasuredK) {
  // A column of cells of a square cylinder array (solid fraction 0.1) across a channel, K measured
  // in one periodic cell at the same spacing: core cells within 1 % of Darcy (measured 0.08 %), the
  // flow rate within 5 % of Brinkman's mean (measured 3.5 %); the wall cells and the fitting
  // effective viscosity (3.4 mu) are reported.
  expect_quick_case_passes("brinkman_matrix_channel_2d", 4);
}

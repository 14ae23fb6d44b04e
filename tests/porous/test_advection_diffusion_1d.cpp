// SPDX-License-Identifier: MIT
// The 1D volume-averaged transport equation that the continuum drug walk is checked against
// (app/porous/advection_diffusion_1d.hpp): pure diffusion from a slab far from the ends against
// the exact erfc solution; with drift, the mean moving at v and the drug conserved against the
// zero-flux ends to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "app/porous/advection_diffusion_1d.hpp"

namespace {

using hemosph::app::drug_walk::AdvectionDiffusion1D;

// Fraction of a slab [a, b] of unit mass below z after diffusing for t with D (no walls).
double slab_below(double z, double a, double b, double D, double t) {
  const double s = 2.0 * std::sqrt(D * t);
  // integral over the start y in [a, b] of Phi((z - y) / sqrt(2 D t)) dy / (b - a)
  auto F = [&](double u) {
    return u * std::erfc(-u / s) / 2.0 + s / (2.0 * std::sqrt(M_PI)) * std::exp(-u * u / (s * s));
  };
  return (F(z - a) - F(z - b)) / (b - a);
}

TEST(AdvectionDiffusion1D, DiffusionFromASlabMatchesErfc) {
  // A slab of 0.1 mm in the middle of 4 mm, D = 1e-8 m^2/s for 10 s: spread sqrt(2 D t) = 0.45 mm,
  // the ends 4 spreads away (their images add < 1e-7). Tolerance 2e-4: the second-order error of
  // 2 um cells and 5 ms steps (measured below 1e-5).
  AdvectionDiffusion1D c(0.0, 4e-3, 1.95e-3, 2.05e-3, 0.0, 1e-8, 2000);
  c.advance_to(10.0, 5e-3);
  for (double z : {1.0e-3, 1.5e-3, 1.9e-3, 2.0e-3, 2.3e-3, 3.0e-3})
    EXPECT_NEAR(c.fraction_below(z), slab_below(z, 1.95e-3, 2.05e-3, 1e-8, 10.0), 2e-4) << "z = " << z;
}

TEST(AdvectionDiffusion1D, DriftMovesTheDrugAtItsSpeedAndTheEndsKeepIt) {
  // Drift -50 um/s for 20 s from the slab at 3 mm: the median moves 1 mm down, to within the
  // diffusion's skew (none for a symmetric slab far from the ends): the fraction below 2 mm is 1/2.
  AdvectionDiffusion1D c(0.0, 4e-3, 2.95e-3, 3.05e-3, -50e-6, 1e-8, 2000);
  c.advance_to(20.0, 5e-3);
  EXPECT_NEAR(c.fraction_below(2e-3), 0.5, 1e-3);
  // Then against the lower end for 200 s more (arrival ~60 s, relaxation D / v^2 = 4 s): none is
  // lost (44 000 steps of 2000 cells' round-off: 1e-10), and the profile is the steady balance of
  // drift and diffusion, exp(-z v / D), decay length D / |v| = 0.2 mm: 1 - 1/e of the drug below it
  // (tolerance 1e-3: the (dz / length)^2 error of 2 um cells is 1e-4).
  c.advance_to(220.0, 5e-3);
  EXPECT_NEAR(c.fraction_below(4e-3 + 1.0), 1.0, 1e-10);
  EXPECT_NEAR(c.fraction_below(0.2e-3), 1.0 - std::exp(-1.0), 1e-3);
}

}  // namespace

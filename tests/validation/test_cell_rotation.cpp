// SPDX-License-Identifier: MIT
// The rbc_shear monitor's references (app/validation/cell_rotation.hpp): Jeffery's orbit turns an
// oblate spheroid once around (2 pi) per period 2 pi (r + 1/r) / gamma, its axis (which has no
// sign) back to the same line every half period, the fitted rate
// factor recovers a known one, and the regime rule separates the two motions measured in the runs
// of docs/coupling.md.
#include <gtest/gtest.h>

#include <numbers>

#include "app/validation/cell_rotation.hpp"

using namespace hemosph::app;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST(CellRotation, JefferyOrbitTurnsOnceAroundPerPeriod) {
  for (double r : {0.2, 0.333, 0.6}) {
    const double gamma = 1000.0, T = 2.0 * std::numbers::pi * (r + 1.0 / r) / gamma;
    for (double theta0 : {0.0, 45.0 * kDeg, 100.0 * kDeg}) {
      // RK4 with 2000 steps over an orbit whose rate varies 1 / r^2 = 3-25 fold: 1e-7 rad.
      EXPECT_NEAR(jeffery_inclination(theta0, T, gamma, r), theta0 - 2.0 * std::numbers::pi, 1e-7)
          << r << " " << theta0;
      // Half a period: the axis on its starting line again (the orbit is symmetric under theta + pi).
      EXPECT_NEAR(jeffery_inclination(theta0, 0.5 * T, gamma, r), theta0 - std::numbers::pi, 1e-7)
          << r << " " << theta0;
    }
    // The slow phase (long axis along the flow) at rate gamma r^2 / (1 + r^2): a small step from 0.
    const double t = 1e-3 * T;
    EXPECT_NEAR(jeffery_inclination(0.0, t, gamma, r) / t, -gamma * r * r / (1.0 + r * r), 1e-3 * gamma * r * r);
  }
}

TEST(CellRotation, RateFactorRecoversAKnownOne) {
  const double gamma = 1000.0, r = 0.333, t = 3.6e-3, theta0 = -50.0 * kDeg;
  for (double k : {0.5, 0.95, 1.0, 2.0}) {
    const double turned = jeffery_inclination(theta0, t, k * gamma, r) - theta0;
    // Bisection to 60 halvings of a factor-10^4 bracket: far below 1e-9.
    EXPECT_NEAR(jeffery_rate_factor(theta0, turned, t, gamma, r), k, 1e-9);
  }
}

TEST(CellRotation, RegimeFromShapeAndMembraneTurns) {
  // Measured (docs/coupling.md): moduli x 100, the shape and the membrane turned together;
  // physical moduli, the shape held within 11 deg while the membrane turned on.
  EXPECT_EQ(rotation_regime(27.0 * kDeg, 28.0 * kDeg), "tumbling");
  EXPECT_EQ(rotation_regime(116.0 * kDeg, 118.0 * kDeg), "tumbling");
  EXPECT_EQ(rotation_regime(11.0 * kDeg, 250.0 * kDeg), "tank-treading");
  EXPECT_EQ(rotation_regime(40.0 * kDeg, 200.0 * kDeg), "tank-treading");  // swinging widely, still slipping
  EXPECT_EQ(rotation_regime(5.0 * kDeg, 10.0 * kDeg), "undetermined");     // too short a window to tell
}

// SPDX-License-Identifier: MIT
// Equations of state: p(rho) and rho(p) are inverse; Tait and linear agree to first order
// (Eq. 3-18); the Tait sound speed is dp/drho.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/eos/eos.hpp"

using namespace hemosph::fluid;

TEST(Eos, RoundTrip) {
  const Eos tait = eos::Tait{1060.0, 12.0, 7.0, 50.0};
  const Eos linear = eos::Linear{1060.0, 12.0, 50.0};
  for (double rho = 1000.0; rho < 1120.0; rho += 3.7) {
    EXPECT_NEAR(eos_density(tait, eos_pressure(tait, rho)), rho, 1e-10 * rho);
    EXPECT_NEAR(eos_density(linear, eos_pressure(linear, rho)), rho, 1e-10 * rho);
  }
}

TEST(Eos, TaitLinearisesToLinearEq3_18) {
  const eos::Tait t{1000.0, 10.0, 7.0, 0.0};
  const eos::Linear l{1000.0, 10.0, 0.0};
  for (double d : {1e-4, 1e-3, 1e-2}) {
    const double rho = 1000.0 * (1.0 + d);
    // Eq. 3-18 to higher order: ((1 + d)^7 - 1) / (7 d) = 1 + 3 d + 5 d^2 + 5 d^3 + ...
    EXPECT_NEAR(t.pressure(rho) / l.pressure(rho), 1.0 + 3.0 * d + 5.0 * d * d, 6.0 * d * d * d);
  }
  EXPECT_DOUBLE_EQ(t.pressure(1000.0), 0.0);
}

TEST(Eos, TaitSoundSpeedIsPressureDerivative) {
  const eos::Tait t{1000.0, 10.0, 7.0, 0.0};
  for (double rho : {990.0, 1000.0, 1015.0}) {
    const double e = 1e-4;
    const double c2 = (t.pressure(rho + e) - t.pressure(rho - e)) / (2 * e);
    EXPECT_NEAR(t.sound_speed(rho), std::sqrt(c2), 1e-6 * t.sound_speed(rho));
  }
}

// The Tait power by repeated squaring for whole exponents: each multiplication rounds once, so
// x^16 (four squarings and the product) is within a few ulp of std::pow (1e-14 is ~45 ulp);
// other exponents go to std::pow itself.
TEST(Eos, WholePowerMatchesStdPow) {
  for (double x : {0.93, 0.999, 1.0, 1.0004, 1.07})
    for (double e : {1.0, 2.0, 3.0, 7.0, 16.0, 7.5, 0.5, 20.0})
      EXPECT_NEAR(eos::power(x, e) / std::pow(x, e), 1.0, 1e-14) << x << "^" << e;
}

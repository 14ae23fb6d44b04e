// SPDX-License-Identifier: MIT
// The driving force f(t) (sinusoid, tabulated period with wrap-around, inlet slab, controller scale)
// and the shifting displacement of Lind et al. (2012) with its free-surface factor (Eq. 4-14..4-17).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fluid/model.hpp"
#include "fluid/shifting_lind_2012.hpp"

using namespace hemosph::fluid;

TEST(Forcing, Sinusoid) {
  Forcing<2> f;
  f.mean = Vec<2>(2.0, 0.0);
  f.amplitude = Vec<2>(1.0, 0.5);
  f.period = 0.8;
  f.phase = std::numbers::pi / 2;
  for (double t : {0.0, 0.1, 0.37, 0.8, 1.9}) {
    const double s = std::sin(2 * std::numbers::pi * t / 0.8 + std::numbers::pi / 2);
    EXPECT_NEAR(f.at(t)[0], 2.0 + s, 1e-14);
    EXPECT_NEAR(f.at(t)[1], 0.5 * s, 1e-14);
  }
  EXPECT_DOUBLE_EQ(f.peak_magnitude(), 2.0 + std::sqrt(1.25));
  f.scale = 3.0;
  EXPECT_NEAR(f.at(0.0)[0], 9.0, 1e-14);
}

TEST(Forcing, TabulatedWaveformRepeatsAndInterpolates) {
  Forcing<3> f;
  f.period = 1.0;
  f.table_time = {0.1, 0.4, 0.6};
  f.table_value = {1.0, 4.0, -2.0};
  f.direction = Vec<3>(0, 1, 0);
  EXPECT_TRUE(f.periodic());
  EXPECT_NEAR(f.at(0.1)[1], 1.0, 1e-14);
  EXPECT_NEAR(f.at(0.25)[1], 2.5, 1e-14);   // between 0.1 and 0.4
  EXPECT_NEAR(f.at(0.5)[1], 1.0, 1e-14);    // between 0.4 and 0.6
  EXPECT_NEAR(f.at(0.85)[1], -0.5, 1e-14);  // 0.6 -> 1.1 (next period's first point): -2 + 0.25/0.5 * 3
  EXPECT_NEAR(f.at(0.05)[1], 0.7, 1e-14);   // before the first point: from (-0.4, -2) to (0.1, 1), 0.9 of the way
  EXPECT_NEAR(f.at(3.25)[1], f.at(0.25)[1], 1e-12);  // repeated with the period
  EXPECT_NEAR(f.at(0.25)[0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(f.peak_magnitude(), 4.0);
}

TEST(Forcing, InletSlabWrapsAroundThePeriodicAxis) {
  Forcing<2> f;
  f.slab = true;
  f.slab_start = 0.9;
  f.slab_thickness = 0.2;
  f.slab_wrap = 1.0;
  EXPECT_TRUE(f.applies(Vec<2>(0.95, 0.3)));
  EXPECT_TRUE(f.applies(Vec<2>(0.05, 0.3)));  // wraps past x = 1
  EXPECT_FALSE(f.applies(Vec<2>(0.15, 0.3)));
  EXPECT_FALSE(f.applies(Vec<2>(0.5, 0.3)));
}

TEST(Shifting, FickianDisplacementAndFreeSurfaceFactor) {
  const Vec<2> grad(3.0, -1.0);
  const double h = 0.01, u = 2.0, dt = 1e-3, A = 2.0;
  // Inside the fluid (div r = D): the full -A h |u| dt grad C (Eq. 4-10, 4-14).
  EXPECT_TRUE(lind_2012_shift<2>(grad, 2.0, u, h, dt, A, true).isApprox(-A * h * u * dt * grad));
  // At the free-surface threshold A_FST = 1.5 (2D) and below: nothing; halfway: half (Eq. 4-16).
  EXPECT_EQ(lind_2012_shift<2>(grad, 1.5, u, h, dt, A, true).norm(), 0.0);
  EXPECT_EQ(lind_2012_shift<2>(grad, 0.7, u, h, dt, A, true).norm(), 0.0);
  EXPECT_TRUE(lind_2012_shift<2>(grad, 1.75, u, h, dt, A, true).isApprox(-0.5 * A * h * u * dt * grad));
  // Without the correction the divergence is ignored; in 3D the threshold is 2.75.
  EXPECT_TRUE(lind_2012_shift<2>(grad, 0.7, u, h, dt, A, false).isApprox(-A * h * u * dt * grad));
  EXPECT_EQ(lind_2012_shift<3>(Vec<3>(1, 1, 1), 2.7, u, h, dt, A, true).norm(), 0.0);
}

// SPDX-License-Identifier: MIT
// The solver holds the optional per-particle fields only where the model uses them (the memory
// point of the throughput issue): an artificial-viscosity fluid with fixed walls holds no
// position_rate, start position, wall geometry or dynamic viscosity; the terms that read them hold
// them; and the symplectic step without the start position (x^{n+1} = x' + dt/2 v^{n+1}) follows the
// trajectory of the form with it (x^n + dt/2 (v^n + v^{n+1})) to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fluid/solver.hpp"
#include "tests/fluid/jittered_lattice.hpp"

using namespace hemosph::fluid;

namespace {

Model<3> box_model(ViscosityModel visc) {
  Model<3> m = water_like_model<3>(visc);
  m.artificial_alpha = 0.1;
  m.diffusion = DensityDiffusion::molteni_colagrossi_2009;
  return m;
}

std::unique_ptr<Solver<3>> periodic_box(const Model<3>& m, bool hold_rate) {
  Domain<3> d;
  const int n = 7;
  d.lo = Vec<3>::Zero();
  d.hi = Vec<3>::Constant(n * m.dp);
  d.periodic.fill(true);
  auto s = std::make_unique<Solver<3>>(m, d);
  if (hold_rate) s->particles().hold_position_rate();  // what a moving body asks for
  std::mt19937_64 rng(5);
  add_jittered_lattice(*s, n, 0.1, rng, [](std::mt19937_64&) { return 1e-3; });
  s->initialize();
  return s;
}

}  // namespace

TEST(FieldsByNeed, ArtificialViscosityWithFixedWallsHoldsNoneOfThem) {
  auto s = periodic_box(box_model(ViscosityModel::artificial), false);
  const ParticleSet<3>& p = s->particles();
  EXPECT_FALSE(p.position_rate.active());
  EXPECT_FALSE(p.position0.active());
  EXPECT_FALSE(p.wall_normal.active());
  EXPECT_FALSE(p.wall_distance.active());
  EXPECT_FALSE(p.viscosity.active());
  EXPECT_TRUE(p.velocity0.active());  // the corrector's v^n and rho^n stay
  EXPECT_TRUE(p.density0.active());
}

TEST(FieldsByNeed, TheTermsThatReadThemHoldThem) {
  // Morris's viscosity extrapolates through the wall surface and takes the particles' viscosity.
  auto morris = periodic_box(box_model(ViscosityModel::morris_1997), false);
  EXPECT_TRUE(morris->particles().wall_normal.active());
  EXPECT_TRUE(morris->particles().wall_distance.active());
  EXPECT_TRUE(morris->particles().viscosity.active());
  EXPECT_FALSE(morris->particles().position_rate.active());
  // With Adami's walls the viscosity reads their no-slip velocity, not the surface.
  Model<3> adami = box_model(ViscosityModel::morris_1997);
  adami.wall_model = WallModel::adami_2012;
  EXPECT_FALSE(periodic_box(adami, false)->particles().wall_normal.active());
  // XSPH moves fluid otherwise than by its velocity: position_rate, and the start position for it.
  Model<3> xsph = box_model(ViscosityModel::artificial);
  xsph.xsph_epsilon = 0.3;
  auto x = periodic_box(xsph, false);
  EXPECT_TRUE(x->particles().position_rate.active());
  EXPECT_TRUE(x->particles().position0.active());
  // The Darcy drag takes nu from the particles under any viscosity model.
  Model<3> darcy = box_model(ViscosityModel::artificial);
  darcy.inverse_permeability = 1e4;
  EXPECT_TRUE(periodic_box(darcy, false)->particles().viscosity.active());
  // Probes ask for the wall geometry through the model.
  Model<3> probed = box_model(ViscosityModel::artificial);
  probed.wall_geometry = true;
  EXPECT_TRUE(periodic_box(probed, false)->particles().wall_normal.active());
}

TEST(FieldsByNeed, SymplecticWithoutTheStartPositionFollowsTheSameTrajectory) {
  const Model<3> m = box_model(ViscosityModel::artificial);
  auto with = periodic_box(m, true);
  auto without = periodic_box(m, false);
  ASSERT_TRUE(with->particles().position0.active());
  ASSERT_FALSE(without->particles().position0.active());
  for (int k = 0; k < 100; ++k) {
    const double dt = with->advance(1e9);
    ASSERT_NEAR(without->advance(1e9), dt, 1e-9 * dt);  // the rates (and the step) agree to round-off...
  }
  // ...and positions that differ by the rounding of the two sums only: each step adds a few ulp of
  // the position (0.7 m box: 1e-16 m), which the flow amplifies over 100 steps to 2e-14 dp (measured),
  // far below 1e-10 dp; a wrong corrector (x' + dt v: measured failing) is off by ~dt v/2 = 2e-3 dp per step.
  double worst = 0.0;
  const auto& a = with->particles();
  const auto& b = without->particles();
  ASSERT_EQ(a.n_real, b.n_real);
  for (std::size_t i = 0; i < a.n_real; ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    worst = std::max(worst, (a.position[i] - b.position[i]).norm());
  }
  EXPECT_LT(worst, 1e-10 * m.dp) << worst;
  EXPECT_GT(with->time(), 0.0);
}

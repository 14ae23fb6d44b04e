// SPDX-License-Identifier: MIT
// The coupling layer between the SPH fluid and a Bullet rigid body (coupling/): action = reaction
// for every wall model and viscosity, conservation of momentum over many steps, no penetration, a
// body at rest stays at rest, a comoving body in uniform flow feels no force, determinism, and the
// added-mass limit of the explicit partitioned coupling.
#include <gtest/gtest.h>

#include <omp.h>
#include <cstdio>

#include "tests/coupling/disc_in_box.hpp"

using namespace hemosph;
using hemosph::test::coupled_step;
using hemosph::test::DiscBoxSpec;
using hemosph::test::make_disc_box;

namespace {

double fluid_momentum_scale(const fluid::ParticleSet<2>& p) {
  double s = 0.0;  // sum |m v|: the size of the terms whose sum must not move
  for (std::size_t i = 0; i < p.n_real; ++i) s += p.mass[i] * p.velocity[i].norm();
  return s;
}

}  // namespace

// Every fluid-marker pair term is equal and opposite: the fluid's force on the disc and the disc's
// on the fluid cancel to round-off on a disordered configuration with random velocities and a
// spinning, moving disc, for each wall model and viscosity model.
TEST(Coupling, ActionEqualsReactionForEveryPairType) {
  for (auto wall : {fluid::WallModel::dynamic, fluid::WallModel::adami_2012, fluid::WallModel::lennard_jones,
                    fluid::WallModel::monaghan_repulsive})
    for (auto visc : {fluid::ViscosityModel::artificial, fluid::ViscosityModel::morris_1997,
                      fluid::ViscosityModel::laminar_sps, fluid::ViscosityModel::monaghan_2005}) {
      DiscBoxSpec s;
      s.wall_model = wall;
      s.viscosity = visc;
      s.jitter = 0.15;
      s.speed = 1.0;  // fast enough that fluid particles come within the range of the repulsive walls
      s.disc_angular_velocity = 2.0;
      s.uniform = fluid::Vec<2>(0.2, -0.1);
      auto b = make_disc_box(s);
      for (int k = 0; k < 20; ++k) coupled_step(*b);
      const auto& L = b->layer.ledger();
      ASSERT_TRUE(L.has_fluid_side);
      EXPECT_GT(L.magnitude, 0.0) << "wall model " << static_cast<int>(wall) << " viscosity " << static_cast<int>(visc);
      // Round-off of sums of ~1e3 terms of mixed sign: 1e-13 of the summed magnitudes is ~500 ulp.
      EXPECT_LT(L.residual(), 1e-13) << "wall model " << static_cast<int>(wall) << " viscosity "
                                     << static_cast<int>(visc);
      EXPECT_LT(L.max_residual, 1e-13);
    }
}

// Under incompressible SPH the disc's markers feel the pressure in the symmetric form (the rates'
// p^n and the projection's increment) and the fluid's ledger side is its wall pairs in that form
// (fluid/pair_terms/boundary_ledger.hpp): the two cancel to round-off, for both explicit laminar
// viscosities, on the disordered, moving configuration above; and the fluid and the disc together
// keep their momentum (the projection removes the fluid pairs' residual uniformly). Measured: ledger
// 3.7e-16 / 6.4e-16, momentum 1.7e-16 / 2.1e-16 (Morris / Monaghan); with the rates' share left out
// the ledger reads 1.64, with the projection's wall pairs left out 1.37.
TEST(Coupling, ActionEqualsReactionUnderTheProjection) {
  for (auto visc : {fluid::ViscosityModel::morris_1997, fluid::ViscosityModel::monaghan_2005}) {
    DiscBoxSpec s;
    s.integrator = fluid::IntegratorKind::isph;
    s.viscosity = visc;
    s.jitter = 0.15;
    s.speed = 1.0;
    s.disc_angular_velocity = 2.0;
    s.uniform = fluid::Vec<2>(0.2, -0.1);
    auto b = make_disc_box(s);
    const fluid::Vec<2> p0 = b->layer.momentum(b->solver->particles());
    const double scale = fluid_momentum_scale(b->solver->particles());
    for (int k = 0; k < 20; ++k) coupled_step(*b);
    const auto& L = b->layer.ledger();
    ASSERT_TRUE(L.has_fluid_side);
    EXPECT_GT(L.magnitude, 0.0);
    // As above: round-off of sums of ~1e3 terms, 1e-13 of the summed magnitudes.
    EXPECT_LT(L.max_residual, 1e-13) << static_cast<int>(visc);
    const double drift = (b->layer.momentum(b->solver->particles()) - p0).norm() / scale;
    std::printf("viscosity %d: ledger %.3g, momentum drift %.3g of sum |m v|\n", static_cast<int>(visc), L.max_residual,
                drift);
    EXPECT_LT(drift, 1e-13);  // round-off, as the ledger
  }
}

// Fluid + free disc in a closed periodic box: the total momentum stays what it was over 400 steps
// (the disc takes exactly the impulse the fluid gives it, in the same step).
TEST(Coupling, MomentumOfFluidAndRigidBodyConserved) {
  DiscBoxSpec s;
  s.jitter = 0.1;
  s.speed = 0.3;
  s.disc_angular_velocity = 1.0;
  s.uniform = fluid::Vec<2>(0.3, 0.0);
  auto b = make_disc_box(s);
  const auto& p = b->solver->particles();
  const fluid::Vec<2> P0 = b->layer.momentum(p);
  const double scale = fluid_momentum_scale(p);
  const fluid::Vec<2> V0 = b->disc->velocity();
  for (int k = 0; k < 400; ++k) coupled_step(*b);
  const fluid::Vec<2> P = b->layer.momentum(p);
  // 400 steps of round-off of order 1e-16 of the summed impulses: far below 1e-12 of sum |m v|.
  EXPECT_LT((P - P0).norm(), 1e-12 * scale) << "P0 " << P0.transpose() << " P " << P.transpose();
  // The disc did exchange momentum with the fluid (the test is not vacuous).
  EXPECT_GT((b->disc->velocity() - V0).norm(), 1e-3);
}

// Over a long run with a disordered, moving fluid, no fluid particle gets inside the disc's surface
// (markers included: the disc is a closed wall to the fluid).
TEST(Coupling, NoFluidParticleCrossesTheBody) {
  DiscBoxSpec s;
  s.jitter = 0.1;
  s.speed = 0.5;
  s.uniform = fluid::Vec<2>(0.5, 0.25);
  auto b = make_disc_box(s);
  const auto& p = b->solver->particles();
  long inside = 0, steps = 0;
  const double R = s.radius;
  const double L = s.n * b->solver->model().dp;
  for (; steps < 1500; ++steps) {
    coupled_step(*b);
    const fluid::Vec<2> X = b->disc->position();
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      fluid::Vec<2> r = p.position[i] - X;
      for (int a = 0; a < 2; ++a) r[a] -= L * std::round(r[a] / L);
      // Inside the surface by more than half a spacing: through the first marker layer.
      if (r.norm() < R - 0.5 * b->solver->model().dp) ++inside;
    }
  }
  EXPECT_EQ(inside, 0) << "fluid particle-steps inside the disc over " << steps << " steps";
  // The disc travelled several radii through the fluid, so the count covers a real passage.
  EXPECT_GT(b->solver->time() * 0.5, 0.5 * R);
}

// A disc at rest in fluid at rest, off the lattice's symmetry: the start-up pressure noise of the
// lattice mismatch must not set it moving: after 1000 steps it has moved less than 1 % of a spacing.
TEST(Coupling, BodyAtRestStaysAtRest) {
  DiscBoxSpec s;
  s.centre = fluid::Vec<2>(1.637, 1.581);
  auto b = make_disc_box(s);
  const fluid::Vec<2> X0 = b->disc->position();
  for (int k = 0; k < 1000; ++k) coupled_step(*b);
  const double dp = b->solver->model().dp;
  EXPECT_LT((b->disc->position() - X0).norm(), 0.01 * dp);
  // Speed against the velocity scale of the case, the sound speed 10 m/s: a spurious force would
  // drive it at a fraction of c0 (pressure noise ~ rho0 c0^2 * 1e-3 over the disc).
  EXPECT_LT(b->disc->velocity().norm(), 1e-4 * b->solver->model().c0);
}

// Galilean invariance: fluid and disc in uniform motion are the rest state seen from a moving frame:
// the net force on the disc is the rest state's and its velocity stays the uniform one.
TEST(Coupling, ComovingBodyInUniformFlowFeelsNoNetForce) {
  DiscBoxSpec rest;                // centred on a lattice cell corner: the marker set is symmetric, zero net force
  rest.background_pressure = 1e4;  // Pa: the markers carry a pressure load whose net is zero
  DiscBoxSpec moving = rest;
  moving.uniform = fluid::Vec<2>(0.7, 0.4);
  auto a = make_disc_box(rest);
  auto b = make_disc_box(moving);
  for (int k = 0; k < 300; ++k) {
    coupled_step(*a);
    coupled_step(*b);
  }
  // Pressure force scale on the disc: rho0 c0^2 * 1e-3 (density noise) * 2R. Round-off of the
  // marker sum is ~1e-16 of sum |f| ~ 1e3 N; the net force must stay at that level.
  const double scale = b->layer.ledger().magnitude;
  EXPECT_LE(b->disc->force().norm(), 1e-12 * scale) << b->disc->force().transpose();
  EXPECT_LE(a->disc->force().norm(), 1e-12 * scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT((b->disc->velocity() - moving.uniform).norm(), 1e-10 * moving.uniform.norm());
}

// The same coupled run on one and on two threads gives bit-identical disc trajectories (every sum of
// the layer runs in marker order).
TEST(Coupling, DeterministicAcrossThreadCounts) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    DiscBoxSpec s;
    s.jitter = 0.1;
    s.speed = 0.3;
    s.n = 48;  // large enough for the parallel loops to engage
    s.centre = fluid::Vec<2>(2.4, 2.4);
    auto b = make_disc_box(s);
    for (int k = 0; k < 60; ++k) coupled_step(*b);
    return std::make_pair(b->disc->position(), b->disc->angular_velocity().z());
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(1);
  EXPECT_EQ(one.first.x(), two.first.x());
  EXPECT_EQ(one.first.y(), two.first.y());
  EXPECT_EQ(one.second, two.second);
}

// The added-mass limit of the explicit, partitioned coupling: a light body moves under the force of
// the previous evaluation, the fluid answers with a force proportional to the body's acceleration,
// and below a density ratio the exchange amplifies. Measured in this box (2000 steps, fluid speed
// scale 0.3 m/s, docs/coupling.md): peak disc speed 0.147 / 0.160 / 0.219 / 0.361 / 0.629 / 1.75 m/s at
// density ratios 0.15 / 0.1 / 0.085 / 0.07 / 0.05 / 0.03, and an oscillation growing ~1.5x per period up
// to the sound speed (10 m/s) at 0.01. The layer refuses free bodies below 0.1 (app/scene.cpp);
// neutrally buoyant bodies and cells (ratio ~1.1) are far from it.
TEST(Coupling, AddedMassLimitOfExplicitCoupling) {
  auto peak_speed = [](double ratio) {
    DiscBoxSpec s;
    s.jitter = 0.1;
    s.speed = 0.3;
    s.density_ratio = ratio;
    auto b = make_disc_box(s);
    double vmax = 0.0;
    for (int k = 0; k < 2000; ++k) {
      coupled_step(*b);
      vmax = std::max(vmax, b->disc->velocity().norm());
    }
    return vmax;
  };
  const double neutral = peak_speed(1.0), limit = peak_speed(0.1), light = peak_speed(0.01);
  // At the refused limit the disc moves like the fluid around it (speed scale 0.3 m/s): at most 2.5x
  // the neutrally buoyant disc's peak (measured 0.160 vs 0.073 m/s).
  EXPECT_LT(neutral, 0.3);
  EXPECT_LT(limit, 2.5 * neutral);
  // Ten times lighter the coupling is unstable: the disc is driven to a good fraction of the sound
  // speed (measured 10.5 m/s), 50x the fluid's speed scale.
  EXPECT_GT(light, 0.5 * 10.0);
}

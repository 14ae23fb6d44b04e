// SPDX-License-Identifier: MIT
// The neighbour lists with a skin (fluid/neighbours/verlet_list.hpp, used by the pair loop): they
// serve evaluations while no particle has moved half the skin, find every pair within the support
// then, and are rebuilt as soon as one particle has moved further.
#include <gtest/gtest.h>

#include <random>

#include "fluid/solver.hpp"
#include "tests/fluid/jittered_lattice.hpp"

using namespace hemosph::fluid;

namespace {

// n^3 water-like particles at dp = 0.1 m in a fully periodic box, lists with the given skin (a
// fraction of the support radius).
std::unique_ptr<Solver<3>> box(int n, double v_scale, double skin) {
  Model<3> m = water_like_model<3>(ViscosityModel::morris_1997);
  m.neighbour_skin = skin;
  Domain<3> d;
  d.lo = Vec<3>::Zero();
  d.hi = Vec<3>::Constant(n * m.dp);
  d.periodic.fill(true);
  auto s = std::make_unique<Solver<3>>(m, d);
  std::mt19937_64 rng(7);
  add_jittered_lattice(*s, n, v_scale, rng, [](std::mt19937_64&) { return 1e-3; });
  s->initialize();
  return s;
}

// Ordered pairs closer than the support, by testing every pair under the minimum image.
std::uint64_t brute_force_pairs(const Solver<3>& s) {
  const auto& p = s.particles();
  const double r2 = s.model().support_radius() * s.model().support_radius();
  std::uint64_t pairs = 0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    for (std::size_t j = 0; j < p.n_real; ++j)
      if (i != j && s.domain().separation(p.position[i], p.position[j]).squaredNorm() < r2) ++pairs;
  return pairs;
}

// The particle nearest to particle 0 that is outside the support but within support + d of it.
std::size_t just_outside(const Solver<3>& s, double d) {
  const auto& p = s.particles();
  const double r = s.model().support_radius();
  for (std::size_t j = 1; j < p.n_real; ++j) {
    const double dist = s.domain().separation(p.position[0], p.position[j]).norm();
    if (dist > r + 0.05 * d && dist < r + d) return j;
  }
  return p.n_real;
}

TEST(NeighbourList, ReusedWithinHalfTheSkinAndRebuiltPastIt) {
  auto s = box(8, 0.0, 0.5);  // at rest: only the moves made here count
  const double skin = 0.5 * s->model().support_radius();
  ASSERT_EQ(s->neighbour_rebuilds(), 1u);  // the first evaluation
  auto& p = s->particles();
  // Particle 0 moves 0.45 skin toward a particle that was beyond the support at the build; the pair
  // enters the support, and the list (which holds it: within support + skin) finds it.
  const std::size_t j = just_outside(*s, 0.4 * skin);
  ASSERT_LT(j, p.n_real) << "no particle in the shell the test needs";
  const Vec<3> towards = -s->domain().separation(p.position[0], p.position[j]).normalized();
  p.position[0] += 0.45 * skin * towards;
  s->advance(1e-9);  // dt so small that the step moves nothing else measurably
  EXPECT_EQ(s->neighbour_rebuilds(), 1u);
  EXPECT_GE(s->neighbour_reuses(), 1u);
  EXPECT_LT(s->domain().separation(p.position[0], p.position[j]).norm(), s->model().support_radius());
  EXPECT_EQ(s->current_rates().pairs, brute_force_pairs(*s));  // exact: a count
  // 0.1 skin further: 0.55 of the skin from where it was listed, past half the skin.
  p.position[0] += 0.1 * skin * towards;
  const auto rebuilds = s->neighbour_rebuilds();
  s->advance(1e-9);
  EXPECT_EQ(s->neighbour_rebuilds(), rebuilds + 1);
  EXPECT_EQ(s->current_rates().pairs, brute_force_pairs(*s));
}

TEST(NeighbourList, FindsEveryPairWithinTheSupportAsParticlesMove) {
  // Random velocities of 0.5 m/s (Mach 0.05): particles move ~0.3 % of the support per step, so the
  // lists (skin 0.1) serve several steps between rebuilds; at every evaluation the pair loop must
  // see exactly the pairs a search of all pairs finds.
  auto s = box(9, 0.5, 0.1);
  for (int step = 0; step < 40; ++step) {
    s->advance(1e9);
    ASSERT_EQ(s->current_rates().pairs, brute_force_pairs(*s)) << "step " << step;
  }
  EXPECT_GE(s->neighbour_rebuilds(), 3u);
  EXPECT_GE(s->neighbour_reuses(), 3 * s->neighbour_rebuilds());
}

}  // namespace

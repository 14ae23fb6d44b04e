// SPDX-License-Identifier: MIT
// The fluid alone in a fully periodic box: total momentum is conserved to round-off by every
// viscosity model and both weakly compressible integrators (the pair forces are antisymmetric), and the result is
// identical whatever the thread count; a free blob keeps its angular momentum with the central
// viscous form.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <random>

#include "fluid/parallel.hpp"
#include "fluid/solver.hpp"
#include "tests/fluid/jittered_lattice.hpp"

using namespace hemosph::fluid;

namespace {

// Water-like fluid at dp = 0.1 m, h = 1.3 dp, c0 = 10 m/s.
template <int D>
Model<D> test_model(ViscosityModel visc, IntegratorKind integ) {
  Model<D> m = water_like_model<D>(visc);
  m.integrator = integ;
  return m;
}

template <int D>
std::unique_ptr<Solver<D>> periodic_box(ViscosityModel visc, IntegratorKind integ, unsigned seed,
                                        int n = D == 2 ? 12 : 7) {
  Model<D> m = test_model<D>(visc, integ);
  m.artificial_alpha = 0.1;
  m.diffusion = DensityDiffusion::molteni_colagrossi_2009;
  m.xsph_epsilon = 0.3;
  Domain<D> d;
  d.lo = Vec<D>::Zero();
  d.hi = Vec<D>::Constant(n * m.dp);
  d.periodic.fill(true);
  auto s = std::make_unique<Solver<D>>(m, d);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  add_jittered_lattice(*s, n, 0.1, rng, [&](std::mt19937_64& r) { return 1e-3 * (1.0 + 0.5 * g(r) * g(r)); });
  s->initialize();
  return s;
}

template <int D>
void expect_momentum_conserved(ViscosityModel visc, IntegratorKind integ) {
  auto s = periodic_box<D>(visc, integ, 11);
  const Vec<D> P0 = total_momentum(s->particles());
  double scale = 0.0;  // sum |m v|: the size of the terms that cancel
  for (std::size_t i = 0; i < s->particles().n_real; ++i)
    scale += s->particles().mass[i] * s->particles().velocity[i].norm();
  for (int step = 0; step < 200; ++step) s->advance(1e9);
  const Vec<D> P = total_momentum(s->particles());
  // Each step adds round-off of order 1e-16 of the summed pair forces; 200 steps stay far below 1e-11.
  EXPECT_LT((P - P0).norm(), 1e-11 * scale)
      << "viscosity " << static_cast<int>(visc) << " integrator " << static_cast<int>(integ) << " " << D << "D";
  EXPECT_GT(s->time(), 0.0);
}

}  // namespace

// Every viscosity model of the name table (a new one is covered without editing this file), with
// the weakly compressible integrators. This box (Re ~ 1e4, a random flow) is outside what the
// incompressible scheme is for, and its pressure forces are not antisymmetric: its momentum in
// creeping flow is tested in tests/validation/test_isph.cpp.
TEST(Conservation, MomentumInPeriodicBox2D) {
  for (const auto& v : kViscosityModels)
    for (const auto& i : kIntegrators)
      if (i.value != IntegratorKind::isph) expect_momentum_conserved<2>(v.value, i.value);
}

TEST(Conservation, MomentumInPeriodicBox3D) {
  for (const auto& v : kViscosityModels) expect_momentum_conserved<3>(v.value, IntegratorKind::symplectic);
}

namespace {

// Total angular momentum about the origin (z component in 2D).
template <int D>
Vec<3> angular_momentum(const ParticleSet<D>& p) {
  Vec<3> L = Vec<3>::Zero();
  for (std::size_t i = 0; i < p.n_real; ++i) {
    Vec<3> x = Vec<3>::Zero(), v = Vec<3>::Zero();
    x.head<D>() = p.position[i];
    v.head<D>() = p.velocity[i];
    L += p.mass[i] * x.cross(v);
  }
  return L;
}

// A free blob of viscous fluid (no walls, no periodic sides) with random velocities: the change of
// its angular momentum over 100 steps, relative to sum |m x v| (the size of the terms that cancel).
template <int D>
double angular_momentum_drift(ViscosityModel visc) {
  const Model<D> m = test_model<D>(visc, IntegratorKind::symplectic);
  Domain<D> d;
  d.lo = Vec<D>::Constant(-2.0);
  d.hi = Vec<D>::Constant(3.0);
  Solver<D> s(m, d);
  std::mt19937_64 rng(3);
  add_jittered_lattice(s, D == 2 ? 10 : 6, 0.1, rng, [](std::mt19937_64&) { return 1.0; });
  s.initialize();
  auto moment_scale = [](const ParticleSet<D>& p) {
    double sum = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i) sum += p.mass[i] * p.position[i].norm() * p.velocity[i].norm();
    return sum;
  };
  const Vec<3> L0 = angular_momentum(s.particles());
  const double scale = moment_scale(s.particles());
  for (int step = 0; step < 100; ++step) s.advance(1e9);
  return (angular_momentum(s.particles()) - L0).norm() / scale;
}

}  // namespace

// The central form of Monaghan (2005), the default for free bodies and cells, exists for this: its
// pair force lies along r_ij, so angular momentum is conserved, where the Morris form's (along
// v_ij) is not. Round-off over 100 steps stays below 1e-12 of the moments that cancel; the Morris
// form loses far more in the same blob (its viscous torques do not cancel pair by pair).
TEST(Conservation, CentralViscosityConservesAngularMomentum) {
  const double central_2d = angular_momentum_drift<2>(ViscosityModel::monaghan_2005);
  const double central_3d = angular_momentum_drift<3>(ViscosityModel::monaghan_2005);
  const double morris = angular_momentum_drift<2>(ViscosityModel::morris_1997);
  std::printf("  angular momentum drift: central 2D %.3g, 3D %.3g; Morris 2D %.3g\n", central_2d, central_3d, morris);
  EXPECT_LT(central_2d, 1e-12);
  EXPECT_LT(central_3d, 1e-12);
  EXPECT_GT(morris, 1e3 * central_2d);
}

// 14^3 = 2744 particles with ~50 neighbours: above kParallelPairs, so the pair loops run in parallel
// with dynamically scheduled chunks (kPairChunk), which two runs on two threads hand out differently.
TEST(Determinism, SameResultForOneAndTwoThreads) {
  ASSERT_GT(14.0 * 14.0 * 14.0 * 50.0, kParallelPairs);
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = periodic_box<3>(ViscosityModel::morris_1997, IntegratorKind::symplectic, 5, 14);
    for (int step = 0; step < 50; ++step) s->advance(1e9);
    EXPECT_GE(s->neighbour_rebuilds(), 2u);  // lists rebuilt and reused in between (verlet_list.hpp)
    EXPECT_GT(s->neighbour_reuses(), s->neighbour_rebuilds());
    return state_by_id(s->particles());
  };
  const int before = omp_get_max_threads();
  const auto one = run(1), two = run(2), two_again = run(2);
  omp_set_num_threads(before);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(one[k], two[k]) << "entry " << k;  // bit for bit: each particle gathers its own sums
    ASSERT_EQ(two[k], two_again[k]) << "entry " << k;
  }
}

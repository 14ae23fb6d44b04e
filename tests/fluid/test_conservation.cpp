// SPDX-License-Identifier: MIT
// The fluid alone in a fully periodic box: total momentum is conserved to round-off by every
// viscosity model and both integrators (the pair forces are antisymmetric), and the result is
// identical whatever the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "fluid/solver.hpp"
#include "tests/fluid/jittered_lattice.hpp"

using namespace hemosph::fluid;

namespace {

template <int D>
std::unique_ptr<Solver<D>> periodic_box(ViscosityModel visc, IntegratorKind integ, unsigned seed) {
  Model<D> m;
  m.dp = 0.1;
  m.h = 1.3 * m.dp;
  m.rho0 = 1000.0;
  m.c0 = 10.0;
  m.eos = eos::Tait{m.rho0, m.c0, 7.0, 0.0};
  m.viscosity = visc;
  m.artificial_alpha = 0.1;
  m.diffusion = DensityDiffusion::molteni_colagrossi_2009;
  m.xsph_epsilon = 0.3;
  m.integrator = integ;
  Domain<D> d;
  const int n = D == 2 ? 12 : 7;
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
  for (std::size_t i = 0; i < s->particles().n_real; ++i) scale += s->particles().mass[i] * s->particles().velocity[i].norm();
  for (int step = 0; step < 200; ++step) s->advance(1e9);
  const Vec<D> P = total_momentum(s->particles());
  // Each step adds round-off of order 1e-16 of the summed pair forces; 200 steps stay far below 1e-11.
  EXPECT_LT((P - P0).norm(), 1e-11 * scale) << "viscosity " << static_cast<int>(visc) << " integrator "
                                             << static_cast<int>(integ) << " " << D << "D";
  EXPECT_GT(s->time(), 0.0);
}

}  // namespace

TEST(Conservation, MomentumInPeriodicBox2D) {
  for (auto v : {ViscosityModel::artificial, ViscosityModel::morris_1997, ViscosityModel::laminar_sps})
    for (auto i : {IntegratorKind::symplectic, IntegratorKind::verlet}) expect_momentum_conserved<2>(v, i);
}

TEST(Conservation, MomentumInPeriodicBox3D) {
  for (auto v : {ViscosityModel::artificial, ViscosityModel::morris_1997, ViscosityModel::laminar_sps})
    expect_momentum_conserved<3>(v, IntegratorKind::symplectic);
}

TEST(Determinism, SameResultForOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = periodic_box<3>(ViscosityModel::morris_1997, IntegratorKind::symplectic, 5);
    for (int step = 0; step < 50; ++step) s->advance(1e9);
    std::vector<double> state;
    const auto& p = s->particles();
    std::vector<std::size_t> by_id(p.n_real);
    for (std::size_t i = 0; i < p.n_real; ++i) by_id[p.id[i]] = i;
    for (std::size_t i : by_id) {
      for (int a = 0; a < 3; ++a) state.push_back(p.position[i][a]);
      for (int a = 0; a < 3; ++a) state.push_back(p.velocity[i][a]);
      state.push_back(p.density[i]);
    }
    return state;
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

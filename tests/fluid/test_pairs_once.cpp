// SPDX-License-Identifier: MIT
// Each pair evaluated once (fluid/pairs_once_loop.hpp): the slabs keep every pair within the lists'
// radius in one slab or two neighbouring ones (fluid/neighbours/pair_slabs.hpp); the half lists hold
// each pair of particles of the run exactly once and every pair with a periodic image as the full
// lists do (fluid/neighbours/verlet_list.hpp); the rates of particles of unequal masses, walls
// among them, agree with the gathering loop's to round-off (each term's share of j uses i's mass);
// and a run gives the same state bit for bit on one and two threads.
// (tests/fluid/test_vector_pair_loop.cpp compares the loops on the shipped cases' methods.)
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "fluid/neighbours/pair_slabs.hpp"
#include "fluid/pair_terms/term_set.hpp"
#include "fluid/parallel.hpp"
#include "fluid/solver.hpp"
#include "fluid/vector_pair_loop.hpp"
#include "tests/fluid/jittered_lattice.hpp"

using namespace hemosph::fluid;

namespace {

// A periodic box of n^3 jittered particles (images on every side), masses 0.8-1.2 of rho0 dp^3, and
// with walls: every particle of the lattice plane k_x = 0 a boundary particle (walls inside the box
// do not matter to a comparison of loops). Artificial viscosity and Molteni-Colagrossi diffusion.
std::unique_ptr<Solver<3>> box(int n, unsigned seed, bool walls, PairEvaluation pairs) {
  Model<3> m = water_like_model<3>(ViscosityModel::artificial);
  m.artificial_alpha = 0.1;
  m.diffusion = DensityDiffusion::molteni_colagrossi_2009;
  m.pairs = pairs;
  Domain<3> d;
  d.lo = Vec<3>::Zero();
  d.hi = Vec<3>::Constant(n * m.dp);
  d.periodic.fill(true);
  auto s = std::make_unique<Solver<3>>(m, d);
  std::mt19937_64 rng(seed);
  add_jittered_lattice(*s, n, 0.1, rng, [](std::mt19937_64&) { return 0.0; });
  std::uniform_real_distribution<double> u(0.8, 1.2);
  auto& p = s->particles();
  for (std::size_t i = 0; i < p.n_real; ++i) {
    p.mass[i] *= u(rng);
    if (walls && p.position[i][0] < m.dp) {
      p.kind[i] = static_cast<std::uint8_t>(Kind::boundary);
      p.velocity[i] = Vec<3>::Zero();
    }
  }
  s->initialize();
  return s;
}

// The listed pairs, by ids: (i, j) of two particles of the run, and (i, j's source) of an image.
struct ListedPairs {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> real, image;
};
ListedPairs listed(const Solver<3>& s) {
  const auto& p = s.particles();
  const auto& list = s.neighbour_list();
  ListedPairs l;
  for (std::size_t i = 0; i < p.n_real; ++i)
    for (const std::uint32_t* j = list.begin(i); j != list.end(i); ++j)
      (*j < p.n_real ? l.real : l.image).emplace_back(p.id[i], p.id[*j]);
  std::sort(l.real.begin(), l.real.end());
  std::sort(l.image.begin(), l.image.end());
  return l;
}

}  // namespace

TEST(PairSlabs, PairsWithinTheRadiusLieInOneOrNeighbouringSlabs) {
  // 4000 random points in a 1 x 1 x 3 box, radius 0.2: slabs along z (the cell lists' slowest axis).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<3>> x(4000);
  for (auto& v : x) v = Vec<3>(u(rng), u(rng), 3.0 * u(rng));
  const double radius = 0.2;
  PairSlabs<3> slabs;
  slabs.assign(x.data(), x.size(), radius);
  // 3 / 0.2 = 15 slabs at most (each at least the radius thick); 64 wanted: 15.
  EXPECT_EQ(slabs.count(), 15u);
  std::vector<int> seen(x.size(), 0);
  for (std::size_t s = 0; s < slabs.count(); ++s)
    for (const std::uint32_t* i = slabs.begin(s); i != slabs.end(s); ++i) {
      ++seen[*i];
      EXPECT_EQ(slabs.slab(*i), s);
      if (i + 1 != slabs.end(s)) {
        EXPECT_LT(*i, *(i + 1)) << "members in index order";
      }
    }
  for (int k : seen) ASSERT_EQ(k, 1) << "every point in exactly one slab";
  int far = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if ((x[i] - x[j]).norm() < radius) {
        const auto a = slabs.slab(i), b = slabs.slab(j);
        far += (a > b ? a - b : b - a) > 1;
      }
  EXPECT_EQ(far, 0);
}

TEST(PairsOnce, HalfListsHoldEachPairOnceAndTheImagesAsTheFullLists) {
  auto s = box(9, 7, true, PairEvaluation::both);
  (void)s->current_rates();
  ASSERT_FALSE(s->pairs_once());
  const ListedPairs full = listed(*s);
  s->set_pairs(PairEvaluation::once);
  (void)s->current_rates();
  ASSERT_TRUE(s->pairs_once());
  const ListedPairs half = listed(*s);
  ASSERT_GT(full.image.size(), 0u) << "the box has periodic images";
  EXPECT_EQ(half.image, full.image);
  // Each unordered pair of the full lists (wall-wall pairs are in neither) exactly once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (auto [i, j] : full.real) count[{std::min(i, j), std::max(i, j)}] = 0;
  for (auto [i, j] : half.real) {
    auto it = count.find({std::min(i, j), std::max(i, j)});
    ASSERT_NE(it, count.end()) << "a half list's pair the full lists lack";
    ++it->second;
  }
  EXPECT_EQ(2 * half.real.size(), full.real.size());
  for (const auto& [pair, k] : count) ASSERT_EQ(k, 1) << pair.first << "-" << pair.second;
}

TEST(PairsOnce, UnequalMassesAndWallsAgreeWithTheGatheringLoop) {
  auto s = box(10, 5, true, PairEvaluation::both);
  for (int k = 0; k < 5; ++k) s->advance(1e9);  // pressures and velocities vary
  auto rates = [&](PairLoop loop, PairEvaluation pairs) {
    s->set_pair_loop(loop);
    s->set_pairs(pairs);
    const std::uint64_t n_pairs = s->current_rates().pairs;
    const auto& p = s->particles();
    std::vector<double> r(4 * p.n_real);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      for (int a = 0; a < 3; ++a) r[4 * p.id[i] + a] = p.acceleration[i][a];
      r[4 * p.id[i] + 3] = p.density_rate[i];
    }
    return std::make_pair(n_pairs, r);
  };
  const auto [pairs_ref, ref] = rates(PairLoop::scalar, PairEvaluation::both);
  // The largest acceleration and density rate: the sums do not cancel in this random state.
  double acc_scale = 0.0, drho_scale = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    double& scale = k % 4 == 3 ? drho_scale : acc_scale;
    scale = std::max(scale, std::abs(ref[k]));
  }
  std::vector<PairLoop> loops{PairLoop::scalar};
  if (best_vector_isa()) loops.push_back(PairLoop::automatic);
  for (PairLoop loop : loops) {
    const auto [pairs, once] = rates(loop, PairEvaluation::once);
    ASSERT_TRUE(s->pairs_once());
    EXPECT_EQ(pairs, pairs_ref);
    double acc = 0.0, drho = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      double& diff = k % 4 == 3 ? drho : acc;
      diff = std::max(diff, std::abs(once[k] - ref[k]));
    }
    // The sums' order differs (about 60 terms a particle): round-off of 1e-14 of the largest term
    // (the sums do not cancel in this random state); a share with the wrong mass is 10-20 % off.
    EXPECT_LT(acc, 1e-13 * acc_scale) << (loop == PairLoop::scalar ? "scalar" : "vector");
    EXPECT_LT(drho, 1e-13 * drho_scale) << (loop == PairLoop::scalar ? "scalar" : "vector");
  }
}

// Large enough for the pair loop to run in parallel; the slabs are handed out dynamically, so two
// runs on two threads give the slabs to the threads differently.
TEST(PairsOnce, SameStateBitForBitOnOneAndTwoThreads) {
  ASSERT_GT(14.0 * 14.0 * 14.0 * 50.0, kParallelPairs);
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = box(14, 9, true, PairEvaluation::once);  // 4 slabs: automatic would keep full lists
    for (int step = 0; step < 50; ++step) s->advance(1e9);
    EXPECT_TRUE(s->pairs_once());
    EXPECT_GE(s->neighbour_rebuilds(), 2u);
    return state_by_id(s->particles());
  };
  const int before = omp_get_max_threads();
  const auto one = run(1), two = run(2), two_again = run(2);
  omp_set_num_threads(before);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(one[k], two[k]) << "entry " << k;
    ASSERT_EQ(two[k], two_again[k]) << "entry " << k;
  }
}

// SPDX-License-Identifier: MIT
// The cell-key neighbour search (with periodic images) finds exactly the pairs of the all-pairs
// reference search, on random sets in 2D and 3D, with and without periodic axes.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "fluid/neighbours/all_pairs.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/neighbours/periodic_images.hpp"

using namespace hemosph::fluid;

namespace {

template <int D>
void compare_with_all_pairs(std::array<bool, D> periodic, unsigned seed, std::size_t n, double radius) {
  Domain<D> domain;
  domain.lo = Vec<D>::Zero();
  for (int a = 0; a < D; ++a) domain.hi[a] = 1.0 + 0.1 * a;
  domain.periodic = periodic;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet<D> p;
  std::vector<Vec<D>> x;
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> xi;
    for (int a = 0; a < D; ++a) xi[a] = domain.lo[a] + u(rng) * (domain.hi[a] - domain.lo[a]);
    x.push_back(xi);
    p.add(Kind::fluid, xi, 1.0, 1.0, 0.0);
  }
  build_periodic_images(p, domain, radius);
  CellList<D> cells;
  cells.configure(domain.lo - Vec<D>::Constant(radius), domain.hi + Vec<D>::Constant(radius), radius);
  ASSERT_FALSE(cells.build(p.position.data().data(), p.n_total).has_value());

  const auto reference = all_pairs_neighbours<D>(x, domain, radius);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::multiset<std::uint32_t> found;
    cells.for_each_neighbour(p.position[i], radius, [&](std::uint32_t j, const Vec<D>& r, double r2) {
      EXPECT_NEAR(r2, (p.position[i] - p.position[j]).squaredNorm(), 1e-15);
      EXPECT_LT(r.norm(), radius);
      if (j != i) found.insert(j < n ? j : p.image_source[j - n]);
    });
    const std::multiset<std::uint32_t> expected(reference[i].begin(), reference[i].end());
    ASSERT_EQ(found, expected) << "particle " << i;
    pairs += found.size();
  }
  EXPECT_GT(pairs, n);  // the test set is dense enough to have neighbours
}

}  // namespace

TEST(Neighbours, MatchAllPairs2D) { compare_with_all_pairs<2>({false, false}, 1, 800, 0.08); }
TEST(Neighbours, MatchAllPairs2DPeriodicX) { compare_with_all_pairs<2>({true, false}, 2, 800, 0.08); }
TEST(Neighbours, MatchAllPairs2DPeriodicBoth) { compare_with_all_pairs<2>({true, true}, 3, 800, 0.08); }
TEST(Neighbours, MatchAllPairs3D) { compare_with_all_pairs<3>({false, false, false}, 4, 1500, 0.15); }
TEST(Neighbours, MatchAllPairs3DPeriodicXZ) { compare_with_all_pairs<3>({true, false, true}, 5, 1500, 0.15); }
TEST(Neighbours, MatchAllPairs3DFullyPeriodic) { compare_with_all_pairs<3>({true, true, true}, 6, 1500, 0.15); }
// A periodic length under twice the radius: particles need images on both sides.
TEST(Neighbours, MatchAllPairsShortPeriod) { compare_with_all_pairs<2>({true, true}, 7, 300, 0.6); }

TEST(Neighbours, ParticleOutsideGridIsReported) {
  CellList<2> cells;
  cells.configure(Vec<2>(0, 0), Vec<2>(1, 1), 0.1);
  std::vector<Vec<2>> x = {Vec<2>(0.5, 0.5), Vec<2>(3.0, 0.5), Vec<2>(0.5, std::nan(""))};
  const auto bad = cells.build(x.data(), x.size());
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(*bad, 1u);
}

TEST(Neighbours, KeysAreSortedByCellThenIndex) {
  CellList<3> cells;
  cells.configure(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), 0.25);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<3>> x(500);
  for (auto& xi : x) xi = Vec<3>(u(rng), u(rng), u(rng));
  ASSERT_FALSE(cells.build(x.data(), x.size()).has_value());
  const auto& order = cells.order();
  // Cells of half the radius (0.125), origin two cells below lo: 8 + 4 = 12 cells per axis.
  auto cell = [&](const Vec<3>& p) {
    const auto c = ((p.array() + 0.25) / 0.125).floor();
    return static_cast<long>(c[0]) + 12 * (static_cast<long>(c[1]) + 12 * static_cast<long>(c[2]));
  };
  for (std::size_t k = 1; k < order.size(); ++k) {
    const long a = cell(x[order[k - 1]]), b = cell(x[order[k]]);
    ASSERT_TRUE(a < b || (a == b && order[k - 1] < order[k])) << k;
  }
}

// SPDX-License-Identifier: MIT
// The slab decomposition of the multi-rank plan (fluid/decomposition/slab_decomposition.hpp): on a
// lattice the counts are exact (every number below is counted by hand from the planes), cuts fall
// between planes, the halos reach `reach` past each side (through the periodic wrap where there is
// one), and a rank count the planes cannot serve is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/decomposition/slab_decomposition.hpp"

using hemosph::fluid::decompose_slabs;

namespace {
// `planes` planes x = (k + 1/2) dp, dp = 1, each of `per_plane` particles.
std::vector<double> lattice(int planes, int per_plane) {
  std::vector<double> x;
  for (int k = 0; k < planes; ++k)
    for (int j = 0; j < per_plane; ++j) x.push_back(k + 0.5);
  return x;
}
}  // namespace

TEST(SlabDecomposition, EvenLatticeSplitsBetweenPlanesWithExactHalos) {
  // 40 planes of 100, 4 ranks: 10 planes each; reach 2.6 spacings takes 3 planes (x - 0.5 within 2.6).
  const auto s = decompose_slabs(lattice(40, 100), 4, 2.6);
  ASSERT_EQ(s.ranks(), 4u);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(s.owned[r], 1000u) << r;
  EXPECT_DOUBLE_EQ(s.bounds[1], 10.0);
  EXPECT_DOUBLE_EQ(s.bounds[2], 20.0);
  EXPECT_EQ(s.halo[0], 300u);  // only above: planes 10, 11, 12
  EXPECT_EQ(s.halo[1], 600u);
  EXPECT_EQ(s.halo[2], 600u);
  EXPECT_EQ(s.halo[3], 300u);
  EXPECT_DOUBLE_EQ(s.imbalance(), 0.0);
  EXPECT_DOUBLE_EQ(s.halo_fraction(), 1800.0 / 4000.0);
}

TEST(SlabDecomposition, PeriodicAxisWrapsTheEndRanksHalos) {
  const auto s = decompose_slabs(lattice(40, 100), 4, 2.6, std::make_pair(0.0, 40.0));
  for (int r = 0; r < 4; ++r) EXPECT_EQ(s.halo[r], 600u) << r;  // the end ranks see each other
  // One rank: its halo is its periodic images, 3 planes at each end.
  const auto one = decompose_slabs(lattice(40, 100), 1, 2.6, std::make_pair(0.0, 40.0));
  EXPECT_EQ(one.owned[0], 4000u);
  EXPECT_EQ(one.halo[0], 600u);
  // Without a period one rank receives nothing.
  EXPECT_EQ(decompose_slabs(lattice(40, 100), 1, 2.6).halo[0], 0u);
}

TEST(SlabDecomposition, UnevenPlanesBalanceToWithinAPlane) {
  // A stenosis-like profile: planes of 100 particles except 10 narrow ones of 25 in the middle
  // (planes 15-24); 3 ranks of 3250 / 3 = 1083.3 each. A cut between planes misses the quantile by at
  // most half a plane: the largest rank is within 50 particles (one half plane of 100) of the mean.
  std::vector<double> x;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < (k >= 15 && k < 25 ? 25 : 100); ++j) x.push_back(k + 0.5);
  const auto s = decompose_slabs(x, 3, 2.6);
  EXPECT_EQ(s.total(), 3250u);
  EXPECT_LE(static_cast<double>(s.max_owned()), 3250.0 / 3.0 + 50.0);
  for (std::size_t r = 0; r + 1 < s.bounds.size(); ++r) EXPECT_LT(s.bounds[r], s.bounds[r + 1]);
  for (std::size_t r = 1; r + 1 < s.bounds.size(); ++r)  // every cut between two planes
    EXPECT_DOUBLE_EQ(s.bounds[r] - std::floor(s.bounds[r]), 0.0) << s.bounds[r];
}

TEST(SlabDecomposition, RefusesMoreSlabsThanPlanes) {
  EXPECT_NO_THROW(decompose_slabs(lattice(4, 10), 4, 1.0));
  EXPECT_THROW(decompose_slabs(lattice(4, 10), 5, 1.0), std::invalid_argument);
  EXPECT_THROW(decompose_slabs(lattice(4, 10), 0, 1.0), std::invalid_argument);
}

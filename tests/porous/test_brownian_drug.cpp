// SPDX-License-Identifier: MIT
// Drug particles as Brownian clusters (fluid/brownian_drug.hpp) in a matrix of overlapping grains
// (bodies/porous/overlapping_grains.hpp): free-space moments against the exact Gaussian, the
// matrix's porosity against exp(-n v), no particle ever inside a grain, the same run on 1 and 2
// threads, and the Einstein drift of the dissertation's force per particle.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "bodies/porous/overlapping_grains.hpp"
#include "fluid/brownian_drug.hpp"

namespace {

using hemosph::bodies::OverlappingGrains;
using hemosph::fluid::BrownianDrug;
using hemosph::fluid::DrugContainer;
using hemosph::fluid::NoGrains;
using V2 = hemosph::fluid::Vec<2>;

DrugContainer<2> big_box() {
  DrugContainer<2> b;
  b.lo = V2(-1.0, -1.0);
  b.hi = V2(1.0, 1.0);
  return b;
}

TEST(BrownianDrug, FreeSpaceMeanAndVarianceAreExact) {
  // N particles from the origin, far from the walls (2 m box, spread 1.4 mm): the displacement is
  // Gaussian with mean u t and variance 2 D t per axis for any step, so 50 steps of 20 ms suffice.
  const std::size_t n = 40000;
  const double D = 1e-8, t = 1.0;
  const V2 u(1e-4, -2e-4);
  BrownianDrug<2> drug(std::vector<V2>(n, V2::Zero()), D, u, big_box(), 7);
  for (int s = 0; s < 50; ++s) drug.advance(t / 50, NoGrains<2>{});
  V2 mean = V2::Zero();
  for (const auto& x : drug.positions()) mean += x;
  mean /= n;
  V2 var = V2::Zero();
  for (const auto& x : drug.positions()) var += (x - mean).cwiseProduct(x - mean);
  var /= n - 1;
  const double sigma_mean = std::sqrt(2.0 * D * t / n);             // standard error of the mean
  const double sigma_var = 2.0 * D * t * std::sqrt(2.0 / (n - 1));  // of a Gaussian's sample variance
  for (int a = 0; a < 2; ++a) {
    // 4 standard errors: a correct walk fails about once in 16 000 runs (and the seed is fixed).
    EXPECT_NEAR(mean[a], u[a] * t, 4.0 * sigma_mean) << "axis " << a;
    EXPECT_NEAR(var[a], 2.0 * D * t, 4.0 * sigma_var) << "axis " << a;
  }
  EXPECT_EQ(drug.blocked_moves(), 0u);
}

TEST(OverlappingGrains, PorosityIsExpMinusNv) {
  // Periodic box: the Boolean model's porosity is exp(-n v) exactly in expectation; with ~7000
  // grains the realisation's coverage fluctuates by ~0.003, the Monte Carlo estimate (1e5 points) by
  // 0.0016: 0.01 is over 3 of both together.
  for (double eps : {0.5, 0.7}) {
    OverlappingGrains<2> g(V2(0, 0), V2(1e-3, 1e-3), {true, true}, eps, 5e-6, 3);
    EXPECT_NEAR(g.sampled_porosity(100000, 11), eps, 0.01) << g.centres().size() << " grains";
  }
  // Along walls the centres fill the box grown by a radius: no open layer next to the wall. The
  // strip within a radius of the x = 0 wall has the porosity of the bulk.
  OverlappingGrains<2> w(V2(0, 0), V2(1e-3, 1e-3), {false, true}, 0.5, 2e-5, 4);
  std::size_t open = 0, total = 0;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 500; ++j, ++total)
      if (w.find(V2((i + 0.5) * 1e-7, (j + 0.5) * 2e-6)) < 0) ++open;
  // 20 um x 1 mm strip: ~25 grains reach across it, coverage fluctuates by ~0.05.
  EXPECT_NEAR(static_cast<double>(open) / total, 0.5, 0.12);
}

TEST(OverlappingGrains, MirrorLeavesTheGrainAtTheSameDistance) {
  OverlappingGrains<2> g(V2(0, 0), V2(1e-3, 1e-3), {true, true}, 0.95, 1e-5, 5);
  const V2 c = g.centres()[0];
  const V2 inside = c + V2(0.6e-5, 0.6e-5);  // |d| = 8.49 um, 1.51 um under the surface
  ASSERT_EQ(g.find(inside) >= 0, true);
  const V2 m = g.mirror(static_cast<int>(0), inside);
  EXPECT_NEAR((m - c).norm(), 1e-5 + (1e-5 - (inside - c).norm()), 1e-15);
  EXPECT_NEAR((m - c).normalized().dot((inside - c).normalized()), 1.0, 1e-12);
}

TEST(BrownianDrug, NeverInsideAGrainAndTheSameOnAnyThreadCount) {
  // A dense matrix (porosity 0.45, near the 2D percolation threshold) and steps of a fifth of the
  // radius (the default is a tenth): many steps end inside grains and are mirrored or refused.
  DrugContainer<2> box;
  box.lo = V2(0, 0);
  box.hi = V2(5e-4, 5e-4);
  box.periodic = {true, false};
  OverlappingGrains<2> g(box.lo, box.hi, box.periodic, 0.45, 1e-5, 9);
  std::vector<V2> start;
  for (int i = 0; start.size() < 1500; ++i) {
    const V2 x((i % 97 + 0.5) * 5e-4 / 97, (i / 97 % 89 + 0.5) * 5e-4 / 89);
    if (g.find(x) < 0) start.push_back(x);
  }
  const double D = 1.38e-8, step = 0.2e-5;
  const double dt = step * step / (2 * D);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    BrownianDrug<2> drug(start, D, V2(0, -3e-5), box, 21);
    std::size_t inside = 0, outside = 0;
    for (int s = 0; s < 1000; ++s) {
      drug.advance(dt, g);
      if (s % 50 == 0)
        for (const auto& x : drug.positions()) {
          inside += g.find(x) >= 0;
          outside += x[1] < box.lo[1] || x[1] > box.hi[1];
        }
    }
    EXPECT_EQ(inside, 0u);
    EXPECT_EQ(outside, 0u);
    EXPECT_GT(drug.blocked_moves(), 0u);  // the refusal path was exercised
    return drug.positions();
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i], two[i]) << "particle " << i;
  omp_set_num_threads(1);
}

TEST(BrownianDrug, EinsteinDriftOfTheStudysForce) {
  // 0.0005 N on each of 1200 particles sharing 1.072e-9 mol (dissertation 3.5.2): n = 5.3798e11
  // molecules each; u = F D / (n k_B T) at 310 K = 6.9e-12 / (5.3798e11 x 4.2800e-21) = 2.9967e-3 m/s.
  const double n = 1.072e-9 * 6.02214076e23 / 1200.0;
  EXPECT_NEAR(hemosph::fluid::drift_from_force(5e-4, 1.38e-8, n, 310.0), 2.9967e-3, 1e-7);
}

}  // namespace

// SPDX-License-Identifier: MIT
// The membrane barrier (coupling/membrane_barrier.hpp) and the nearest point on a triangle it
// measures with (bodies/cells/closest_point_on_triangle.hpp), on a regular tetrahedron: the push
// equals beta c0^2 / r0 (1 - s / r0) along the outward normal, one-sided (a particle inside is
// pushed out), nothing beyond the range, and the reactions on the nodes balance the fluid's push.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "bodies/cells/closest_point_on_triangle.hpp"
#include "coupling/membrane_barrier.hpp"

namespace hemosph {
namespace {

using Eigen::Vector3d;

TEST(ClosestPointOnTriangle, MatchesADenseSampleOfTheTriangleInEveryRegion) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0.3, 0.8, 0.2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  constexpr int kSide = 400;  // the sample's spacing 1/400: its nearest point is within ~2.5e-3
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d x(u(rng), u(rng), u(rng) - 0.5);
    const auto tp = bodies::closest_point_on_triangle(x, a, b, c);
    // The weights give the point, lie in [0, 1] and sum to 1 (to round-off).
    const Vector3d from_weights = tp.weight[0] * a + tp.weight[1] * b + tp.weight[2] * c;
    EXPECT_LT((from_weights - tp.point).norm(), 1e-12);
    EXPECT_NEAR(tp.weight[0] + tp.weight[1] + tp.weight[2], 1.0, 1e-12);
    for (double w : tp.weight) EXPECT_GE(w, -1e-12);
    double best = 1e300;
    for (int i = 0; i <= kSide; ++i)
      for (int j = 0; i + j <= kSide; ++j) {
        const double v = double(i) / kSide, w = double(j) / kSide;
        best = std::min(best, (x - ((1 - v - w) * a + v * b + w * c)).norm());
      }
    // No sampled point is nearer than the exact one; the nearest sample is at most the sample's
    // half-diagonal (|b - a| / 400 * 1.5 with these edges) farther.
    EXPECT_LE((x - tp.point).norm(), best + 1e-12);
    EXPECT_LE(best - (x - tp.point).norm(), 4e-3);
  }
}

struct Tetrahedron {
  double L = 1e-6;  // m
  std::vector<Vector3d> x{L * Vector3d(1, 1, 1), L* Vector3d(1, -1, -1), L* Vector3d(-1, 1, -1),
                          L* Vector3d(-1, -1, 1)};
  std::vector<std::array<int, 3>> triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};  // outward
  std::vector<Vector3d> normals{Vector3d(1, 1, 1).normalized(), Vector3d(1, -1, -1).normalized(),
                                Vector3d(-1, 1, -1).normalized(), Vector3d(-1, -1, 1).normalized()};
  std::vector<std::size_t> offsets{0, 4};
};

TEST(MembraneBarrier, PushesOutwardWithinItsRangeOnlyAndBalancesOnTheNodes) {
  const Tetrahedron t;
  const double r0 = 0.2e-6, beta = 1.5, c0 = 2.0, m = 1e-15;
  fluid::Domain<3> domain;
  domain.lo = Vector3d::Constant(-3e-6), domain.hi = Vector3d::Constant(3e-6);
  const Vector3d n = Vector3d(1, 1, -1).normalized(), centre = t.L * Vector3d(1, 1, -1) / 3.0;  // face (0, 1, 2)
  const std::array<double, 4> s{0.5 * r0, -0.3 * r0, 1.5 * r0, 0.99 * r0};
  fluid::ParticleSet<3> p;
  p.boundary_acceleration.set_active(true);
  for (double si : s) p.add(fluid::Kind::fluid, centre + si * n, m, 1000.0, 1e-3);
  p.add(fluid::Kind::boundary, centre + 0.2 * r0 * n, m, 1000.0, 1e-3);  // not fluid: never pushed
  for (std::size_t i = 0; i < p.n_real; ++i) p.acceleration[i].setZero(), p.boundary_acceleration[i].setZero();
  fluid::CellList<3> cells;
  cells.configure(domain.lo, domain.hi, 2.5e-6);
  ASSERT_FALSE(cells.build(p.position.data().data(), p.n_real).has_value());

  coupling::MembraneBarrier barrier;
  barrier.configure(r0, beta, c0, domain);
  barrier.apply(p, cells, t.x, t.normals, t.offsets, t.triangles);

  // a(s) = beta c0^2 / r0 (1 - s / r0) along +n; round-off only (1e-9 of the push).
  const double a0 = beta * c0 * c0 / r0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double expected = s[i] < r0 ? a0 * (1.0 - s[i] / r0) : 0.0;
    EXPECT_NEAR(p.acceleration[i].dot(n), expected, 1e-9 * a0) << "s = " << s[i] / r0 << " r0";
    EXPECT_LT((p.acceleration[i] - p.acceleration[i].dot(n) * n).norm(), 1e-9 * a0);
    EXPECT_EQ(p.acceleration[i], p.boundary_acceleration[i]);  // the ledger's fluid side holds it
  }
  EXPECT_EQ(p.acceleration[4], Vector3d::Zero());
  EXPECT_EQ(barrier.inside(), 1u);  // the particle at s = -0.3 r0, pushed out
  // Action and reaction: the nodes take exactly what the fluid got (round-off of a 3-term split).
  Vector3d sum = barrier.on_fluid();
  for (const auto& f : barrier.reactions()) sum += f;
  EXPECT_LT(sum.norm(), 1e-12 * barrier.on_fluid().norm());
  Vector3d fluid_side = Vector3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) fluid_side += m * p.acceleration[i];
  EXPECT_LT((fluid_side - barrier.on_fluid()).norm(), 1e-12 * fluid_side.norm());
  // The push lands on the face's three nodes only, shared by the nearest points' weights (1/3
  // each at the face's centre).
  EXPECT_EQ(barrier.reactions()[3], Vector3d::Zero());
  for (int v = 0; v < 3; ++v)
    EXPECT_LT((barrier.reactions()[static_cast<std::size_t>(v)] + barrier.on_fluid() / 3.0).norm(),
              1e-9 * barrier.on_fluid().norm());
}

TEST(MembraneBarrier, AParticleSeesOnlyItsNearestTriangle) {
  // A particle just outside an edge of the tetrahedron is within the range of both faces that
  // share it; it must be pushed once (by its nearest point on the edge), not once per face.
  const Tetrahedron t;
  const double r0 = 0.2e-6;
  fluid::Domain<3> domain;
  domain.lo = Vector3d::Constant(-3e-6), domain.hi = Vector3d::Constant(3e-6);
  const Vector3d mid = 0.5 * (t.x[0] + t.x[1]);  // edge 0-1, shared by faces (0,1,2) and (0,3,1)
  const Vector3d out = mid.normalized();         // away from the centroid, perpendicular to the edge
  const double s = 0.5 * r0;
  fluid::ParticleSet<3> p;
  p.add(fluid::Kind::fluid, mid + s * out, 1e-15, 1000.0, 1e-3);
  p.acceleration[0].setZero();
  fluid::CellList<3> cells;
  cells.configure(domain.lo, domain.hi, 2.5e-6);
  ASSERT_FALSE(cells.build(p.position.data().data(), p.n_real).has_value());
  coupling::MembraneBarrier barrier;
  barrier.configure(r0, 1.0, 1.0, domain);
  barrier.apply(p, cells, t.x, t.normals, t.offsets, t.triangles);
  const double expected = 1.0 / r0 * (1.0 - s / r0);
  EXPECT_NEAR(p.acceleration[0].norm(), expected, 1e-9 * expected);
  EXPECT_LT((p.acceleration[0].normalized() - out).norm(), 1e-9);
}

}  // namespace
}  // namespace hemosph

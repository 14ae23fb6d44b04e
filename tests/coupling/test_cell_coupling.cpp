// SPDX-License-Identifier: MIT
// A Bullet red blood cell in the SPH fluid through the coupling layer (coupling/cell_markers.hpp):
// action = reaction on the membrane markers, momentum of fluid + cell conserved in a closed
// periodic box, no fluid particle crossing the membrane, and the membrane sub-stepping converged.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/coupling/cell_in_box.hpp"

using namespace hemosph;
using hemosph::bodies::winding_number;
using hemosph::test::coupled_step;
using hemosph::test::make_cell_box;

TEST(CellCoupling, ActionEqualsReactionOnTheMembrane) {
  for (auto visc : {fluid::ViscosityModel::morris_1997, fluid::ViscosityModel::monaghan_2005}) {
    auto b = make_cell_box(visc);
    for (int k = 0; k < 10; ++k) coupled_step(*b);
    const auto& L = b->layer.ledger();
    EXPECT_GT(L.magnitude, 0.0);
    // Round-off of sums of ~1e4 terms: 1e-13 of the summed magnitudes.
    EXPECT_LT(L.max_residual, 1e-13) << static_cast<int>(visc);
    EXPECT_GE(b->cell->last_substeps(), 1);
  }
}

TEST(CellCoupling, MomentumOfFluidAndCellConserved) {
  auto b = make_cell_box(fluid::ViscosityModel::morris_1997);
  const auto& p = b->solver->particles();
  double scale = 0.0;  // sum |m v| of the fluid: the size of the terms whose sum must not move
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) scale += p.mass[i] * p.velocity[i].norm();
  const fluid::Vec<3> P0 = b->layer.momentum(p), C0 = b->cell->momentum();
  for (int k = 0; k < 150; ++k) coupled_step(*b);
  const fluid::Vec<3> P = b->layer.momentum(p);
  // 150 steps of round-off (fluid sums and the membrane's internal forces, which cancel to
  // round-off of their much larger magnitude): 1e-10 of sum m|v|.
  EXPECT_LT((P - P0).norm(), 1e-10 * scale) << (P - P0).transpose();
  // The cell did take momentum from the fluid: its own changed by more than 1 % of that scale.
  EXPECT_GT((b->cell->momentum() - C0).norm(), 1e-2 * scale / std::sqrt(static_cast<double>(p.n_real)));
}

TEST(CellCoupling, NoFluidParticleCrossesTheMembrane) {
  auto b = make_cell_box(fluid::ViscosityModel::morris_1997);
  const auto& p = b->solver->particles();
  long inside = 0, checks = 0;
  for (int k = -1; k < 600; ++k) {
    if (k >= 0) coupled_step(*b);
    if (k % 20 != 19 && k != -1) continue;

    ++checks;
    const auto v = b->cell->cell().positions();
    Eigen::Vector3d lo = v.front(), hi = v.front();
    for (const auto& q : v) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      Eigen::Vector3d x = p.position[i] / 1e-6;
      for (int a = 0; a < 3; ++a) x[a] -= 12.0 * std::round((x[a] - 0.5 * (lo[a] + hi[a])) / 12.0);  // nearest image
      if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any()) continue;
      if (winding_number(v, b->cell->cell().rest(), x) < 0.5) continue;
      // Inside the mesh: through the membrane only if clear of it by more than a quarter spacing
      // (a particle touching the membrane may sit on either side of its triangles' chords).
      double nearest = 1e300;
      for (const auto& q : v) nearest = std::min(nearest, (q - x).norm());
      if (nearest > 0.25 * 0.5) ++inside;
    }
  }
  EXPECT_EQ(inside, 0) << "fluid particles found inside the membrane over " << checks << " checks";
}

TEST(CellCoupling, SubStepsConverge) {
  // The same run with membrane sub-steps of 1/10, 1/20 and 1/40 of the stable step (3, 5, 9 per
  // fluid step): the vertex positions after 60 fluid steps agree within 1 % of the vertices'
  // displacement (measured 0.49 % and 0.48 %; it does not shrink with more sub-steps, so the
  // sub-step error is below it).
  std::vector<bodies::Positions> shapes;
  std::vector<int> substeps;
  bodies::Positions start;
  for (double safety : {0.1, 0.05, 0.025}) {
    auto b = make_cell_box(fluid::ViscosityModel::morris_1997, safety);
    if (start.empty()) start = b->cell->cell().positions();
    for (int k = 0; k < 60; ++k) coupled_step(*b);
    shapes.push_back(b->cell->cell().positions());
    substeps.push_back(b->cell->last_substeps());
  }
  auto max_difference = [](const bodies::Positions& a, const bodies::Positions& b) {
    double d = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).norm());
    return d;
  };
  const double moved = max_difference(shapes[2], start);
  const double d1 = max_difference(shapes[0], shapes[1]), d2 = max_difference(shapes[1], shapes[2]);
  std::printf("  substeps %d / %d / %d: largest vertex displacement %.4g um, differences %.3g, %.3g um (ratio %.2f)\n",
              substeps[0], substeps[1], substeps[2], moved, d1, d2, d1 / d2);
  EXPECT_GT(substeps[2], substeps[0]);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(d1, 1e-2 * moved);
  EXPECT_LT(d2, 1e-2 * moved);
}

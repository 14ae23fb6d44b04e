// SPDX-License-Identifier: MIT
// What a body whose coupling sums over the fluid particles of every rank needs of the ranks
// (issue 22; the immersed boundary, immersed_boundary_peskin_2002.hpp): a sum over the ranks, and
// this rank's slab along the slabs' axis (its bounds move when the slabs are re-cut).
#pragma once
#include <functional>
#include <utility>

namespace hemosph::coupling {

struct RankCoupling {
  std::function<void(double*, int)> sum;            // adds n doubles in place over the ranks
  std::function<std::pair<double, double>()> slab;  // this rank's slab [lo, hi) along `axis`, now (m)
  int axis = 0;
};

}  // namespace hemosph::coupling

// SPDX-License-Identifier: MIT
// All-pair neighbour search (dissertation section 4.3.1), O(N^2). Reference for tests only.
#pragma once
#include <cstdint>
#include <vector>

#include "fluid/domain.hpp"

namespace hemosph::fluid {

// Neighbours j != i of every particle i with |x_i - x_j| < radius, under minimum-image periodicity.
template <int D>
std::vector<std::vector<std::uint32_t>> all_pairs_neighbours(const std::vector<Vec<D>>& x, const Domain<D>& domain,
                                                             double radius) {
  std::vector<std::vector<std::uint32_t>> out(x.size());
  const double r2max = radius * radius;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (i != j && domain.separation(x[i], x[j]).squaredNorm() < r2max) out[i].push_back(static_cast<std::uint32_t>(j));
  return out;
}

}  // namespace hemosph::fluid

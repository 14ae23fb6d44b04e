// SPDX-License-Identifier: MIT
// All-pair neighbour search (dissertation section 4.3.1), O(N^2). Reference for tests only.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "fluid/domain.hpp"

namespace hemosph::fluid {

// Neighbours of every particle i with |x_i - x_j - shift| < radius over all periodic shifts
// (0 or +-L per periodic axis; enough while every periodic length is >= radius). A particle appears
// once per image in range, so with a period under 2 radius it can appear twice, or be its own neighbour.
template <int D>
std::vector<std::vector<std::uint32_t>> all_pairs_neighbours(const std::vector<Vec<D>>& x, const Domain<D>& domain,
                                                             double radius) {
  std::vector<Vec<D>> shifts = {Vec<D>::Zero()};
  for (int a = 0; a < D; ++a) {
    if (!domain.periodic[a]) continue;
    const std::size_t n = shifts.size();
    for (std::size_t k = 0; k < n; ++k)
      for (double sign : {-1.0, 1.0}) {
        Vec<D> s = shifts[k];
        s[a] += sign * (domain.hi[a] - domain.lo[a]);
        shifts.push_back(s);
      }
  }
  std::vector<std::vector<std::uint32_t>> out(x.size());
  const double r2max = radius * radius;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      for (std::size_t k = 0; k < shifts.size(); ++k) {
        if (i == j && k == 0) continue;
        if ((x[i] - x[j] - shifts[k]).squaredNorm() < r2max) out[i].push_back(static_cast<std::uint32_t>(j));
      }
  return out;
}

}  // namespace hemosph::fluid

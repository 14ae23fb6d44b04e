// SPDX-License-Identifier: MIT
// Iterating a D-dimensional integer index over a box (lattice points, cells, neighbour offsets):
//   std::array<long, D> k = first;
//   do { ... } while (next_index(k, first, last));
// visits every index with first <= k <= last, axis 0 fastest.
#pragma once
#include <array>
#include <cstddef>

namespace hemosph::fluid {

// Steps k one place, axis 0 fastest; false once it has passed `last` (k is then back at `first`).
template <class I, std::size_t N>
bool next_index(std::array<I, N>& k, const std::array<I, N>& first, const std::array<I, N>& last) {
  for (std::size_t a = 0; a < N; ++a) {
    if (++k[a] <= last[a]) return true;
    k[a] = first[a];
  }
  return false;
}

// The same over the neighbour offsets -1..1 on every axis.
template <class I, std::size_t N>
bool next_offset(std::array<I, N>& d) {
  std::array<I, N> lo, hi;
  lo.fill(-1);
  hi.fill(1);
  return next_index(d, lo, hi);
}

}  // namespace hemosph::fluid

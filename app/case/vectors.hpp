// SPDX-License-Identifier: MIT
// Case values as fixed-size vectors, and axis names for messages.
#pragma once
#include <vector>

#include "fluid/vec.hpp"

namespace hemosph::app {

template <int D>
fluid::Vec<D> to_vec(const std::vector<double>& v) {
  fluid::Vec<D> out;
  for (int a = 0; a < D; ++a) out[a] = v[static_cast<std::size_t>(a)];
  return out;
}

inline const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// Lucy (1977) bell-shaped kernel, dissertation Eq. 2-19: w = (1 + 3q)(1 - q)^3 for q <= 1,
// alpha_d h^D = 5/4 (1D), 5/pi (2D), 105/(16 pi) (3D). Support radius h (not 2h): choose
// h/dp about twice that of the 2h-support kernels for a comparable neighbour count.
#pragma once
#include <numbers>

#include "fluid/lanes.hpp"

namespace hemosph::fluid::kernels {

struct Lucy {
  static constexpr const char* name = "lucy";
  static constexpr const char* reference = "Lucy 1977 (Eq. 2-19)";
  static constexpr double support = 1.0;

  static constexpr double sigma(int dim) {
    return dim == 1 ? 1.25 : dim == 2 ? 5.0 / std::numbers::pi : 105.0 / (16.0 * std::numbers::pi);
  }
  template <class R>
  static constexpr R w(R q) {
    const R t = 1.0 - q;
    return select(q >= 1.0, R(0.0), (1.0 + 3.0 * q) * t * t * t);
  }
  // d/dq [(1 + 3q)(1 - q)^3] = 3(1 - q)^3 - 3(1 + 3q)(1 - q)^2 = -12 q (1 - q)^2
  static constexpr double dw(double q) {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    return -12.0 * q * t * t;
  }
  // Also over lanes (fluid/lanes.hpp): the vector pair loop's q is a batch.
  template <class R>
  static constexpr R dw_over_q(R q) {
    const R t = 1.0 - q;
    return select(q >= 1.0, R(0.0), -12.0 * t * t);
  }
};

}  // namespace hemosph::fluid::kernels

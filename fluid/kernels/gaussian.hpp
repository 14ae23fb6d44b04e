// SPDX-License-Identifier: MIT
// Gaussian kernel, Gingold & Monaghan (1977), dissertation Eq. 2-20: w = exp(-q^2), truncated at
// q = 3 so that the neighbour search stays local. The coefficient is renormalised over the truncated
// support so that the kernel integrates to exactly one (the untruncated alpha_d of Eq. 2-20 misses
// the mass beyond 3h: e^-9 = 1.2e-4 in 2D, 4.4e-4 in 3D). The kernel jumps by e^-9 at the cut-off.
#pragma once
#include <cmath>
#include <numbers>

#include "fluid/lanes.hpp"

namespace hemosph::fluid::kernels {

struct Gaussian {
  static constexpr const char* name = "gaussian";
  static constexpr const char* reference = "Gingold & Monaghan 1977 (Eq. 2-20), truncated at 3h";
  static constexpr double support = 3.0;

  // 1/integral of exp(-q^2) over the ball q < 3 in D dimensions.
  static double sigma(int dim) {
    const double e9 = std::exp(-9.0);
    const double pi = std::numbers::pi;
    if (dim == 1) return 1.0 / (std::sqrt(pi) * std::erf(3.0));
    if (dim == 2) return 1.0 / (pi * (1.0 - e9));
    return 1.0 / (std::pow(pi, 1.5) * (std::erf(3.0) - 6.0 / std::sqrt(pi) * e9));
  }
  template <class R>
  static R w(R q) {
    using std::exp;
    return select(q < support, exp(-q * q), R(0.0));
  }
  static double dw(double q) { return q < support ? -2.0 * q * std::exp(-q * q) : 0.0; }
  // Also over lanes (fluid/lanes.hpp): the vector pair loop's q is a batch (its exp is xsimd's).
  template <class R>
  static R dw_over_q(R q) {
    using std::exp;
    return select(q < support, -2.0 * exp(-q * q), R(0.0));
  }
};

}  // namespace hemosph::fluid::kernels

// SPDX-License-Identifier: MIT
// Cubic spline (M4 B-spline) kernel, Monaghan & Lattanzi (1985), dissertation Eq. 2-21.
// Eq. 2-22 (the "B-spline" form 2/3 - R^2 + R^3/2 with alpha_d = 15/(7 pi h^2), 3/(2 pi h^3)) is the
// same function: 2/3 (1 - 3/2 R^2 + 3/4 R^3) times 3/2 the Eq. 2-21 coefficient; tests check this.
// Support radius 2h.
#pragma once
#include <numbers>

#include "fluid/lanes.hpp"

namespace hemosph::fluid::kernels {

struct CubicSpline {
  static constexpr const char* name = "cubic_spline";
  static constexpr const char* reference = "Monaghan & Lattanzi 1985 (Eq. 2-21/2-22)";
  static constexpr double support = 2.0;  // in units of h

  // Normalisation alpha_d * h^D: 2/3 (1D), 10/(7 pi) (2D), 1/pi (3D).
  static constexpr double sigma(int dim) {
    return dim == 1 ? 2.0 / 3.0 : dim == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;
  }
  template <class R>
  static constexpr R w(R q) {
    const R t = 2.0 - q;
    return select(q < 1.0, 1.0 - 1.5 * q * q + 0.75 * q * q * q, select(q < 2.0, 0.25 * t * t * t, R(0.0)));
  }
  static constexpr double dw(double q) {
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }
  // Also over lanes (fluid/lanes.hpp): the vector pair loop's q is a batch.
  template <class R>
  static constexpr R dw_over_q(R q) {
    const R t = 2.0 - q;
    return select(q < 1.0, -3.0 + 2.25 * q, select(q < 2.0, -0.75 * t * t / q, R(0.0)));
  }
};

}  // namespace hemosph::fluid::kernels

// SPDX-License-Identifier: MIT
// Quintic (M6) spline kernel, Morris, Fox & Zhu (1997); dissertation Eq. 2-24. The printed form has
// typos (-5 (2 - R)^5 + 15 (1 - R)^4); the M6 spline is
//   w = (3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5,  each term active while its bracket is > 0,
// with alpha_d h^D = 1/120 (1D), 7/(478 pi) (2D), 1/(120 pi) (3D). (The dissertation's 3D value
// 3/(359 pi) is 0.3 % off the exact normalisation; the tests integrate the kernel to check.)
// Support radius 3h.
#pragma once
#include <numbers>

#include "fluid/lanes.hpp"

namespace hemosph::fluid::kernels {

struct Quintic {
  static constexpr const char* name = "quintic";
  static constexpr const char* reference = "Morris, Fox & Zhu 1997 M6 spline (Eq. 2-24, corrected)";
  static constexpr double support = 3.0;

  static constexpr double sigma(int dim) {
    return dim == 1 ? 1.0 / 120.0 : dim == 2 ? 7.0 / (478.0 * std::numbers::pi) : 1.0 / (120.0 * std::numbers::pi);
  }
  template <class R>
  static constexpr R w(R q) {
    R s = 0.0;
    s += when(q < 3.0, pow5(3.0 - q));
    s -= when(q < 2.0, 6.0 * pow5(2.0 - q));
    s += when(q < 1.0, 15.0 * pow5(1.0 - q));
    return s;
  }
  // Also over lanes (fluid/lanes.hpp): the vector pair loop's q is a batch.
  template <class R>
  static constexpr R dw(R q) {
    R s = 0.0;
    s -= when(q < 3.0, 5.0 * pow4(3.0 - q));
    s += when(q < 2.0, 30.0 * pow4(2.0 - q));
    s -= when(q < 1.0, 75.0 * pow4(1.0 - q));
    return s;
  }

 private:
  template <class R>
  static constexpr R pow4(R x) {
    return x * x * x * x;
  }
  template <class R>
  static constexpr R pow5(R x) {
    return x * x * x * x * x;
  }
};

}  // namespace hemosph::fluid::kernels

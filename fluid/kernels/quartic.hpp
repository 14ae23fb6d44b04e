// SPDX-License-Identifier: MIT
// Quartic (M5) spline kernel, Morris (1996) PhD thesis / Morris, Fox & Zhu (1997); dissertation
// Eq. 2-23. The printed Eq. 2-23 is garbled ((2.5 + R)^2 ...); the correct M5 spline is
//   w = (5/2 - q)^4 - 5 (3/2 - q)^4 + 10 (1/2 - q)^4,  each term active while its bracket is > 0,
// with alpha_d h^D = 1/24 (1D), 96/(1199 pi) (2D), 1/(20 pi) (3D). Support radius 2.5h.
#pragma once
#include <numbers>

#include "fluid/lanes.hpp"

namespace hemosph::fluid::kernels {

struct Quartic {
  static constexpr const char* name = "quartic";
  static constexpr const char* reference = "Morris 1996 M5 spline (Eq. 2-23, corrected)";
  static constexpr double support = 2.5;

  static constexpr double sigma(int dim) {
    return dim == 1 ? 1.0 / 24.0 : dim == 2 ? 96.0 / (1199.0 * std::numbers::pi) : 1.0 / (20.0 * std::numbers::pi);
  }
  template <class R>
  static constexpr R w(R q) {
    R s = 0.0;
    s += when(q < 2.5, pow4(2.5 - q));
    s -= when(q < 1.5, 5.0 * pow4(1.5 - q));
    s += when(q < 0.5, 10.0 * pow4(0.5 - q));
    return s;
  }
  // Also over lanes (fluid/lanes.hpp): the vector pair loop's q is a batch.
  template <class R>
  static constexpr R dw(R q) {
    R s = 0.0;
    s -= when(q < 2.5, 4.0 * pow3(2.5 - q));
    s += when(q < 1.5, 20.0 * pow3(1.5 - q));
    s -= when(q < 0.5, 40.0 * pow3(0.5 - q));
    return s;
  }

 private:
  template <class R>
  static constexpr R pow3(R x) {
    return x * x * x;
  }
  template <class R>
  static constexpr R pow4(R x) {
    return x * x * x * x;
  }
};

}  // namespace hemosph::fluid::kernels

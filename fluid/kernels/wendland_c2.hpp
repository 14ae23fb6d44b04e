// SPDX-License-Identifier: MIT
// Wendland C2 kernel (Wendland 1995), the usual default of modern weakly compressible SPH
// (e.g. DualSPHysics): w = (1 - q/2)^4 (2q + 1) for q < 2, alpha_d h^D = 7/(4 pi) (2D),
// 21/(16 pi) (3D). Support radius 2h. Defined for 2D and 3D only (the 1D C2 function differs).
#pragma once
#include <numbers>

#include "fluid/lanes.hpp"

namespace hemosph::fluid::kernels {

struct WendlandC2 {
  static constexpr const char* name = "wendland_c2";
  static constexpr const char* reference = "Wendland 1995";
  static constexpr double support = 2.0;

  static constexpr double sigma(int dim) {
    return dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);
  }
  template <class R>
  static constexpr R w(R q) {
    const R t = 1.0 - 0.5 * q;
    return select(q >= 2.0, R(0.0), t * t * t * t * (2.0 * q + 1.0));
  }
  // d/dq = -5 q (1 - q/2)^3
  static constexpr double dw(double q) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * q * t * t * t;
  }
  // Also over lanes (fluid/lanes.hpp): the vector pair loop's q is a batch.
  template <class R>
  static constexpr R dw_over_q(R q) {
    const R t = 1.0 - 0.5 * q;
    return select(q >= 2.0, R(0.0), -5.0 * t * t * t);
  }
};

}  // namespace hemosph::fluid::kernels

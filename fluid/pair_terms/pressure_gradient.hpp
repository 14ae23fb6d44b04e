// SPDX-License-Identifier: MIT
// Symmetric pressure gradient, dissertation Eq. 2-47:
//   dv_i/dt = -sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij, over the kernel pairs.
#pragma once
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct PressureGradient {
  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (b.kernel) s.acc -= (b.m_j * (a.p_over_rho2 + e.p_rho2[b.j])) * b.gradW;
  }
};

}  // namespace hemosph::fluid::pair_terms

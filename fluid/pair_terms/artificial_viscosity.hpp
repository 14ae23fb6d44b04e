// SPDX-License-Identifier: MIT
// Artificial viscosity of Monaghan (1992), dissertation Eq. 3-9 (fluid/viscosity/monaghan_1992.hpp):
//   dv_i/dt -= sum_j m_j Pi_ij grad_i W_ij, over the kernel pairs.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"
#include "fluid/viscosity/monaghan_1992.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct ArtificialViscosity {
  bool on;
  double alpha, c0;

  explicit ArtificialViscosity(const Model<D>& m)
      : on(m.viscosity == ViscosityModel::artificial), alpha(m.artificial_alpha), c0(m.c0) {}

  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (!on || !b.kernel) return;
    const double pi_ij = viscosity::monaghan_pi(alpha, c0, b.mu_ij, b.v_dot_r, 0.5 * (a.rho + e.p.density[b.j]));
    s.acc -= (b.m_j * pi_ij) * b.gradW;
  }
};

}  // namespace hemosph::fluid::pair_terms

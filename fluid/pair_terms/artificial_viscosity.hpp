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

  template <class E, class L>
  void pair(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s) const {
    if (!on) return;
    using Real = typename L::Real;
    const Real pi_ij =
        viscosity::monaghan_pi<Real>(alpha, c0, b.mu_ij, b.v_dot_r, 0.5 * (a.rho + gather(e.p.density, b)));
    s.acc -= when(b.kernel, b.m_j * pi_ij) * b.gradW;
  }
  // Each pair once: Pi_ij is symmetric, grad_j W_ji = -grad_i W_ij.
  template <class E, class L>
  void pair_once(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s, Sums<D, L>& r) const {
    if (!on) return;
    using Real = typename L::Real;
    const Real c = when(
        b.kernel, viscosity::monaghan_pi<Real>(alpha, c0, b.mu_ij, b.v_dot_r, 0.5 * (a.rho + gather(e.p.density, b))));
    s.acc -= (b.m_j * c) * b.gradW;
    r.acc += (a.m * c) * b.gradW;
  }
};

}  // namespace hemosph::fluid::pair_terms

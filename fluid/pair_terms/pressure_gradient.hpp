// SPDX-License-Identifier: MIT
// Symmetric pressure gradient, dissertation Eq. 2-47:
//   dv_i/dt = -sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij, over the kernel pairs.
// Under incompressible SPH the difference form of its projection instead, exact for a constant
// pressure (pressure/ppe_cummins_rudman_1999.hpp says why).
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct PressureGradient {
  bool difference = false;  // incompressible SPH
  explicit PressureGradient(const Model<D>& m) : difference(m.integrator == IntegratorKind::isph) {}
  template <class E, class L>
  void pair(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s) const {
    if (!difference) {
      s.acc -= when(b.kernel, b.m_j * (a.p_over_rho2 + gather(e.p_rho2, b))) * b.gradW;
      return;
    }
    // Fluid i: -1/rho_i sum_j V_j (p_j - p_i) grad W; wall i: the symmetric form, the reaction
    // of what its fluid gets plus the fluid pairs' residual it stands for (the pressure's push on it).
    const double p_i = e.p.pressure[a.i];
    const typename L::Real p_j = gather(e.p.pressure, b);
    s.acc -= when(b.kernel, b.m_j * gather(e.inv_rho, b) * a.inv_rho * (a.fluid ? p_j - p_i : p_i + p_j)) * b.gradW;
  }
  // Each pair once (Eq. 2-47 only: the loop is not run under incompressible SPH): j gets the
  // opposite push, with i's mass.
  template <class E, class L>
  void pair_once(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s, Sums<D, L>& r) const {
    const typename L::Real c = when(b.kernel, a.p_over_rho2 + gather(e.p_rho2, b));
    s.acc -= (b.m_j * c) * b.gradW;
    r.acc += (a.m * c) * b.gradW;
  }
};

}  // namespace hemosph::fluid::pair_terms

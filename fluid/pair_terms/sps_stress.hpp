// SPDX-License-Identifier: MIT
// Sub-particle-scale stress of Dalrymple & Rogers (2006), dissertation Eq. 3-13/3-14
// (fluid/viscosity/sps_dalrymple_rogers_2006.hpp), between fluid particles:
//   dv_i/dt += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij.
// tau comes from the velocity gradient of the pass before the pair loop (fluid/rates.cpp).
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct SpsStress {
  bool on;

  explicit SpsStress(const Model<D>& m) : on(m.viscosity == ViscosityModel::laminar_sps) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.sps_stress.set_active(m.viscosity == ViscosityModel::laminar_sps);
  }

  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (!on || !a.fluid || !b.fluid) return;
    const double inv_rho_j = e.inv_rho[b.j];
    s.acc += b.m_j * ((e.p.sps_stress[a.i] * (a.inv_rho * a.inv_rho) + e.p.sps_stress[b.j] * (inv_rho_j * inv_rho_j)) *
                      b.gradW);
  }
};

}  // namespace hemosph::fluid::pair_terms

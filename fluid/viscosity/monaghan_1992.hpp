// SPDX-License-Identifier: MIT
// Artificial viscosity of Monaghan (1992), dissertation Eq. 3-9/3-10:
//   Pi_ij = -alpha c mu_ij / rho_mean  if v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2,
// added to the momentum equation as dv_i/dt += -sum_j m_j Pi_ij grad_i W_ij. The mean sound speed is
// taken as c0 (for weakly compressible flow the two differ by under 1 %).
#pragma once
#include "fluid/lanes.hpp"

namespace hemosph::fluid::viscosity {

// mu_ij of Eq. 3-10 from 1/(r^2 + eta^2); its largest magnitude also enters the time-step limit Eq. 4-2.
// R: double, or a batch of the vector pair loop (fluid/lanes.hpp), here and below.
template <class R>
R monaghan_mu(double h, R v_dot_r, R inv_r2_eta2) {
  return h * v_dot_r * inv_r2_eta2;
}

template <class R>
R monaghan_pi(double alpha, double c, R mu_ij, R v_dot_r, R rho_mean) {
  return select(v_dot_r < 0.0, -alpha * c * mu_ij / rho_mean, R(0.0));
}

}  // namespace hemosph::fluid::viscosity

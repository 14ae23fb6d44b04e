// SPDX-License-Identifier: MIT
// Molecular diffusion of a solute carried by the fluid particles, dC/dt = D lap C, with the SPH
// Laplacian of Cleary & Monaghan (1999, J. Comput. Phys. 148:227), the form of the laminar viscous
// term (Morris et al. 1997, dissertation Eq. 3-11):
//   dC_i/dt = D sum_j V_j 2 (C_i - C_j) (r_ij . grad_i W_ij) / (r_ij^2 + eta^2),   V_j = m_j / rho_j.
// The pair terms are antisymmetric after multiplying by V_i, so the solute amount sum_i V_i C_i is
// conserved; boundary particles carry no solute and exchange none (no flux through walls).
#pragma once

namespace hemosph::fluid::solute {

// One pair's contribution to dC_i/dt / D.
inline double laplacian_term(double V_j, double c_i, double c_j, double r_dot_gradW, double inv_r2_eta2) {
  return 2.0 * V_j * (c_i - c_j) * r_dot_gradW * inv_r2_eta2;
}

}  // namespace hemosph::fluid::solute

// SPDX-License-Identifier: MIT
// Density diffusion ("delta-SPH") of Molteni & Colagrossi (2009), added to the continuity equation
// Eq. 2-43 between fluid particles:
//   drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,  psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / |x_ij|^2,
// with V_j = m_j / rho_j and 0.01 h^2 added to |x_ij|^2 against division by zero.
#pragma once

namespace hemosph::fluid::density {

// The j-term; density_difference is rho_j - rho_i (Fourtakas et al. 2019 pass its dynamic part),
// inv_r2_eta2 = 1/(|x_ij|^2 + 0.01 h^2). R: double, or a batch of the vector pair loop.
template <class R>
R diffusion_term(double delta_h_c0, R density_difference, R r_dot_gradW, R inv_r2_eta2, R volume_j) {
  return delta_h_c0 * 2.0 * density_difference * (-r_dot_gradW) * inv_r2_eta2 * volume_j;
}

}  // namespace hemosph::fluid::density

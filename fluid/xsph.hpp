// SPDX-License-Identifier: MIT
// XSPH velocity smoothing of Monaghan (1989), dissertation Eq. 3-8: particles move with
//   dx_i/dt = v_i + epsilon sum_j m_j (v_j - v_i) / rho_mean_ij W_ij   (fluid neighbours only).
#pragma once

namespace hemosph::fluid {

inline double xsph_weight(double epsilon, double m_j, double rho_i, double rho_j, double W) {
  return epsilon * m_j / (0.5 * (rho_i + rho_j)) * W;
}

}  // namespace hemosph::fluid

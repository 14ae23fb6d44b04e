// SPDX-License-Identifier: MIT
// Laminar viscosity in the central form (Monaghan 2005, Rep. Prog. Phys. 68:1703, section 6.1; the
// form of Cleary 1998 with the harmonic-mean viscosity of two phases):
//   dv_i/dt += sum_j m_j 2 (D + 2) mu_ij / (rho_i rho_j) (v_ij . r_ij) / (r_ij^2 + eta^2) grad_i W_ij,
//   mu_ij = 2 mu_i mu_j / (mu_i + mu_j).
// The pair force lies along r_ij, so angular momentum is conserved pair by pair. The factor 2(D+2)
// makes the lattice sum the Laplacian: expanding v_j to second order about x_i,
//   sum_j V_j (v_ij . r_ij) r_ij W'(r) / r^3 -> (lap v + 2 grad div v) / (2 (D + 2)),
// from the isotropic fourth moment of the kernel and int r W'(r) dV = -D.
#pragma once

namespace hemosph::fluid::viscosity {

// The factor 2 (D + 2) of the central form: its coefficient below, and how much shorter its explicit
// viscous step is than the Morris form's (fluid/time_step.hpp).
constexpr double central_form_factor(int dimension) { return 2.0 * (dimension + 2); }

// Coefficient K with dv_i/dt += m_j K (v_ij . r_ij) grad_i W_ij. Symmetric in i and j.
template <int D>
inline double central_coefficient(double mu_i, double mu_j, double inv_rho_i_rho_j, double inv_r2_eta2) {
  const double mu_ij = mu_i + mu_j > 0.0 ? 2.0 * mu_i * mu_j / (mu_i + mu_j) : 0.0;
  return central_form_factor(D) * mu_ij * inv_rho_i_rho_j * inv_r2_eta2;
}

}  // namespace hemosph::fluid::viscosity

// SPDX-License-Identifier: MIT
// Laminar viscosity of Morris, Fox & Zhu (1997), dissertation Eq. 3-11:
//   dv_i/dt += sum_j m_j (mu_i + mu_j) (r_ij . grad_i W_ij) / (rho_i rho_j (r_ij^2 + 0.01 h^2)) v_ij
// and their no-slip treatment of walls: a wall particle B seen from fluid particle A carries the
// velocity extrapolated through the wall surface, so that v_AB = beta (v_A - v_wall) with
//   beta = min(beta_max, 1 + d_B / d_A),
// d_A, d_B the normal distances of A and B from the wall surface (beta_max = 1.5 in the paper).
// (Eq. 3-12 as printed mixes a 4/rho_mean factor with mu; with rho_i = rho_j it reduces to Eq. 3-11.)
// The guard eta^2 against r -> 0 is 0.01 h^2 in Eq. 3-11, but it biases the operator: on a lattice
// the viscosity comes out 0.6 % (quintic, h = dp) to 3.7 % (Wendland C2, h = 1.3 dp) low, an error
// that does not shrink with dp. eta^2 = 0.001 h^2 cuts the bias tenfold (see docs/validation.md);
// particles never come closer than about dp/2, so the guard is not needed for stability.
#pragma once
#include <algorithm>
#include "fluid/lanes.hpp"

namespace hemosph::fluid::viscosity {

// Coefficient K with dv_i/dt += m_j K v_ij, from 1/(rho_i rho_j) and 1/(r^2 + eta^2) (computed once
// per particle and pair). Symmetric in i and j (each product is of an i/j pair), so the pair force
// is exactly antisymmetric.
// R: double, or a batch of the vector pair loop (fluid/lanes.hpp), here and below.
template <class R>
R morris_coefficient(R mu_i, R mu_j, R inv_rho_i_rho_j, R r_dot_gradW, R inv_r2_eta2) {
  return (mu_i + mu_j) * r_dot_gradW * (inv_rho_i_rho_j * inv_r2_eta2);
}

// beta for a fluid particle at normal distance d_fluid from the wall surface and a wall particle at
// d_wall behind it.
// A marker on the surface itself (d_wall = 0: a membrane vertex, fluid on both sides) extrapolates
// nothing: beta = 1 whichever side the fluid particle is on (beta_max there made a fluid particle
// behind a vertex's tangent plane exchange ten times the viscous force with it, unstable).
template <class R>
R morris_noslip_beta(R d_fluid, R d_wall, double beta_max) {
  return select(d_wall == 0.0, R(1.0),
                select(d_fluid > 0.0, lane_min(R(beta_max), 1.0 + d_wall / d_fluid), R(beta_max)));
}

}  // namespace hemosph::fluid::viscosity

// SPDX-License-Identifier: MIT
// Density diffusion of Fourtakas, Dominguez, Vacondio & Rogers (2019): the Molteni-Colagrossi term
// applied to the dynamic density only, rho_j - rho_i - rho^H_ji, where rho^H_ji is the hydrostatic
// density difference between the two positions under gravity g:
//   p^H_j - p^H_i = rho0 g . (x_j - x_i),  rho^H_ji = EOS^-1(p^H difference) - rho0.
// This removes the spurious flux that plain delta-SPH drives down a hydrostatic column.
// Across one kernel support the hydrostatic pressure change is a tiny fraction of the Tait B, so the
// EOS inverse is linearised: rho^H_ji = (p^H_j - p^H_i) / c0^2, exact for the linear EOS and within
// (gamma - 1)/2 * rho0 |g| 2h / B (below 1e-4 for Eq. 3-19 sound speeds) of Fourtakas's Tait form.
#pragma once
#include "fluid/lanes.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid::density {

// x_ij = x_i - x_j; inv_c0_squared = 1 / c0^2. X: Vec<D>, or the lanes' vector of the vector pair
// loop (fluid/lanes.hpp).
template <int D, class X>
auto hydrostatic_density_difference(double rho0, double inv_c0_squared, const Vec<D>& gravity, const X& x_ij) {
  return -rho0 * dot(gravity, x_ij) * inv_c0_squared;
}

}  // namespace hemosph::fluid::density

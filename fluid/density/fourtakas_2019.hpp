// SPDX-License-Identifier: MIT
// Density diffusion of Fourtakas, Dominguez, Vacondio & Rogers (2019): the Molteni-Colagrossi term
// applied to the dynamic density only, rho_j - rho_i - rho^H_ji, where rho^H_ji is the hydrostatic
// density difference between the two positions under gravity g:
//   p^H_j - p^H_i = rho0 g . (x_j - x_i),  rho^H_ji = EOS^-1(p^H difference) - rho0.
// This removes the spurious flux that plain delta-SPH drives down a hydrostatic column.
#pragma once
#include "fluid/eos/eos.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid::density {

template <int D>
double hydrostatic_density_difference(const Eos& eos, double rho0, const Vec<D>& gravity, const Vec<D>& x_ij) {
  const double dp = -rho0 * gravity.dot(x_ij);  // p^H(x_j) - p^H(x_i), with x_ij = x_i - x_j
  const double p_ref = eos_pressure(eos, rho0);
  return eos_density(eos, p_ref + dp) - rho0;
}

}  // namespace hemosph::fluid::density

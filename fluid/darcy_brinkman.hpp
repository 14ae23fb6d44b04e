// SPDX-License-Identifier: MIT
// A porous medium as a continuum (Darcy-Brinkman): inside its region every fluid particle feels
// the Darcy drag -(mu / (rho K)) v, so that with the viscous term of the fluid (the Brinkman term,
// effective viscosity = the fluid's) the momentum balance is Brinkman's (1947),
//   rho dv/dt = -grad p + mu lap v - (mu / K) v + rho f.
// Used where the pores cannot be resolved (skin: K = 1e-17 m^2, dissertation Table 3-1); K of a
// resolved matrix comes from its Darcy measurement (docs/porous.md). Explicit: stable while
// dt nu / K < 2, enforced by the time-step limit (time_step.hpp).
#pragma once

#include "fluid/vec.hpp"

namespace hemosph::fluid {

template <int D>
bool in_box(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) {
  for (int a = 0; a < D; ++a)
    if (x[a] < lo[a] || x[a] > hi[a]) return false;
  return true;
}

// The Darcy acceleration of a fluid particle of kinematic viscosity nu and velocity v.
template <int D>
Vec<D> darcy_drag(const Vec<D>& v, double nu, double inverse_permeability) {
  return -(nu * inverse_permeability) * v;
}

}  // namespace hemosph::fluid

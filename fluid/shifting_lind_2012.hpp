// SPDX-License-Identifier: MIT
// Particle shifting in the Fickian form of Lind, Xu, Stansby & Rogers (2012), dissertation
// Eq. 4-9..4-17: after each step a fluid particle moves down the gradient of the particle
// concentration C (Eq. 4-11, grad C_i = sum_j V_j grad_i W_ij, walls included so that fluid is
// not drawn into them),
//   dr_i = -D grad C_i,   D = A h |u_i| dt   (Eq. 4-10, 4-14; A = 2 by default, 1..6 proposed),
// which keeps the distribution uniform where the flow stretches it (a stenosis throat) without
// moving the fluid. Near a free surface, found by the divergence of position (Eq. 4-15,
// div r = -sum_j V_j x_ij . grad_i W_ij, = D inside the fluid), the shift is scaled by
//   A_FSC = (div r - A_FST) / (A_FSM - A_FST)  in [0, 1]   (Eq. 4-16, 4-17),
// A_FSM = D and A_FST = 1.5 (2D) or 2.75 (3D), and switched off below A_FST.
#pragma once
#include <algorithm>

#include "fluid/vec.hpp"

namespace hemosph::fluid {

template <int D>
Vec<D> lind_2012_shift(const Vec<D>& grad_c, double divergence, double speed, double h, double dt, double A,
                       bool free_surface_correction) {
  double factor = A * h * speed * dt;
  if (free_surface_correction) {
    const double a_fsm = D, a_fst = D == 2 ? 1.5 : 2.75;
    factor *= std::clamp((divergence - a_fst) / (a_fsm - a_fst), 0.0, 1.0);
  }
  return -factor * grad_c;
}

}  // namespace hemosph::fluid

// SPDX-License-Identifier: MIT
// Sub-particle-scale (SPS) turbulence stress of Dalrymple & Rogers (2006), the eddy-viscosity closure
// of the general viscous stress of dissertation Eq. 3-13/3-14 (tau proportional to the strain rate):
//   tau / rho = 2 nu_t S_d - (2/3) C_I Delta^2 |S|^2 I,   nu_t = (C_s Delta)^2 |S|,
//   S = (grad v + grad v^T)/2, S_d its deviatoric part, |S| = sqrt(2 S:S), Delta = dp,
// with the velocity gradient of Eq. 3-5. It enters the momentum equation as
//   dv_i/dt += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij.
#pragma once
#include <cmath>

#include "fluid/vec.hpp"

namespace hemosph::fluid::viscosity {

template <int D>
Mat<D> sps_stress(const Mat<D>& grad_v, double rho, double dp, double c_s, double c_i) {
  const Mat<D> S = 0.5 * (grad_v + grad_v.transpose());
  const double S_norm = std::sqrt(2.0 * S.squaredNorm());
  const double nu_t = (c_s * dp) * (c_s * dp) * S_norm;
  const Mat<D> S_dev = S - (S.trace() / D) * Mat<D>::Identity();
  return rho * (2.0 * nu_t * S_dev - (2.0 / 3.0) * c_i * dp * dp * S_norm * S_norm * Mat<D>::Identity());
}

}  // namespace hemosph::fluid::viscosity

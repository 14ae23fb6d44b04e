// SPDX-License-Identifier: MIT
// Tait equation of state (Batchelor 1967; Monaghan 1994), dissertation Eq. 3-15/3-16:
//   p = B [(rho/rho0)^gamma - 1] + p_b,  B = c0^2 rho0 / gamma,
// with an optional background pressure p_b. Sound speed c = c0 (rho/rho0)^((gamma-1)/2).
#pragma once
#include <cmath>

namespace hemosph::fluid::eos {

struct Tait {
  static constexpr const char* name = "tait";
  double rho0 = 1000.0, c0 = 10.0, gamma = 7.0, background = 0.0;

  double B() const { return c0 * c0 * rho0 / gamma; }
  double pressure(double rho) const { return B() * (std::pow(rho / rho0, gamma) - 1.0) + background; }
  double density(double p) const { return rho0 * std::pow((p - background) / B() + 1.0, 1.0 / gamma); }
  double sound_speed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
};

}  // namespace hemosph::fluid::eos

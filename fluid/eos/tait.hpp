// SPDX-License-Identifier: MIT
// Tait equation of state (Batchelor 1967; Monaghan 1994), dissertation Eq. 3-15/3-16:
//   p = B [(rho/rho0)^gamma - 1] + p_b,  B = c0^2 rho0 / gamma,
// with an optional background pressure p_b. Sound speed c = c0 (rho/rho0)^((gamma-1)/2).
#pragma once
#include <cmath>

namespace hemosph::fluid::eos {

// x^e, by repeated squaring where e is a whole number from 1 to 16 (gamma = 7, the usual value, and
// its sound-speed exponent 3: four and two multiplications instead of a pow call, which took 1.5 %
// of a benchmark step), std::pow otherwise.
inline double power(double x, double e) {
  if (e >= 1.0 && e <= 16.0 && e == std::floor(e)) {
    auto n = static_cast<unsigned>(e);
    double r = 1.0, b = x;
    for (; n != 0; n >>= 1, b *= b)
      if (n & 1u) r *= b;
    return r;
  }
  return std::pow(x, e);
}

struct Tait {
  static constexpr const char* name = "tait";
  double rho0 = 1000.0, c0 = 10.0, gamma = 7.0, background = 0.0;

  double B() const { return c0 * c0 * rho0 / gamma; }
  double pressure(double rho) const { return B() * (power(rho / rho0, gamma) - 1.0) + background; }
  double density(double p) const { return rho0 * std::pow((p - background) / B() + 1.0, 1.0 / gamma); }
  double sound_speed(double rho) const { return c0 * power(rho / rho0, 0.5 * (gamma - 1.0)); }
};

}  // namespace hemosph::fluid::eos

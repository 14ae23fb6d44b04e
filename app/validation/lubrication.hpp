// SPDX-License-Identifier: MIT
// Long-wave (lubrication) flow through a slowly varying vessel: the local Poiseuille law
//   tube:    -dp/dx = 8 mu Q / (pi R(x)^4),     channel: -dp/dx = 3 mu q / (2 R(x)^3)  (per depth),
// exact as Re -> 0 and as the wall slope -> 0 (stenosis_pressure_drop_estimates.csv, whose excess
// column is 32 int [(R0/R)^4 - 1] d(x/D0) / Re for a tube).
#pragma once
#include <numbers>

#include "bodies/walls/vessel.hpp"

namespace hemosph::app::lubrication {

// -dp/dx per unit flow rate at radius (half-width) R.
inline double resistance(double R, double mu, bool tube) {
  return tube ? 8.0 * mu / (std::numbers::pi * R * R * R * R) : 1.5 * mu / (R * R * R);
}

// int resistance(R(x)) dx over one period of the vessel (midpoint rule, 4000 points).
inline double period_resistance(const bodies::VesselProfile& v, double mu, bool tube) {
  const int n = 4000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += resistance(v.R((k + 0.5) * v.length / n), mu, tube);
  return sum * v.length / n;
}

// The tube's excess pressure drop over a straight tube, in units of rho U^2 / Re = mu U / D0:
// 32 int [(R0/R)^4 - 1] dx / D0.
inline double tube_excess_coefficient(const bodies::VesselProfile& v) {
  const int n = 4000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double ratio = v.radius / v.R((k + 0.5) * v.length / n);
    sum += ratio * ratio * ratio * ratio - 1.0;
  }
  return 32.0 * sum * v.length / n / (2.0 * v.radius);
}

}  // namespace hemosph::app::lubrication

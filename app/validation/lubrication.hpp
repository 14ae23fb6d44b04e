// SPDX-License-Identifier: MIT
// Long-wave (lubrication) flow through a slowly varying vessel: the local Poiseuille law
//   tube:    -dp/dx = 8 mu Q / (pi R(x)^4),     channel: -dp/dx = 3 mu q / (2 R(x)^3)  (per depth),
// exact as Re -> 0 and as the wall slope -> 0 (stenosis_pressure_drop_estimates.csv, whose excess
// column is 32 int [(R0/R)^4 - 1] d(x/D0) / Re for a tube).
#pragma once
#include <algorithm>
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

// Range (max - min) of the lubrication pressure along the vessel when a body force per unit
// volume rho F drives the flow: p(x) = int_0^x (rho F - Q res(x')) dx', Q = rho F L / int res dx
// (the periodic pressure carries what the local resistance takes beyond the mean driving).
inline double pressure_range(const bodies::VesselProfile& v, double mu, bool tube, double rho_F) {
  const int n = 4000;
  const double dx = v.length / n;
  const double q = rho_F * v.length / period_resistance(v, mu, tube);
  double p = 0.0, lo = 0.0, hi = 0.0;
  for (int k = 0; k < n; ++k) {
    p += (rho_F - q * resistance(v.R((k + 0.5) * dx), mu, tube)) * dx;
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  return hi - lo;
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

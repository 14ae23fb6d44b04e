// SPDX-License-Identifier: MIT
// Long-wave (lubrication) flow through a slowly varying vessel: the local Poiseuille law
//   tube:    -dp/dx = 8 mu Q / (pi R(x)^4),     channel: -dp/dx = 3 mu q / (2 R(x)^3)  (per depth),
// exact as Re -> 0 and as the wall slope -> 0 (stenosis_pressure_drop_estimates.csv, whose excess
// column is 32 int [(R0/R)^4 - 1] d(x/D0) / Re for a tube), and its extension in powers of the wall
// slope for steep stenoses, where the long-wave law alone is 5-11 % off the Stokes flow.
#pragma once
#include <algorithm>
#include <numbers>

#include "bodies/walls/vessel.hpp"

namespace hemosph::app::lubrication {

// -dp/dx per unit flow rate at radius (half-width) R.
inline double resistance(double R, double mu, bool tube) {
  return tube ? 8.0 * mu / (std::numbers::pi * R * R * R * R) : 1.5 * mu / (R * R * R);
}

// Stokes flow beyond the long-wave limit: the expansion of the Stokes equations in the wall slope
// (extended lubrication theory; Tavakol, Froehlicher, Holmes & Stone 2017, Proc. R. Soc. A 473:
// 20170234, to second order; here carried to fourth). With x-derivatives counted by e, the stream
// function psi0 + e^2 psi1 + e^4 psi2 solves the biharmonic equation order by order with no slip at
// the wall and symmetry on the axis; the axial pressure gradient on the axis is then, per unit flow
// rate (Q: the whole flow, per unit depth in 2D), with R1..R4 the x-derivatives of R,
//   channel: -dp/dx / (3 mu Q / (2 R^3)) = 1 - (R R2 - 14 R1^2) / 10
//            - [(-176 R1 R3 - 160 R2^2) R^2 - 17 R^3 R4 + 1768 R R1^2 R2 - 424 R1^4] / 1400
//   tube:    -dp/dx / (8 mu Q / (pi R^4)) = 1 - (R R2 - 11 R1^2) / 6
//            + [R^3 R4 + 44 R^2 R1 R3 + 41 R^2 R2^2 - 476 R R1^2 R2 + 230 R1^4] / 288.
// A wedge (2D) and a cone (3D) of half-angle a, whose Stokes flows are exact (Jeffery-Hamel and
// conical sink flow at Re = 0), check both to O(a^4) (tests/validation/test_stenosis.cpp).
struct SlopeTerms {
  double order0 = 0.0, order2 = 0.0, order4 = 0.0;
  double total() const { return order0 + order2 + order4; }
};

// The pointwise expansion above in units of the local Poiseuille resistance (order0 = 1).
inline SlopeTerms local_gradient_factor(double R, double R1, double R2, double R3, double R4, bool tube) {
  if (tube)
    return {1.0, -(R * R2 - 11.0 * R1 * R1) / 6.0,
            (R * R * R * R4 + 44.0 * R * R * R1 * R3 + 41.0 * R * R * R2 * R2 - 476.0 * R * R1 * R1 * R2 +
             230.0 * R1 * R1 * R1 * R1) /
                288.0};
  return {1.0, -(R * R2 - 14.0 * R1 * R1) / 10.0,
          -((-176.0 * R1 * R3 - 160.0 * R2 * R2) * R * R - 17.0 * R * R * R * R4 + 1768.0 * R * R1 * R1 * R2 -
            424.0 * R1 * R1 * R1 * R1) /
              1400.0};
}

// int resistance dx over one period (midpoint rule, 4000 points), order by order in the slope.
// Over a period the terms with R3 and R4 integrate by parts into R1 and R2 (the profile's R2 may
// jump; R1 is continuous), e.g. for the channel int R2/R^2 = 2 int R1^2/R^3:
//   channel: (3 mu / 2) int [1/R^3 + (6/5) R1^2/R^3 - (2/175) R2^2/R - (239/525) R1^4/R^3] dx
//   tube:    (8 mu / pi) int [1/R^4 + (4/3) R1^2/R^4 - R2^2/(72 R^2) - (13/24) R1^4/R^4] dx.
inline SlopeTerms period_resistance_terms(const bodies::VesselProfile& v, double mu, bool tube) {
  const int n = 4000;
  SlopeTerms s;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) * v.length / n, R = v.R(x), R1 = v.dR(x), R2 = v.d2R(x);
    const double r = resistance(R, mu, tube), R1sq = R1 * R1;
    s.order0 += r;
    if (tube) {
      s.order2 += r * (4.0 / 3.0) * R1sq;
      s.order4 -= r * (R * R * R2 * R2 / 72.0 + (13.0 / 24.0) * R1sq * R1sq);
    } else {
      s.order2 += r * 1.2 * R1sq;
      s.order4 -= r * ((2.0 / 175.0) * R * R * R2 * R2 + (239.0 / 525.0) * R1sq * R1sq);
    }
  }
  const double dx = v.length / n;
  s.order0 *= dx;
  s.order2 *= dx;
  s.order4 *= dx;
  return s;
}

// int resistance(R(x)) dx over one period of the vessel: the long-wave law alone.
inline double period_resistance(const bodies::VesselProfile& v, double mu, bool tube) {
  return period_resistance_terms(v, mu, tube).order0;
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

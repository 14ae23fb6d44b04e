// SPDX-License-Identifier: MIT
// Tumbling or tank-treading, from a cell's history in plane shear u = gamma y e_x: the inclination
// theta of its long axis in the shear plane (unwrapped over half turns) and the mean phase phi of
// its membrane nodes about the centroid (unwrapped), over a window of the run.
//  - Tumbling: the membrane moves with the shape (a body rotation): the shape turned by more than
//    20 deg and the membrane by less than 1.5 times as much, or the shape turned past 90 deg.
//  - Tank-treading: the shape holds its inclination (within 20 deg) while the membrane turns by
//    more than 45 deg, or the membrane turns more than twice as far as the shape.
//  - Otherwise undetermined (the window is too short to tell).
// The rigid reference for tumbling is Jeffery's (1922) orbit of an oblate spheroid of aspect ratio
// r (thickness / diameter) with its axis in the shear plane: for the long (equatorial) axis
//   d theta / dt = -gamma (r^2 cos^2 theta + sin^2 theta) / (1 + r^2),
// period T = 2 pi (r + 1/r) / |gamma| for a whole turn (the axis, which has no sign, is back on its
// line after T / 2). jeffery_rate_factor() finds the factor k for which the orbit
// at k gamma, started from the window's first inclination, turns by the measured angle over the
// window: the measured period is T / k (a partial orbit in its slow phase is then still compared
// fairly, where a mean rate would not be).
#pragma once
#include <cmath>
#include <numbers>
#include <string>

namespace hemosph::app {

// Inclination after time t on Jeffery's orbit from theta0 (RK4, 2000 steps).
inline double jeffery_inclination(double theta0, double t, double gamma, double r) {
  auto rate = [&](double th) {
    const double c = std::cos(th), s = std::sin(th);
    return -gamma * (r * r * c * c + s * s) / (1.0 + r * r);
  };
  const int n = 2000;
  const double h = t / n;
  double th = theta0;
  for (int k = 0; k < n; ++k) {
    const double k1 = rate(th), k2 = rate(th + 0.5 * h * k1), k3 = rate(th + 0.5 * h * k2), k4 = rate(th + h * k3);
    th += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return th;
}

// k such that the orbit at k gamma turns by `turned` (signed, rad) over t from theta0 (bisection on
// [0.01, 100]; the turn grows monotonically with k).
inline double jeffery_rate_factor(double theta0, double turned, double t, double gamma, double r) {
  double lo = 0.01, hi = 100.0;
  auto turn = [&](double k) { return std::abs(jeffery_inclination(theta0, t, k * gamma, r) - theta0); };
  const double target = std::abs(turned);
  if (turn(hi) < target) return hi;
  if (turn(lo) > target) return lo;
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    (turn(mid) < target ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

// shape_turn: the inclination's range over the window (rad, >= 0); membrane_turn: |phi change|.
inline std::string rotation_regime(double shape_turn, double membrane_turn) {
  constexpr double deg = std::numbers::pi / 180.0;
  if (shape_turn > 90.0 * deg) return "tumbling";
  if (shape_turn > 20.0 * deg && membrane_turn < 1.5 * shape_turn) return "tumbling";
  if (shape_turn <= 20.0 * deg && membrane_turn > 45.0 * deg) return "tank-treading";
  if (membrane_turn > 2.0 * shape_turn && membrane_turn > 45.0 * deg) return "tank-treading";
  return "undetermined";
}

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// Repulsive walls (dissertation section 4.5.1): the wall particles of the first layer push fluid
// particles away with a force of their own instead of through pressure (the deeper layers only carry
// the no-slip viscosity). Per unit mass of the fluid particle f, from wall particle w:
//   Lennard-Jones (Monaghan 1994; Eq. 4-18, Eq. 3-7):
//     a = D [(r0/r)^p1 - (r0/r)^p2] (x_f - x_w) / r^2  for r < r0,  r0 = dp, p1 = 12, p2 = 4,
//     D of the order of the squared flow speed (Monaghan: 5 g H).
//   Monaghan's repulsive function (Monaghan & Kos 1999; Eq. 4-19..4-21 as used in SPHysics):
//     a = n_w Gamma(y) chi(x),  Gamma(y) = (beta c0^2 / y) f(y/h), beta = 0.02 (Monaghan 1992),
//     f(q) = 2/3 (q <= 2/3), 2q - 3/2 q^2 (2/3 < q <= 1), (2 - q)^2 / 2 (1 < q < 2), 0 beyond,
//     chi(x) = 1 - x/dp for x < dp,
//   y the fluid particle's distance from the wall surface along the wall normal n_w, x its distance
//   along the wall from w. (Eq. 4-20 as printed is garbled; this is Monaghan & Kos's function.)
#pragma once
#include <algorithm>
#include <cmath>

#include "fluid/vec.hpp"

namespace hemosph::fluid::boundary {

// x_fw = x_f - x_w; returns the acceleration of the fluid particle.
template <int D>
Vec<D> lennard_jones(const Vec<D>& x_fw, double r2, double r0, double strength, double p1, double p2) {
  if (r2 >= r0 * r0 || r2 <= 0.0) return Vec<D>::Zero();
  const double s = r0 / std::sqrt(r2);
  return (strength * (std::pow(s, p1) - std::pow(s, p2)) / r2) * x_fw;
}

// normal: the wall particle's unit normal into the fluid; depth: its depth behind the surface.
template <int D>
Vec<D> monaghan_repulsion(const Vec<D>& x_fw, const Vec<D>& normal, double depth, double h, double dp, double c0,
                          double beta) {
  const double along = x_fw.dot(normal);
  const double y = std::max(along - depth, 0.01 * h);  // behind the surface: the strongest push
  const double x = (x_fw - along * normal).norm();
  const double q = y / h;
  if (q >= 2.0 || x >= dp) return Vec<D>::Zero();
  const double f = q <= 2.0 / 3.0 ? 2.0 / 3.0 : q <= 1.0 ? 2.0 * q - 1.5 * q * q : 0.5 * (2.0 - q) * (2.0 - q);
  return (beta * c0 * c0 / y * f * (1.0 - x / dp)) * normal;
}

}  // namespace hemosph::fluid::boundary

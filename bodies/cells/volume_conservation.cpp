// SPDX-License-Identifier: MIT
#include "bodies/cells/volume_conservation.hpp"

#include <Eigen/Geometry>

namespace hemosph::bodies {

VolumeConservation::VolumeConservation(const MembraneMesh& rest, double modulus)
    : triangles_(rest.triangles), kv_(modulus) {
  v0_ = volume(rest.vertices);
}

double VolumeConservation::volume(const Positions& x) const {
  // Relative to the first node: the same value for any origin, better conditioned far from it.
  double v = 0.0;
  const Eigen::Vector3d& o = x.front();
  for (const auto& t : triangles_) v += (x[t[0]] - o).dot((x[t[1]] - o).cross(x[t[2]] - o));
  return v / 6.0;
}

double VolumeConservation::add_forces(const Positions& x, Positions& f, bool want_energy) const {
  const double v = volume(x);
  const double p = kv_ * (v - v0_) / v0_;  // dU/dV: minus the pressure
  // dV/dx_a = (x_b x x_c) / 6 summed over a's triangles; written with differences so that the
  // node forces sum to zero to round-off: (x_b - x_a) x (x_c - x_a) / 6 for each corner a.
  for (const auto& t : triangles_) {
    const Eigen::Vector3d n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]) / 6.0;
    for (int k = 0; k < 3; ++k) f[t[k]] -= p * n;
  }
  return want_energy ? 0.5 * kv_ * (v - v0_) * (v - v0_) / v0_ : 0.0;
}

}  // namespace hemosph::bodies

// SPDX-License-Identifier: MIT
#include "bodies/cells/area_conservation.hpp"

#include <Eigen/Geometry>

namespace hemosph::bodies {

AreaConservation::AreaConservation(const MembraneMesh& rest, double global_modulus, double local_modulus)
    : triangles_(rest.triangles), ka_(global_modulus), kd_(local_modulus) {
  for (const auto& t : triangles_) {
    const auto& v = rest.vertices;
    a0j_.push_back(0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm());
    a0_ += a0j_.back();
  }
}

double AreaConservation::area(const Positions& x) const {
  double a = 0.0;
  for (const auto& t : triangles_) a += 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
  return a;
}

double AreaConservation::add_forces(const Positions& x, Positions& f, bool want_energy) const {
  const double a = area(x);
  const double global = ka_ * (a - a0_) / a0_;  // dU_global / dA
  double u = 0.5 * ka_ * (a - a0_) * (a - a0_) / a0_;
  for (std::size_t j = 0; j < triangles_.size(); ++j) {
    const auto& t = triangles_[j];
    const Eigen::Vector3d n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
    const double aj = 0.5 * n.norm();
    if (want_energy) u += 0.5 * kd_ * (aj - a0j_[j]) * (aj - a0j_[j]) / a0j_[j];
    const double c = global + kd_ * (aj - a0j_[j]) / a0j_[j];  // dU / dA_j
    // dA_j / dx_a = 0.5 nhat x (x_c - x_b) for the corner a of (a, b, c) counter-clockwise.
    const Eigen::Vector3d nh = n / n.norm();
    for (int k = 0; k < 3; ++k) {
      const int ia = t[k], ib = t[(k + 1) % 3], ic = t[(k + 2) % 3];
      f[ia] -= c * 0.5 * nh.cross(x[ic] - x[ib]);
    }
  }
  return u;
}

}  // namespace hemosph::bodies

// SPDX-License-Identifier: MIT
#include "bodies/cells/dihedral_bending.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace hemosph::bodies {

double DihedralBending::angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                              const Eigen::Vector3d& d) {
  const Eigen::Vector3d b1 = b - a, b2 = c - b, b3 = d - c;
  const Eigen::Vector3d n1 = b1.cross(b2), n2 = b2.cross(b3);
  return std::atan2(b2.norm() * b1.dot(n2), n1.dot(n2));
}

DihedralBending::DihedralBending(const MembraneMesh& rest, double bending_modulus)
    : hinges_(rest.hinges), kb_(2.0 * bending_modulus / std::sqrt(3.0)) {
  for (const auto& h : hinges_) {
    const double t0 = angle(rest.vertices[h[0]], rest.vertices[h[1]], rest.vertices[h[2]], rest.vertices[h[3]]);
    cos0_.push_back(std::cos(t0));
    sin0_.push_back(std::sin(t0));
  }
}

double DihedralBending::add_forces(const Positions& x, Positions& f, bool want_energy) const {
  double u = 0.0;
  for (std::size_t k = 0; k < hinges_.size(); ++k) {
    const auto& h = hinges_[k];
    const Eigen::Vector3d b1 = x[h[1]] - x[h[0]], b2 = x[h[2]] - x[h[1]], b3 = x[h[3]] - x[h[2]];
    const Eigen::Vector3d n1 = b1.cross(b2), n2 = b2.cross(b3);
    const double l2 = b2.norm();
    // theta = atan2(y, c); cos and sin of theta - theta0 from y, c directly (no atan2, sin, cos).
    const double y = l2 * b1.dot(n2), c = n1.dot(n2);
    const double r = std::sqrt(y * y + c * c);
    const double st = y / r, ct = c / r;
    if (want_energy) u += kb_ * (1.0 - (ct * cos0_[k] + st * sin0_[k]));
    const double du = kb_ * (st * cos0_[k] - ct * sin0_[k]);  // dU/dtheta = kb sin(theta - theta0)
    // d theta / d x for the four points; they sum to zero (translation) and carry no torque.
    const Eigen::Vector3d ga = -(l2 / n1.squaredNorm()) * n1;
    const Eigen::Vector3d gd = (l2 / n2.squaredNorm()) * n2;
    const double p = b1.dot(b2) / (l2 * l2), q = b3.dot(b2) / (l2 * l2);
    const Eigen::Vector3d gb = -(1.0 + p) * ga + q * gd;
    const Eigen::Vector3d gc = -(1.0 + q) * gd + p * ga;
    f[h[0]] -= du * ga;
    f[h[1]] -= du * gb;
    f[h[2]] -= du * gc;
    f[h[3]] -= du * gd;
  }
  return u;
}

}  // namespace hemosph::bodies

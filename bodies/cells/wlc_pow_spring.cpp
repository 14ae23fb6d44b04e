// SPDX-License-Identifier: MIT
#include "bodies/cells/wlc_pow_spring.hpp"

#include <cmath>
#include <stdexcept>

namespace hemosph::bodies {
namespace {

// l^m, exact and fast for the usual integer exponents.
inline double power(double l, double m) {
  if (m == 2.0) return l * l;
  if (m == 3.0) return l * l * l;
  return std::pow(l, m);
}

}  // namespace

WlcPowSpring::WlcPowSpring(const MembraneMesh& rest, double shear_modulus, double x0, double exponent)
    : edges_(rest.edges), m_(exponent) {
  if (!(x0 > 0.0 && x0 < 1.0)) throw std::invalid_argument("WLC-POW spring: x0 = l0/lmax must be in (0, 1)");
  if (!(exponent > 1.0)) throw std::invalid_argument("WLC-POW spring: the power exponent must be > 1");
  // g(x0) = 1/(4(1-x0)^2) - 1/4 + x0 is the WLC tension at rest in units of kBT/p; kp balances it.
  // U''(l0) = (a / l0) [x0 (1/(2(1-x0)^3) + 1) + m g(x0)], set equal to 4 mu0 / sqrt(3).
  const double g = 1.0 / (4.0 * (1.0 - x0) * (1.0 - x0)) - 0.25 + x0;
  const double c = x0 * (1.0 / (2.0 * std::pow(1.0 - x0, 3)) + 1.0) + exponent * g;
  for (const auto& e : edges_) {
    Spring s;
    s.l0 = (rest.vertices[e[1]] - rest.vertices[e[0]]).norm();
    s.lm = s.l0 / x0;
    s.a = 4.0 * shear_modulus * s.l0 / (std::sqrt(3.0) * c);
    s.kp = s.a * g * std::pow(s.l0, exponent);
    springs_.push_back(s);
  }
}

double WlcPowSpring::tension(std::size_t e, double l) const {
  const Spring& s = springs_[e];
  const double x = std::min(l / s.lm, 0.99);  // beyond 0.99 lm the force is the (huge) value there
  const double wlc = s.a * (1.0 / (4.0 * (1.0 - x) * (1.0 - x)) - 0.25 + x);
  return wlc - s.kp / power(l, m_);
}

double WlcPowSpring::add_forces(const Positions& x, Positions& f, bool want_energy) const {
  double u = 0.0;
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    const auto [i, j] = edges_[k];
    const Eigen::Vector3d r = x[j] - x[i];
    const double l = r.norm();
    const Spring& s = springs_[k];
    if (want_energy) {
      const double xr = std::min(l / s.lm, 0.99);
      u += s.a * s.lm / 4.0 * (3.0 * xr * xr - 2.0 * xr * xr * xr) / (1.0 - xr) +
           s.kp / ((m_ - 1.0) * power(l, m_ - 1.0));
    }
    const Eigen::Vector3d fi = (tension(k, l) / l) * r;  // pulls i toward j when stretched
    f[i] += fi;
    f[j] -= fi;
  }
  return u;
}

double WlcPowSpring::max_strain(const Positions& x) const {
  double s = 0.0;
  for (std::size_t k = 0; k < edges_.size(); ++k)
    s = std::max(s, (x[edges_[k][1]] - x[edges_[k][0]]).norm() / springs_[k].l0 - 1.0);
  return s;
}

}  // namespace hemosph::bodies

// SPDX-License-Identifier: MIT
// The reference for drug particles riding a uniform flow through a continuum porous medium: the
// volume-averaged transport equation in the pore liquid (Bear 1972, ch. 10), in one dimension,
//   dc/dt + v dc/dz = D_p d2c/dz2,   v = u_s / eps,  D_p = D / tau,
// between two planes that nothing crosses (zero total flux v c - D_p dc/dz), solved by finite
// volumes (central fluxes, Crank-Nicolson, a tridiagonal solve per step). The cells' Peclet
// number v dz / D_p is checked to stay under 2, where central fluxes stay monotone.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hemosph::app::drug_walk {

class AdvectionDiffusion1D {
 public:
  // The drug uniform in [start_lo, start_hi] within [lo, hi] at t = 0, n cells.
  AdvectionDiffusion1D(double lo, double hi, double start_lo, double start_hi, double velocity, double diffusivity,
                       int n = 2000)
      : lo_(lo), dz_((hi - lo) / n), v_(velocity), d_(diffusivity), c_(static_cast<std::size_t>(n), 0.0) {
    if (!(hi > lo) || !(start_hi > start_lo) || !(diffusivity > 0.0) || n < 10)
      throw std::invalid_argument("AdvectionDiffusion1D: empty interval, start or diffusivity");
    if (std::abs(v_) * dz_ / d_ > 2.0)
      throw std::invalid_argument("AdvectionDiffusion1D: cell Peclet number over 2; use more cells");
    for (std::size_t i = 0; i < c_.size(); ++i) c_[i] = overlap(i, start_lo, start_hi) / (start_hi - start_lo);
  }

  // Advances to time t (from the current time) in steps of at most dt.
  void advance_to(double t, double dt) {
    while (time_ < t * (1.0 - 1e-12)) {
      const double h = std::min(dt, t - time_);
      step(h);
      time_ += h;
    }
  }

  // The fraction of the drug below the height z.
  double fraction_below(double z) const {
    double f = 0.0;
    for (std::size_t i = 0; i < c_.size(); ++i) f += c_[i] * overlap(i, lo_ - 1.0, z) / dz_;
    return f;
  }

 private:
  // Length of cell i inside [a, b].
  double overlap(std::size_t i, double a, double b) const {
    const double z0 = lo_ + static_cast<double>(i) * dz_, z1 = z0 + dz_;
    return std::max(0.0, std::min(z1, b) - std::max(z0, a));
  }

  // The flux divergence as a tridiagonal operator: dc_i/dt = l_i c_{i-1} + m_i c_i + u_i c_{i+1};
  // flux through face i+1/2: v (c_i + c_{i+1}) / 2 - D (c_{i+1} - c_i) / dz, zero at both ends.
  void step(double h) {
    const std::size_t n = c_.size();
    const double a = v_ / (2.0 * dz_), b = d_ / (dz_ * dz_);
    std::vector<double> l(n, 0.0), m(n, 0.0), u(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (i + 1 < n) m[i] += -a + -b, u[i] += -a + b;  // minus the flux out through the upper face
      if (i > 0) m[i] += a - b, l[i] += a + b;         // plus the flux in through the lower face
    }
    // Crank-Nicolson: (I - h/2 A) c' = (I + h/2 A) c.
    std::vector<double> rhs(n), lo(n), di(n), up(n);
    for (std::size_t i = 0; i < n; ++i) {
      rhs[i] =
          c_[i] + 0.5 * h * (m[i] * c_[i] + (i > 0 ? l[i] * c_[i - 1] : 0.0) + (i + 1 < n ? u[i] * c_[i + 1] : 0.0));
      lo[i] = -0.5 * h * l[i], di[i] = 1.0 - 0.5 * h * m[i], up[i] = -0.5 * h * u[i];
    }
    for (std::size_t i = 1; i < n; ++i) {  // Thomas algorithm
      const double w = lo[i] / di[i - 1];
      di[i] -= w * up[i - 1], rhs[i] -= w * rhs[i - 1];
    }
    c_[n - 1] = rhs[n - 1] / di[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) c_[i] = (rhs[i] - up[i] * c_[i + 1]) / di[i];
  }

  double lo_, dz_, v_, d_, time_ = 0.0;
  std::vector<double> c_;  // the drug in each cell, as a fraction of all of it (sums to 1)
};

}  // namespace hemosph::app::drug_walk

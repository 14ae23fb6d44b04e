// SPDX-License-Identifier: MIT
#include "bodies/cells/optical_tweezers.hpp"

#include <cmath>
#include <stdexcept>

namespace hemosph::bodies {

OpticalTweezers::OpticalTweezers(RedBloodCell& cell, const TweezersSettings& s) : cell_(cell), s_(s) {
  const Positions x = cell.positions();
  std::size_t imin = 0, imax = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].x() < x[imin].x()) imin = i;
    if (x[i].x() > x[imax].x()) imax = i;
  }
  const double r = 0.5 * s.contact_diameter;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if ((x[i] - x[imin]).norm() <= r) left_.push_back(static_cast<int>(i));
    if ((x[i] - x[imax]).norm() <= r) right_.push_back(static_cast<int>(i));
  }
  if (left_.empty() || right_.empty()) throw std::invalid_argument("optical tweezers: empty contact patch");
  dt_ = s.time_step > 0.0 ? s.time_step : cell.stable_time_step();
  // The slowest elastic mode of the stretched cell is a whole-cell extension; the drag is set to
  // damp it about critically: omega_min ~ sqrt(mu0 / M) (membrane stiffness over the cell mass).
  drag_ = s.drag_rate;
  cell.set_relaxation_drag(drag_);
}

StretchPoint OpticalTweezers::equilibrate(double force) {
  Positions& load = cell_.load();
  for (auto& f : load) f.setZero();
  for (int i : left_) load[i] = Eigen::Vector3d(-force / left_.size(), 0, 0);
  for (int i : right_) load[i] = Eigen::Vector3d(force / right_.size(), 0, 0);
  StretchPoint p;
  p.force = force;
  const int steps = std::max(1, static_cast<int>(std::ceil(s_.window / dt_)));
  CellMeasures last = cell_.measure();
  for (double t = 0.0; t < s_.max_time; t += steps * dt_) {
    for (int k = 0; k < steps; ++k) cell_.step(dt_);
    const CellMeasures now = cell_.measure();
    p.relaxation_time = t + steps * dt_;
    if (!std::isfinite(now.axial)) break;
    const bool settled =
        std::abs(now.axial - last.axial) < s_.tolerance && std::abs(now.transverse - last.transverse) < s_.tolerance;
    last = now;
    if (settled) {
      p.converged = true;
      break;
    }
  }
  p.shape = last;
  return p;
}

}  // namespace hemosph::bodies

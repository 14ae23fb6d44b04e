// SPDX-License-Identifier: MIT
// A neutrally buoyant free disc (2D) or sphere (3D) in plane Couette flow, centred between the
// walls: at vanishing particle Reynolds number it spins at half the shear rate, the angular velocity
// of the fluid, w = -gamma/2 about z for u_x = gamma y (Jeffery 1922; for a circular cylinder the
// same rigid rotation of the undisturbed flow is torque-free). The shear rate is the walls'
// (v_x(top) - v_x(bottom)) / gap. Over the last 40 % of the run (after the disturbance of the start
// has diffused over the disc's neighbourhood) it averages the body's angular velocity, and reports
// its drift from the centre line (zero by symmetry) and the particle Reynolds number gamma a^2/nu.
// Confinement lowers the rate by O((2a/H)^2) (a free cylinder between plane walls); the shipped case
// keeps 2a/H = 1/8, and the tolerance (5 %) is the coupling issue's.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"
#include "coupling/rigid_body_markers.hpp"
#include "coupling/wall_body.hpp"

namespace hemosph::app {
namespace {

template <int D>
class JefferyRotation final : public Monitor<D> {
 public:
  explicit JefferyRotation(const Scene<D>& s) {
    double top = -1e300, bottom = 1e300;
    for (const auto& b : s.coupling.bodies()) {
      if (const auto* w = dynamic_cast<const coupling::WallBody<D>*>(b.get())) {
        top = std::max(top, w->velocity()[0]);
        bottom = std::min(bottom, w->velocity()[0]);
      } else if (const auto* r = dynamic_cast<const coupling::RigidBodyMarkers<D>*>(b.get())) {
        if (body_) throw InputError("validation: jeffery_rotation needs exactly one free body");
        body_ = r;
      }
    }
    if (!body_) throw InputError("validation: jeffery_rotation needs one obstacle with motion: free");
    if (s.layout.conduit != Conduit::channel || !(s.layout.gap > 0.0))
      throw InputError("validation: jeffery_rotation needs walls on y_min and y_max (a plane Couette cell)");
    gamma_ = (top - bottom) / s.layout.gap;
    if (gamma_ == 0.0)
      throw InputError("validation: jeffery_rotation needs the walls to slide (walls[].velocity along x)");
    y0_ = body_->position()[1];
    for (const auto& o : s.obstacles.listed)
      if (o.free) radius_ = o.radius;
    nu_ = s.scales.kinematic_viscosity;
    gap_ = s.layout.gap;
    end_ = s.run.end_time;
    tol_ = s.validation->tolerance;
  }

  void sample(double t, Scene<D>&) override {
    if (t < 0.6 * end_ || t == last_) return;
    last_ = t;
    omega_sum_ += body_->angular_velocity().z();
    drift_ = std::max(drift_, std::abs(body_->position()[1] - y0_));
    ++n_;
  }

  std::vector<MetricRow> results() const override {
    if (n_ == 0) return {{"rotation rate", std::nan(""), "no samples in the last 40 % of the run", tol_, false}};
    const double omega = omega_sum_ / n_, expected = -0.5 * gamma_;
    const double e = std::abs(omega / expected - 1.0);
    std::vector<MetricRow> rows;
    rows.push_back({fmt::format("rotation rate error (w = {:.5g} rad/s at shear rate {:.4g} 1/s, 2a/H = {:.3f})", omega,
                                gamma_, 2.0 * radius_ / gap_),
                    e, fmt::format("Jeffery 1922: w = -gamma/2 = {:.5g} rad/s", expected), tol_, e <= tol_});
    MetricRow drift{"cross-stream drift of the centre / radius", drift_ / radius_, "0 by symmetry", 0.0, true};
    drift.informational = true;
    rows.push_back(drift);
    MetricRow re{"particle Reynolds number gamma a^2 / nu", std::abs(gamma_) * radius_ * radius_ / nu_, "<< 1 (Stokes)",
                 0.0, true};
    re.informational = true;
    rows.push_back(re);
    return rows;
  }

 private:
  const coupling::RigidBodyMarkers<D>* body_ = nullptr;
  double gamma_ = 0, y0_ = 0, radius_ = 0, nu_ = 0, gap_ = 0, end_ = 0, tol_ = 0, last_ = -1;
  double omega_sum_ = 0, drift_ = 0;
  int n_ = 0;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_jeffery_monitor(const Scene<D>& scene) {
  return std::make_unique<JefferyRotation<D>>(scene);
}

template std::unique_ptr<Monitor<2>> make_jeffery_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_jeffery_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

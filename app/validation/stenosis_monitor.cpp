// SPDX-License-Identifier: MIT
// Steady flow through a periodic stenosed vessel driven by a body force F, against the long-wave
// (lubrication) estimate, exact as Re -> 0 and as the wall slope -> 0 (see
// stenosis_pressure_drop_estimates.csv): the local Poiseuille law integrated along the vessel,
//   tube:    dp/dx = -8 mu Q / (pi R(x)^4),      channel: dp/dx = -3 mu q / (2 R(x)^3) (per depth).
// Over the period the driving pressure drop is rho F L, so the estimate predicts the flow rate
// Q_lub = rho F L / int (resistance) dx, and, from the measured Q, the excess pressure drop of the
// stenosis over a straight vessel: Q int (resistance(R) - resistance(R0)) dx. The rows compare
// the measured flow rate with Q_lub and the measured excess, rho F L - Q L resistance(R0), with
// the estimate. The flow rate is averaged over the last fifth of the run, which must be steady.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "app/validation/lubrication.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

template <int D>
class StenosisLubrication final : public Monitor<D> {
 public:
  explicit StenosisLubrication(const Scene<D>& s) : v_(s.vessel.value_or(bodies::VesselProfile{})) {
    if (!s.vessel) throw std::runtime_error("validation: stenosis_lubrication needs a vessel");
    const auto& m = s.solver->model();
    if (m.body_force.periodic() || m.body_force.slab)
      throw std::runtime_error("validation: stenosis_lubrication needs a steady body force on all fluid (body_force.mean)");
    F_ = m.body_force.mean[0];
    mu_ = s.scales.kinematic_viscosity * m.rho0;
    rho_ = m.rho0;
    tol_ = s.validation->tolerance;
    end_ = s.run.end_time;
    resistance_ = lubrication::period_resistance(v_, mu_, D == 3);
  }

  void sample(double t, Scene<D>& s) override {
    if (t < 0.8 * end_ || t == last_) return;
    last_ = t;
    const auto& p = s.solver->particles();
    double flux = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) flux += p.mass[i] / p.density[i] * p.velocity[i][0];
    q_.push_back(flux / v_.length);
  }

  std::vector<MetricRow> results() const override {
    if (q_.size() < 2) return {{"flow rate", std::nan(""), "no samples in the last fifth", tol_, false}};
    double q = 0.0;
    for (double x : q_) q += x;
    q /= static_cast<double>(q_.size());
    const double drift = std::abs(q_.back() - q_.front()) / std::abs(q);
    const double drive = rho_ * F_ * v_.length;
    const double q_lub = drive / resistance_;
    const double excess = drive - q * v_.length * resistance(v_.radius);
    const double excess_lub = q * (resistance_ - v_.length * resistance(v_.radius));
    const double e_q = std::abs(q / q_lub - 1.0), e_dp = std::abs(excess / excess_lub - 1.0);
    const double D0 = 2.0 * v_.radius, area = D == 2 ? D0 : std::numbers::pi * v_.radius * v_.radius;
    const double U = q / area, Re = rho_ * U * D0 / mu_;
    return {
        {fmt::format("flow rate steady over the last fifth (drift, Re = {:.3g})", Re), drift, "steady", 0.2 * tol_,
         drift <= 0.2 * tol_},
        {fmt::format("flow rate vs lubrication (Q = {:.5g})", q), e_q, fmt::format("Q_lub = {:.5g}", q_lub), tol_, e_q <= tol_},
        {fmt::format("stenosis excess pressure drop vs lubrication ({:.5g} Pa, {:.4g} rho U^2)", excess, excess / (rho_ * U * U)),
         e_dp, fmt::format("lubrication {:.5g} Pa", excess_lub), tol_, e_dp <= tol_}};
  }

 private:
  double resistance(double R) const { return lubrication::resistance(R, mu_, D == 3); }
  bodies::VesselProfile v_;
  double F_ = 0, mu_ = 0, rho_ = 0, tol_ = 0, end_ = 0, last_ = -1.0, resistance_ = 0.0;
  std::vector<double> q_;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_stenosis_monitor(const Scene<D>& scene) {
  return std::make_unique<StenosisLubrication<D>>(scene);
}
template std::unique_ptr<Monitor<2>> make_stenosis_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_stenosis_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// Steady flow through a periodic stenosed vessel driven by a body force F, against the Stokes flow
// of that geometry as the lubrication expansion in the wall slope gives it to fourth order
// (lubrication.hpp; the long-wave law alone, exact only as the slope -> 0, is 9-11 % off at a 75 %
// stenosis): the resistance per period int r dx, with
//   tube: r = 8 mu / (pi R^4) [1 + O(R'^2)],   channel: r = 3 mu / (2 R^3) [1 + O(R'^2)] (per depth).
// Over the period the driving pressure drop is rho F L, so the estimate predicts the flow rate
// Q_S = rho F L / int r dx, and, from the measured Q, the excess pressure drop of the stenosis over
// a straight vessel: Q int (r - r(R0)) dx. The rows compare the measured flow rate with Q_S and the
// measured excess, rho F L - Q L r(R0), with the estimate; the long-wave figures and the size of the
// expansion's last term (its own uncertainty) are reported beside them. The flow rate is averaged
// over the last fifth of the run, which must be steady.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/lubrication.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

template <int D>
class StenosisLubrication final : public Monitor<D> {
 public:
  explicit StenosisLubrication(const Scene<D>& s) : v_(s.layout.vessel.value_or(bodies::VesselProfile{})) {
    if (!s.layout.vessel) throw InputError("validation: stenosis_lubrication needs a vessel");
    const auto& m = s.solver->model();
    if (m.body_force.periodic() || m.body_force.slab)
      throw InputError("validation: stenosis_lubrication needs a steady body force on all fluid (body_force.mean)");
    F_ = m.body_force.mean[0];
    mu_ = s.scales.kinematic_viscosity * m.rho0;
    rho_ = m.rho0;
    tol_ = s.validation->tolerance;
    end_ = s.run.end_time;
    terms_ = lubrication::period_resistance_terms(v_, mu_, D == 3);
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
    const double drive = rho_ * F_ * v_.length, straight = v_.length * resistance(v_.radius);
    const double q_stokes = drive / terms_.total(), q_lub = drive / terms_.order0;
    const double excess = drive - q * straight;
    const double excess_stokes = q * (terms_.total() - straight), excess_lub = q * (terms_.order0 - straight);
    const double e_q = std::abs(q / q_stokes - 1.0), e_dp = std::abs(excess / excess_stokes - 1.0);
    const double D0 = 2.0 * v_.radius, area = D == 2 ? D0 : std::numbers::pi * v_.radius * v_.radius;
    const double U = q / area, Re = rho_ * U * D0 / mu_;
    MetricRow long_wave{
        fmt::format("long-wave law alone (classical lubrication): flow rate {:+.2f} %, excess {:+.2f} % off it",
                    100.0 * (q / q_lub - 1.0), 100.0 * (excess / excess_lub - 1.0)),
        std::abs(q / q_lub - 1.0), fmt::format("Q_lub = {:.5g}, excess {:.5g} Pa", q_lub, excess_lub), 0.0, true};
    long_wave.informational = true;
    MetricRow truncation{"the Stokes estimate's last (4th-order) term, share of the resistance",
                         std::abs(terms_.order4) / terms_.total(),
                         fmt::format("2nd-order term {:.3g}", terms_.order2 / terms_.total()), 0.0, true};
    truncation.informational = true;
    return {{fmt::format("flow rate steady over the last fifth (drift, Re = {:.3g})", Re), drift, "steady", 0.2 * tol_,
             drift <= 0.2 * tol_},
            {fmt::format("flow rate vs Stokes (lubrication to 4th order in the slope; Q = {:.5g})", q), e_q,
             fmt::format("Q_S = {:.5g}", q_stokes), tol_, e_q <= tol_},
            {fmt::format("stenosis excess pressure drop vs Stokes ({:.5g} Pa, {:.4g} rho U^2)", excess,
                         excess / (rho_ * U * U)),
             e_dp, fmt::format("Stokes estimate {:.5g} Pa", excess_stokes), tol_, e_dp <= tol_},
            long_wave,
            truncation};
  }

 private:
  double resistance(double R) const { return lubrication::resistance(R, mu_, D == 3); }
  bodies::VesselProfile v_;
  double F_ = 0, mu_ = 0, rho_ = 0, tol_ = 0, end_ = 0, last_ = -1.0;
  lubrication::SlopeTerms terms_;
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

// SPDX-License-Identifier: MIT
// Steady flow through a stenosed vessel with open ends (inlet and outlet buffers) at the flow rate
// the inlet prescribes, Q = U A (A = 2 R0 per depth in 2D, pi R0^2 in 3D), against the Stokes flow
// of the geometry as the lubrication expansion in the wall slope gives it (lubrication.hpp, the
// same estimate as the periodic stenosis row): the pressure drop between a station a in the middle
// of the straight part upstream of the stenosis and a station b in the middle of the one downstream,
//   dp(a, b) = Q [int_0^L r dx - (L - (b - a)) r(R0)],
// r the resistance per unit length (the straight parts outside [a, b] taken off). The measured
// drop is the difference of the mean fluid pressure of a cross-section slab four spacings wide at
// each station, averaged over the probes of the last fifth of the run (which must be steady).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "app/errors.hpp"
#include "app/validation/lubrication.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

template <int D>
class OpenStenosis final : public Monitor<D> {
 public:
  explicit OpenStenosis(const Scene<D>& s) : v_(s.layout.vessel.value_or(bodies::VesselProfile{})) {
    const auto& m = s.solver->model();
    if (!s.layout.vessel || !m.open_boundary || m.open_boundary->profile != fluid::InletProfile::parabolic)
      throw InputError("validation: stenosis_open needs a vessel with open_boundaries and the parabolic inlet");
    if (!m.open_boundary->harmonics.empty() || m.body_force.peak_magnitude() > 0.0)
      throw InputError("validation: stenosis_open needs a steady inlet and no body force");
    const double upstream = v_.center - 0.5 * v_.stenosis_length, downstream = v_.center + 0.5 * v_.stenosis_length;
    dp_ = m.dp;
    if (upstream < 8.0 * dp_ || v_.length - downstream < 8.0 * dp_)
      throw InputError(
          "validation: stenosis_open needs straight vessel of at least 8 spacings on both sides of the "
          "stenosis (the stations sit in their middles)");
    a_ = 0.5 * upstream;
    b_ = 0.5 * (downstream + v_.length);
    mu_ = s.scales.kinematic_viscosity * m.rho0;
    rho_ = m.rho0;
    const double area = D == 3 ? std::numbers::pi * v_.radius * v_.radius : 2.0 * v_.radius;
    q_ = m.open_boundary->mean_speed * area;
    tol_ = s.validation->tolerance;
    end_ = s.run.end_time;
    terms_ = lubrication::period_resistance_terms(v_, mu_, D == 3);
  }

  void sample(double t, Scene<D>& s) override {
    if (t < 0.8 * end_ || t == last_) return;
    last_ = t;
    const auto& p = s.solver->particles();
    double pa = 0.0, pb = 0.0, flux = 0.0;
    std::size_t na = 0, nb = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double x = p.position[i][0];
      if (x >= 0.0 && x < v_.length) flux += p.mass[i] / p.density[i] * p.velocity[i][0];
      if (std::abs(x - a_) < 2.0 * dp_) pa += p.pressure[i], ++na;
      if (std::abs(x - b_) < 2.0 * dp_) pb += p.pressure[i], ++nb;
    }
    drops_.push_back(pa / static_cast<double>(na) - pb / static_cast<double>(nb));
    flows_.push_back(flux / v_.length);
  }

  std::vector<MetricRow> results() const override {
    if (drops_.size() < 2) return {{"pressure drop", std::nan(""), "no samples in the last fifth", tol_, false}};
    double drop = 0.0, flow = 0.0;
    for (std::size_t k = 0; k < drops_.size(); ++k) drop += drops_[k], flow += flows_[k];
    drop /= static_cast<double>(drops_.size());
    flow /= static_cast<double>(flows_.size());
    // Drift: the mean of the last half of the samples against the first half's.
    const std::size_t h = drops_.size() / 2;
    double first = 0.0, second = 0.0;
    for (std::size_t k = 0; k < drops_.size(); ++k) (k < h ? first : second) += drops_[k];
    first /= static_cast<double>(h);
    second /= static_cast<double>(drops_.size() - h);
    const double drift = std::abs(second - first) / std::abs(drop);
    const double outside = (v_.length - (b_ - a_)) * lubrication::resistance(v_.radius, mu_, D == 3);
    const double stokes = q_ * (terms_.total() - outside), long_wave = q_ * (terms_.order0 - outside);
    const double e = std::abs(drop / stokes - 1.0);
    const double D0 = 2.0 * v_.radius, U = q_ / (D == 3 ? std::numbers::pi * v_.radius * v_.radius : D0);
    MetricRow lw{fmt::format("long-wave law alone: drop {:+.2f} % off it", 100.0 * (drop / long_wave - 1.0)),
                 std::abs(drop / long_wave - 1.0), fmt::format("{:.5g} Pa", long_wave), 0.0, true};
    lw.informational = true;
    MetricRow fr{"flow rate sum V u / L over the inlet's Q", flow / q_, fmt::format("Q = {:.5g}", q_), 0.0, true};
    fr.informational = true;
    return {{fmt::format("pressure drop steady over the last fifth (drift, Re = {:.3g})", rho_ * U * D0 / mu_), drift,
             "steady", 0.2 * tol_, drift <= 0.2 * tol_},
            {fmt::format("pressure drop between the straight parts' middles vs Stokes ({:.5g} Pa)", drop), e,
             fmt::format("Stokes estimate {:.5g} Pa (x = {:.3g} to {:.3g} m)", stokes, a_, b_), tol_, e <= tol_},
            lw,
            fr};
  }

 private:
  bodies::VesselProfile v_;
  double dp_ = 0, a_ = 0, b_ = 0, mu_ = 0, rho_ = 0, q_ = 0, tol_ = 0, end_ = 0, last_ = -1.0;
  lubrication::SlopeTerms terms_;
  std::vector<double> drops_, flows_;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_open_stenosis_monitor(const Scene<D>& scene) {
  return std::make_unique<OpenStenosis<D>>(scene);
}
template std::unique_ptr<Monitor<2>> make_open_stenosis_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_open_stenosis_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

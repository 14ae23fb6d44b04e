// SPDX-License-Identifier: MIT
// Womersley flow in a periodic channel or pipe driven by the oscillating body force
// f(t) = A/rho sin(omega t + phase) (+ a steady part): over the last full period the run is sampled
// at 24 equal steps, and the complex amplitude (first Fourier coefficient) of the centre-line
// velocity, the flow rate and the wall shear stress is compared with the exact one
// (app/validation/womersley): amplitude error (relative) and phase error (degrees). The velocity
// profile error at every sample completes the table. A time-compressed run (period T/K) is
// compared with the exact flow at the physical alpha, phase for phase.
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"
#include "app/validation/womersley.hpp"

namespace hemosph::app {
namespace {

using cd = std::complex<double>;
constexpr int kSamples = 24;

template <int D>
class WomersleyMonitor final : public Monitor<D> {
 public:
  explicit WomersleyMonitor(const Scene<D>& s) {
    const auto& m = s.solver->model();
    if (s.layout.conduit == Conduit::none || (s.layout.vessel && s.layout.vessel->s0 > 0.0))
      throw InputError(
          "validation: womersley needs a straight channel or pipe (a vessel without stenosis, or "
          "walls on both sides of one axis)");
    geometry_ = s.layout.conduit == Conduit::pipe ? womersley::Geometry::pipe : womersley::Geometry::channel;
    if (!s.layout.vessel && geometry_ == womersley::Geometry::channel) {
      // A box channel: walls on y_min / y_max, flow along x.
      centre_ = 0.5 * (s.solver->domain().lo[1] + s.solver->domain().hi[1]);
    }
    half_ = 0.5 * s.layout.gap;
    nu_ = s.scales.kinematic_viscosity;
    rho_ = m.rho0;
    force_amp_ = m.body_force.amplitude[0];
    force_mean_ = m.body_force.mean[0];
    phase_ = m.body_force.phase;
    period_ = m.body_force.period;
    omega_ = 2.0 * std::numbers::pi / period_;
    // With time compression the run's period is T/K; it is compared at equal phase with the exact
    // flow of the physical period T (alpha of T): the rows measure the compression's error too.
    alpha_ = half_ * std::sqrt(omega_ / (s.run.time_compression * nu_));
    length_ = s.solver->domain().hi[0] - s.solver->domain().lo[0];
    tol_ = s.validation->tolerance;
    phase_tol_ = s.validation->phase_tolerance.value_or(2.0);
    end_ = s.run.end_time;
    dp_ = m.dp;
    kernel_walls_ = fluid::kernel_walls(m.wall_model);
    noise_tol_ = s.validation->noise_tolerance.value_or(0.01);  // 1 % of the wall shear stress scale
    if (!(nu_ > 0.0) || force_amp_ == 0.0)
      throw InputError("validation: womersley needs a viscosity and body_force.amplitude along x");
    // Start-up transient: slowest mode exp(-lambda nu t / l^2), lambda = pi^2/4 (channel), 5.783 (pipe).
    const double lambda = geometry_ == womersley::Geometry::pipe ? 5.783 : std::numbers::pi * std::numbers::pi / 4.0;
    const double left = std::exp(-lambda * nu_ * (end_ - period_) / (half_ * half_));
    if (end_ < period_ || left > 0.1 * tol_)
      throw InputError(fmt::format(
          "validation: womersley analyses the last period, but the start-up transient is still {:.2g} of the signal at "
          "its start; run to at least {:.4g} s",
          left, period_ + std::log(10.0 / tol_) * half_ * half_ / (lambda * nu_)));
    for (int k = 0; k < kSamples; ++k) times_.push_back(end_ - period_ + period_ * (k + 1) / kSamples);
  }

  std::vector<double> sample_times() const override { return times_; }

  void sample(double t, Scene<D>& s) override {
    // Each sample time once: a probe or frame time within the match tolerance of a sample time is
    // the same sample (matching by time alone took both).
    const auto it = std::find_if(times_.begin(), times_.end(), [&](double x) { return std::abs(x - t) < 1e-9 * end_; });
    if (it == times_.end()) return;
    const auto k = static_cast<std::size_t>(it - times_.begin());
    taken_.resize(times_.size(), false);
    if (taken_[k]) return;
    taken_[k] = true;
    const auto& p = s.solver->particles();
    // Velocity scale U (centre line), flow-rate and wall-shear scales of the steady flow under A.
    const double A = force_amp_ * rho_, mu = nu_ * rho_;
    const bool pipe = geometry_ == womersley::Geometry::pipe;
    const double U = pipe ? A * half_ * half_ / (4.0 * mu) : A * half_ * half_ / (2.0 * mu);
    const cd forcing =
        std::polar(1.0, phase_ - 0.5 * std::numbers::pi);  // sin(wt + phase) = Re{e^{i(wt + phase - pi/2)}}
    const cd rot = std::polar(1.0, omega_ * t);
    const double steady_centre = force_mean_ * rho_ / A * U;  // steady part scales like the amplitude part
    double centre_sum = 0.0, centre_n = 0.0, flux = 0.0, err2 = 0.0, ref2 = 0.0;
    cd centre_exact = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double rho_pos = pipe ? p.position[i].tail(D - 1).norm() : std::abs(p.position[i][1] - centre_);
      const double x = std::min(rho_pos / half_, 1.0);
      const double exact =
          U * (std::real(womersley::velocity(geometry_, alpha_, x) * forcing * rot)) + steady_centre * (1.0 - x * x);
      const double u = p.velocity[i][0];
      err2 += (u - exact) * (u - exact);
      ref2 += exact * exact;
      flux += p.mass[i] / p.density[i] * u;
      // The innermost lattice particles (at dp/2 in a channel, dp/sqrt(2) in a pipe) stand for the
      // centre line; their exact amplitude is averaged over the same particles.
      if (rho_pos < 0.75 * dp_) {
        centre_sum += u;
        centre_n += 1.0;
        centre_exact += womersley::velocity(geometry_, alpha_, x);
      }
    }
    double wall_force = 0.0;
    for (const auto& b : s.coupling.bodies()) wall_force += b->force()[0];
    // Wall pressure spread: in this flow the pressure is uniform, so any spread over the first wall
    // layer is the wall model's noise.
    double ws = 0.0, wsq = 0.0, wn = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (!p.is_fluid(i) && p.wall_distance[i] < 0.5 * dp_ * 1.000001)
        ws += p.pressure[i], wsq += p.pressure[i] * p.pressure[i], wn += 1.0;
    if (wn > 0) wall_spread2_ += std::max(0.0, wsq / wn - (ws / wn) * (ws / wn));
    const double wall_area = pipe ? 2.0 * std::numbers::pi * half_ * length_ : 2.0 * length_;  // per depth in 2D
    if (centre_n > 0) centre_z_ = centre_exact / centre_n;
    samples_.push_back({t, centre_n > 0 ? centre_sum / centre_n : std::nan(""), flux / length_, wall_force / wall_area,
                        s.solver->rates_time()});
    profile_error_ = std::max(profile_error_, std::sqrt(err2));
    profile_ref_ = std::max(profile_ref_, std::sqrt(ref2));
  }

  std::vector<MetricRow> results() const override {
    if (samples_.size() != times_.size())
      return {{"Womersley samples", static_cast<double>(samples_.size()), "24 samples over the last period", 0, false}};
    const double A = force_amp_ * rho_, mu = nu_ * rho_;
    const bool pipe = geometry_ == womersley::Geometry::pipe;
    const cd forcing = std::polar(1.0, phase_ - 0.5 * std::numbers::pi);
    const double U = pipe ? A * half_ * half_ / (4.0 * mu) : A * half_ * half_ / (2.0 * mu);
    const double Q =
        pipe ? std::numbers::pi * A * std::pow(half_, 4) / (8.0 * mu) : 2.0 * A * std::pow(half_, 3) / (3.0 * mu);
    const double tau = pipe ? 0.5 * A * half_ : A * half_;
    // The measured samples' first Fourier coefficient: s(t) = Re{c e^{i omega t}} + mean.
    auto coefficient = [&](auto pick, bool force = false) {
      cd c = 0.0;
      for (const auto& smp : samples_) c += pick(smp) * std::polar(1.0, -omega_ * (force ? smp.t_force : smp.t));
      return 2.0 / static_cast<double>(samples_.size()) * c;
    };
    std::vector<MetricRow> rows;
    auto compare = [&](const std::string& what, cd measured, cd exact) {
      const double amp = std::abs(measured) / std::abs(exact) - 1.0;
      const double phase = std::arg(measured / exact) * 180.0 / std::numbers::pi;
      rows.push_back({fmt::format("{} amplitude error (alpha = {:.3g})", what, alpha_), std::abs(amp),
                      fmt::format("Womersley {}, |Z| = {:.4g}", pipe ? "pipe" : "channel", std::abs(exact)), tol_,
                      std::abs(amp) <= tol_});
      rows.push_back({fmt::format("{} phase error, deg", what), std::abs(phase), "Womersley phase", phase_tol_,
                      std::abs(phase) <= phase_tol_});
    };
    compare("centre-line velocity", coefficient([](const Sample& s) { return s.centre; }) / U, centre_z_ * forcing);
    compare("flow rate", coefficient([](const Sample& s) { return s.flux; }) / Q,
            womersley::flow_rate(geometry_, alpha_) * forcing);
    // The wall force comes from the last evaluation of the step (its midpoint): its own time.
    compare("wall shear stress", coefficient([](const Sample& s) { return s.wss; }, true) / tau,
            womersley::wall_shear_stress(geometry_, alpha_) * forcing);
    const double e = profile_error_ / profile_ref_;
    rows.push_back(
        {"velocity profile L2 error, worst of 24 phases", e, "Womersley profile", 2.0 * tol_, e <= 2.0 * tol_});
    if (kernel_walls_) {
      const double spread = std::sqrt(wall_spread2_ / static_cast<double>(samples_.size())) / tau;
      rows.push_back({"wall pressure spread (RMS over the first layer / A R/2 or A h)", spread, "uniform wall pressure",
                      noise_tol_, spread <= noise_tol_});
    }
    return rows;
  }

 private:
  struct Sample {
    double t, centre, flux, wss, t_force;  // t_force: the time the wall force belongs to
  };
  womersley::Geometry geometry_{};
  double centre_ = 0.0, half_ = 0, nu_ = 0, rho_ = 0, force_amp_ = 0, force_mean_ = 0, phase_ = 0, period_ = 0;
  double omega_ = 0, alpha_ = 0, length_ = 0, tol_ = 0, phase_tol_ = 0, end_ = 0, dp_ = 0;
  std::vector<bool> taken_;  // per sample time: sampled already
  double profile_error_ = 0.0, profile_ref_ = 0.0, wall_spread2_ = 0.0, noise_tol_ = 1.0;
  bool kernel_walls_ = true;
  cd centre_z_ = 0.0;
  std::vector<double> times_;
  std::vector<Sample> samples_;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_womersley_monitor(const Scene<D>& scene) {
  return std::make_unique<WomersleyMonitor<D>>(scene);
}
template std::unique_ptr<Monitor<2>> make_womersley_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_womersley_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

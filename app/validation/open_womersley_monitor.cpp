// SPDX-License-Identifier: MIT
// Womersley (1955) flow through an open channel or tube: the inlet prescribes the developed
// oscillating profile of the mean speed U(t) = U0 + a sin(omega t + phase) (womersley.hpp), and the
// fluid must carry it unchanged down to the outlet, driven by the pressure gradient Womersley's
// solution gives for that flow rate. With -dp/dx = Re{A e^{i omega t}} the flow rate is
// Re{k_s A F(alpha) e^{i omega t}}, k_s = 2 h^3 / (3 mu) per depth (channel, walls at +-h) or
// pi R^4 / (8 mu) (tube), F the normalised flow-rate amplitude; the prescribed oscillating flow
// rate A_x (-i a e^{i phase}) (A_x the cross-section) then fixes the expected gradient's amplitude
// and phase. Sampled 32 times over the last period: the gradient of a least-squares line p(x)
// through the fluid of the middle half (its mean, cosine and sine parts fitted over the period: the
// amplitude and phase against Womersley's), and the RMS deviation of the fluid velocity in the
// middle third from the inlet's profile at that time (the largest over the samples, over the peak
// speed). A tabulated waveform (its mean and harmonics, each with its own Womersley profile at
// alpha sqrt(n)): the same rows for its fundamental, and the sampled gradient (4 samples per
// harmonic over the period) against the sum of every harmonic's Womersley gradient.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"
#include "app/validation/womersley.hpp"

namespace hemosph::app {
namespace {

template <int D>
class OpenWomersley final : public Monitor<D> {
 public:
  explicit OpenWomersley(const Scene<D>& s) {
    const auto& m = s.solver->model();
    if (!m.open_boundary || m.open_boundary->profile != fluid::InletProfile::womersley || m.open_boundary->axis != 0)
      throw InputError("validation: womersley_open needs open_boundaries along x with the womersley profile");
    if (m.open_boundary->harmonics.empty())
      throw InputError(
          "validation: womersley_open needs an oscillating inflow (open_boundaries.inlet.amplitude or "
          "waveform)");
    if (m.body_force.peak_magnitude() > 0.0 || m.gravity.squaredNorm() > 0.0)
      throw InputError("validation: womersley_open is driven by its inlet alone (no body_force or gravity)");
    ob_ = *m.open_boundary;
    mu_ = s.scales.kinematic_viscosity * m.rho0;
    nu_ = s.scales.kinematic_viscosity;
    background_ = fluid::eos_pressure(m.eos, m.rho0);
    tol_ = s.validation->tolerance;
    phase_tol_ = s.validation->phase_tolerance.value_or(2.0);
    end_ = s.run.end_time;
    if (end_ < 2.0 * ob_.period)
      throw InputError(
          "validation: womersley_open needs at least two periods (time.end >= 2 open_boundaries.inlet.period)");
    // A tabulated waveform's harmonics need more samples than twice the highest one.
    samples_ = ob_.harmonics.size() == 1 ? 32 : 4 * static_cast<int>(ob_.harmonics.size());
    for (int k = 0; k < samples_; ++k) times_.push_back(end_ - ob_.period + (k + 1) * ob_.period / samples_);
  }

  std::vector<double> sample_times() const override { return times_; }

  void sample(double t, Scene<D>& s) override {
    if (t < end_ - ob_.period * (1.0 - 0.5 / samples_)) return;  // the last period, every probe in it
    if (!seen_.empty() && t <= seen_.back()) return;
    const auto& p = s.solver->particles();
    const double L = ob_.outlet - ob_.inlet;
    const double peak = (ob_.mean_speed + ob_.oscillation_peak()) * (ob_.tube ? 2.0 : 1.5);
    double sq = 0.0, sx = 0.0, sp = 0.0, sxx = 0.0, sxp = 0.0;
    std::size_t n = 0, np = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double x = ob_.along(p.position[i]) - ob_.inlet;
      if (x > L / 3.0 && x < 2.0 * L / 3.0) {
        const double e = ob_.along(p.velocity[i] - ob_.inlet_velocity(p.position[i], t)) / peak;
        sq += e * e;
        ++n;
      }
      if (x > L / 4.0 && x < 3.0 * L / 4.0) {
        const double q = p.pressure[i] - background_;
        sx += x, sp += q, sxx += x * x, sxp += x * q;
        ++np;
      }
    }
    const double N = static_cast<double>(np);
    seen_.push_back(t);
    gradient_.push_back((N * sxp - sx * sp) / (N * sxx - sx * sx));
    profile_ = std::max(profile_, std::sqrt(sq / static_cast<double>(std::max<std::size_t>(n, 1))));
  }

  std::vector<MetricRow> results() const override {
    if (seen_.size() < static_cast<std::size_t>(samples_) / 2 || seen_.size() < 2 * ob_.harmonics.size() + 2)
      return {{"pressure gradient over the last period", std::nan(""), "too few samples", tol_, false}};
    // G(t) = c_0 + sum_n c_n cos(n omega t) + s_n sin(n omega t) over the inflow's harmonics, by
    // least squares over the samples (uneven: probes and sample times): the band the inflow drives;
    // the acoustic ringing of the weakly compressible column above it stays out of the fit.
    const Eigen::VectorXd x = fit(gradient_);
    const double omega = 2.0 * std::numbers::pi / ob_.period;
    const std::complex<double> measured(x[1], -x[2]);  // G = Re{measured e^{i omega t}}
    const double h = ob_.half_width;
    const double alpha = h * std::sqrt(omega / nu_);
    const std::complex<double> expected = harmonic_gradient(1);  // dp/dx of the fundamental
    const double e_amp = std::abs(std::abs(measured) / std::abs(expected) - 1.0);
    double dphi = std::arg(measured / expected) * 180.0 / std::numbers::pi;
    const double steady = -ob_.mean_speed * area() / k_s();
    MetricRow mean{"mean pressure gradient over the period (Pa/m)", x[0],
                   fmt::format("steady part {:.4g} Pa/m", steady), 0.0, true};
    mean.informational = true;
    const char* which = ob_.harmonics.size() == 1 ? "" : " (fundamental)";
    std::vector<MetricRow> rows = {
        {fmt::format("pressure gradient amplitude{} / Womersley's - 1 (alpha = {:.3g})", which, alpha), e_amp,
         fmt::format("{:.4g} Pa/m", std::abs(expected)), tol_, e_amp <= tol_},
        {fmt::format("pressure gradient phase{} - Womersley's (deg)", which), std::abs(dphi),
         fmt::format("{:.2f} deg", std::arg(expected) * 180.0 / std::numbers::pi), phase_tol_,
         std::abs(dphi) <= phase_tol_},
        {fmt::format("velocity profile RMS error / peak speed, middle third, worst of {} phases", seen_.size()),
         profile_, "the inlet's Womersley profile", tol_, profile_ <= tol_}};
    if (ob_.harmonics.size() > 1) rows.push_back(waveform_row(x));
    rows.push_back(mean);
    return rows;
  }

 private:
  // The resistance of the steady flow: flow rate over -dp/dx (per depth in a channel).
  // The cross-section (per depth in a channel).
  double area() const {
    const double h = ob_.half_width;
    return ob_.tube ? std::numbers::pi * h * h : 2.0 * h;
  }
  double k_s() const {
    const double h = ob_.half_width;
    return ob_.tube ? std::numbers::pi * h * h * h * h / (8.0 * mu_) : 2.0 * h * h * h / (3.0 * mu_);
  }
  // Womersley's dp/dx amplitude of harmonic n of the inflow (flow rate area x harmonics[n-1] at
  // alpha sqrt(n)): -q_n / (k_s F(alpha sqrt(n))).
  std::complex<double> harmonic_gradient(std::size_t n) const {
    const double h = ob_.half_width, omega = 2.0 * std::numbers::pi / ob_.period;
    const auto g = ob_.tube ? womersley::Geometry::pipe : womersley::Geometry::channel;
    const double alpha = h * std::sqrt(static_cast<double>(n) * omega / nu_);
    return -area() * ob_.harmonics[n - 1] / (k_s() * womersley::flow_rate(g, alpha));
  }
  // The least-squares coefficients (c_0, c_1, s_1, c_2, s_2, ...) of the harmonics of the inflow.
  Eigen::VectorXd fit(const std::vector<double>& y) const {
    const double omega = 2.0 * std::numbers::pi / ob_.period;
    const Eigen::Index H = static_cast<Eigen::Index>(ob_.harmonics.size()), K = static_cast<Eigen::Index>(y.size());
    Eigen::MatrixXd A(K, 2 * H + 1);
    for (Eigen::Index k = 0; k < K; ++k) {
      A(k, 0) = 1.0;
      for (Eigen::Index n = 1; n <= H; ++n) {
        A(k, 2 * n - 1) = std::cos(static_cast<double>(n) * omega * seen_[static_cast<std::size_t>(k)]);
        A(k, 2 * n) = std::sin(static_cast<double>(n) * omega * seen_[static_cast<std::size_t>(k)]);
      }
    }
    return A.colPivHouseholderQr().solve(Eigen::Map<const Eigen::VectorXd>(y.data(), K));
  }
  // A tabulated waveform: the fitted gradient over the period (its harmonics) against the sum of
  // every harmonic's Womersley gradient, RMS over 4 points per harmonic relative to the expected
  // peak-to-peak swing (the period's mean left out: the steady part is the open channel row's).
  MetricRow waveform_row(const Eigen::VectorXd& c) const {
    const double omega = 2.0 * std::numbers::pi / ob_.period;
    const std::size_t H = ob_.harmonics.size(), K = 4 * H;
    std::vector<double> expected(K, 0.0), measured(K, 0.0);
    for (std::size_t k = 0; k < K; ++k) {
      const double t = static_cast<double>(k) * ob_.period / static_cast<double>(K);
      for (std::size_t n = 1; n <= H; ++n) {
        const double a = static_cast<double>(n) * omega * t;
        expected[k] += std::real(harmonic_gradient(n) * std::polar(1.0, a));
        measured[k] +=
            c[static_cast<Eigen::Index>(2 * n - 1)] * std::cos(a) + c[static_cast<Eigen::Index>(2 * n)] * std::sin(a);
      }
    }
    const auto [lo, hi] = std::minmax_element(expected.begin(), expected.end());
    double sq = 0.0;
    for (std::size_t k = 0; k < K; ++k) sq += (measured[k] - expected[k]) * (measured[k] - expected[k]);
    const double rms = std::sqrt(sq / static_cast<double>(K)) / (*hi - *lo);
    return {fmt::format("pressure gradient over the period (its {} harmonics fitted) vs the sum of their Womersley "
                        "gradients: RMS / swing",
                        H),
            rms, fmt::format("swing {:.4g} Pa/m", *hi - *lo), tol_, rms <= tol_};
  }

  fluid::OpenBoundary<D> ob_;
  int samples_ = 32;
  double mu_ = 0, nu_ = 0, background_ = 0, tol_ = 0, phase_tol_ = 0, end_ = 0, profile_ = 0;
  std::vector<double> times_, seen_, gradient_;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_open_womersley_monitor(const Scene<D>& scene) {
  return std::make_unique<OpenWomersley<D>>(scene);
}
template std::unique_ptr<Monitor<2>> make_open_womersley_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_open_womersley_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

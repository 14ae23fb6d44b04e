// SPDX-License-Identifier: MIT
// Poiseuille flow through an open channel or pipe (inlet and outlet buffers along x, no body force):
// the inlet's parabolic profile of mean U must cross the vessel unchanged, driven by the pressure
// gradient down to the outlet's prescribed pressure. With s the distance from the centre line over
// the half-width H/2 (channel, walls at y = y_c +- H/2) or the radius R (tube):
//   channel (plane Poiseuille):  u(s) = 3/2 U (1 - s^2),  dp/dx = -12 mu U / H^2,
//   pipe (Hagen-Poiseuille):     u(s) =   2 U (1 - s^2),  dp/dx =  -8 mu U / R^2.
// At the end of the run: the velocity profile of the fluid in the middle third of the vessel (RMS
// and largest deviation over the peak speed) and the mass balance: the fluid mass now minus
// at the start equals what entered minus what left (the buffers' ledger). Averaged over the probes
// of the last quarter of the run (one frame's pressure and flux carry the noise of single columns
// of particles entering and leaving): the pressure gradient of a least-squares line p(x) through
// the fluid of the middle half, that line's pressure at the outlet plane against the prescribed one
// (relative to the pressure drop over the vessel), and the flow rate sum_i V_i u_i / L over U A
// (A = H in 2D, pi R^2 for the pipe).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

template <int D>
class OpenChannel final : public Monitor<D> {
 public:
  explicit OpenChannel(const Scene<D>& s) {
    const auto& m = s.solver->model();
    const auto* ob = m.open_boundary ? &*m.open_boundary : nullptr;
    const bool channel = ob && !ob->tube && ob->across == 1 && D == 2;
    if (!ob || ob->axis != 0 || ob->profile != fluid::InletProfile::parabolic || !(channel || ob->tube))
      throw InputError(
          "validation: open_channel_poiseuille needs open_boundaries along x with the parabolic profile of a 2D "
          "channel walled on y_min and y_max, or of a tube (vessel.shape: tube)");
    if (m.body_force.peak_magnitude() > 0.0 || m.gravity.squaredNorm() > 0.0)
      throw InputError("validation: open_channel_poiseuille is driven by its inlet alone (no body_force or gravity)");
    if (!m.open_boundary->harmonics.empty())
      throw InputError("validation: open_channel_poiseuille needs a steady inlet (open_boundaries.inlet.amplitude: 0)");
    ob_ = *m.open_boundary;
    mu_ = s.scales.kinematic_viscosity * m.rho0;
    background_ = fluid::eos_pressure(m.eos, m.rho0);
    tol_ = s.validation->tolerance;
    p_tol_ = s.validation->pressure_tolerance.value_or(0.05);
    end_ = s.run.end_time;
    const auto& p = s.solver->particles();
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) mass0_ += p.mass[i];
  }

  void sample(double t, Scene<D>& s) override {
    if (t < 0.75 * end_) return;
    const auto& p = s.solver->particles();
    const double U = ob_.mean_speed, L = ob_.outlet - ob_.inlet, peak = (ob_.tube ? 2.0 : 1.5) * U;
    double sq = 0.0, worst = 0.0, mass = 0.0, flux = 0.0;
    const bool last = t >= end_ * (1.0 - 1e-9);
    std::size_t n = 0;
    // Least squares p = a + b x over the middle half.
    double sx = 0.0, sp = 0.0, sxx = 0.0, sxp = 0.0;
    std::size_t np = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      mass += p.mass[i];
      const double x = ob_.along(p.position[i]) - ob_.inlet;
      if (x > L / 3.0 && x < 2.0 * L / 3.0) {
        const double s_r = ob_.radial(p.position[i]);
        const double e = (ob_.along(p.velocity[i]) - peak * (1.0 - s_r * s_r)) / peak;
        sq += e * e;
        worst = std::max(worst, std::abs(e));
        ++n;
      }
      if (x >= 0.0 && x < L) flux += p.mass[i] / p.density[i] * ob_.along(p.velocity[i]);
      if (x > L / 4.0 && x < 3.0 * L / 4.0) {
        const double q = p.pressure[i] - background_;
        sx += x, sp += q, sxx += x * x, sxp += x * q;
        ++np;
      }
    }
    const double N = static_cast<double>(np);
    const double b = (N * sxp - sx * sp) / (N * sxx - sx * sx), a = (sp - b * sx) / N;
    gradient_ += b;
    outlet_ += a + b * L;
    flow_ += flux / L / (U * area());  // the mean flow rate along the vessel over U A
    ++samples_;
    if (!last) return;
    rms_ = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(n, 1)));
    max_ = worst;
    gradient_ /= samples_, outlet_ /= samples_, flow_ /= samples_;
    const auto& led = s.solver->open_boundary_ledger();
    balance_ = std::abs((mass - mass0_) - (led.mass_in - led.mass_out)) / mass0_;
    entered_ = led.entered;
    left_ = led.left;
    sampled_ = true;
  }

  std::vector<MetricRow> results() const override {
    if (!sampled_) return {{"open channel profile", std::nan(""), "not sampled at the end", tol_, false}};
    const double L = ob_.outlet - ob_.inlet, a = ob_.half_width;
    // -12 mu U / H^2 = -3 mu U / (H/2)^2 (channel); -8 mu U / R^2 (pipe)
    const double exact = -(ob_.tube ? 8.0 : 3.0) * mu_ * ob_.mean_speed / (a * a);
    const double e_grad = std::abs(gradient_ / exact - 1.0);
    const double p_out = ob_.outlet_pressure - background_;
    const double e_out = std::abs(outlet_ - p_out) / std::abs(exact * L);
    std::vector<MetricRow> rows{
        {"RMS velocity error / peak speed, middle third", rms_,
         ob_.tube ? "paraboloid 2 U (1 - (r/R)^2)" : "parabola 3/2 U (1 - s^2)", tol_, rms_ <= tol_},
        {ob_.tube ? "pressure gradient / (-8 mu U / R^2) - 1, middle half, last quarter"
                  : "pressure gradient / (-12 mu U / H^2) - 1, middle half, last quarter",
         e_grad, fmt::format("{:.4g} Pa/m", exact), p_tol_, e_grad <= p_tol_},
        {"outlet pressure (line through the middle half) - prescribed, over the pressure drop", e_out,
         fmt::format("{:g} Pa gauge, drop {:.3g} Pa", p_out, std::abs(exact * L)), p_tol_, e_out <= p_tol_},
        // The ledger and the particles are summed in different orders: round-off of ~1e4 masses.
        {"fluid mass change - (inflow - outflow), over the fluid mass", balance_, "0 (round-off)", 1e-12,
         balance_ <= 1e-12},
    };
    MetricRow w{"largest velocity error / peak speed, middle third", max_, "reported", 0.0, true};
    w.informational = true;
    rows.push_back(w);
    MetricRow q{fmt::format("flow rate sum V u / L over U A, mean of {} probes", samples_), flow_,
                fmt::format("1; {} particles entered, {} left", entered_, left_), 0.0, true};
    q.informational = true;
    rows.push_back(q);
    return rows;
  }

 private:
  // The cross-section: H in 2D, pi R^2 for the tube.
  double area() const { return ob_.tube ? std::numbers::pi * ob_.half_width * ob_.half_width : 2.0 * ob_.half_width; }

  fluid::OpenBoundary<D> ob_;
  double mu_ = 0, background_ = 0, tol_ = 0, p_tol_ = 0, end_ = 0, mass0_ = 0;
  double rms_ = 0, max_ = 0, flow_ = 0, gradient_ = 0, outlet_ = 0, balance_ = 0;
  std::uint64_t entered_ = 0, left_ = 0;
  int samples_ = 0;
  bool sampled_ = false;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_open_channel_monitor(const Scene<D>& scene) {
  return std::make_unique<OpenChannel<D>>(scene);
}

template std::unique_ptr<Monitor<2>> make_open_channel_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_open_channel_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

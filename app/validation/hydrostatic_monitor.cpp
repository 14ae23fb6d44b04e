// SPDX-License-Identifier: MIT
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

// Hydrostatic column, the test of a wall model. Over the second half of the run (after the
// start-up oscillation) it averages
//   - the pressure of the first wall layer under the fluid, central part, against rho0 g (H + dp/2)
//     (the layer sits dp/2 below the wall surface; kernel walls only: repulsive walls carry none),
//   - the wall pressure from forces: the force on the central part of the bottom wall per unit area,
//     against rho0 g H; its relative standard deviation in time is the noise row,
//   - the total force on all walls along g against the fluid's weight (exact in equilibrium),
// and counts the fluid particles that got behind the bottom wall surface (leakage).
template <int D>
class Hydrostatic final : public Monitor<D> {
 public:
  explicit Hydrostatic(const Scene<D>& s) {
    const auto& m = s.solver->model();
    g_ = m.gravity.norm();
    if (g_ == 0.0) throw InputError("validation: hydrostatic needs gravity");
    axis_ = -1;
    for (int a = 0; a < D; ++a)
      if (m.gravity[a] != 0.0) {
        if (axis_ >= 0) throw InputError("validation: hydrostatic needs gravity along one axis");
        axis_ = a;
      }
    down_is_min_ = m.gravity[axis_] < 0.0;
    const std::string bottom = std::string(1, static_cast<char>('x' + axis_)) + (down_is_min_ ? "_min" : "_max");
    for (std::size_t b = 0; b < s.coupling.bodies().size(); ++b)
      if (s.coupling.bodies()[b]->name() == bottom) bottom_ = static_cast<int>(b);
    if (bottom_ < 0) throw InputError("validation: hydrostatic needs a wall named " + bottom);
    kernel_walls_ = fluid::kernel_walls(m.wall_model);
    rho0_ = m.rho0;
    dp_ = m.dp;
    H_ = s.scales.depth;
    margin_ = m.support_radius();
    lo_ = s.solver->domain().lo;
    hi_ = s.solver->domain().hi;
    fluid_weight_ = static_cast<double>(s.layout.fluid_count) * rho0_ * std::pow(dp_, D) * g_;
    tol_ = s.validation->tolerance;
    force_tol_ = s.validation->force_tolerance.value_or(tol_);
    noise_tol_ = s.validation->noise_tolerance.value_or(tol_);
    end_ = s.run.end_time;
  }

  void sample(double t, Scene<D>& s) override {
    const auto& p = s.solver->particles();
    const double surface = down_is_min_ ? lo_[axis_] : hi_[axis_];
    std::size_t leaked = 0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i) && (down_is_min_ ? p.position[i][axis_] < surface : p.position[i][axis_] > surface)) ++leaked;
    max_leaked_ = std::max(max_leaked_, leaked);
    if (t < 0.5 * end_ || t == last_sampled_) return;
    last_sampled_ = t;
    const fluid::Vec<D> down = s.solver->model().gravity / g_;
    double p_sum = 0.0, f_central = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.body[i] != bottom_) continue;
      bool central = true;
      for (int a = 0; a < D; ++a)
        if (a != axis_ && (p.position[i][a] < lo_[a] + margin_ || p.position[i][a] > hi_[a] - margin_)) central = false;
      if (!central) continue;
      f_central += p.mass[i] * p.acceleration[i].dot(down);
      if (std::abs(p.wall_distance[i] - 0.5 * dp_) < 1e-6 * dp_) p_sum += p.pressure[i], ++n;  // first layer
    }
    if (n == 0) return;
    pressure_sum_ += p_sum / static_cast<double>(n);
    // Each first-layer particle stands for dp^(D-1) of wall surface.
    const double pf = f_central / (static_cast<double>(n) * std::pow(dp_, D - 1));
    force_pressure_sum_ += pf;
    force_pressure_sq_ += pf * pf;
    double vertical = 0.0;
    for (const auto& b : s.coupling.bodies()) vertical += b->force().dot(down);
    force_sum_ += vertical;
    ++samples_;
  }

  std::vector<MetricRow> results() const override {
    if (samples_ == 0)
      return {{"bottom wall pressure", std::nan(""), "no samples in the second half of the run", tol_, false}};
    const double ns = static_cast<double>(samples_);
    const double p_hydro = rho0_ * g_ * H_;
    std::vector<MetricRow> rows;
    if (kernel_walls_) {
      const double p_ref = rho0_ * g_ * (H_ + 0.5 * dp_);
      const double e = std::abs(pressure_sum_ / ns / p_ref - 1.0);
      rows.push_back({fmt::format("first-layer wall particle pressure error (mean {:.5g} Pa)", pressure_sum_ / ns), e,
                      fmt::format("rho0 g (H + dp/2) = {:.5g} Pa", p_ref), tol_, e <= tol_});
    }
    const double mean = force_pressure_sum_ / ns;
    const double e_force = std::abs(mean / p_hydro - 1.0);
    rows.push_back({fmt::format("wall pressure from force error (mean {:.5g} Pa)", mean), e_force,
                    fmt::format("rho0 g H = {:.5g} Pa", p_hydro), tol_, e_force <= tol_});
    const double noise = std::sqrt(std::max(0.0, force_pressure_sq_ / ns - mean * mean)) / p_hydro;
    rows.push_back(
        {"wall pressure noise (std in time / rho0 g H)", noise, "0 at rest", noise_tol_, noise <= noise_tol_});
    const double f_err = std::abs(force_sum_ / ns / fluid_weight_ - 1.0);
    rows.push_back({fmt::format("wall force vs fluid weight error (mean {:.5g} N)", force_sum_ / ns), f_err,
                    fmt::format("M g = {:.5g} N", fluid_weight_), force_tol_, f_err <= force_tol_});
    rows.push_back({"fluid particles behind the wall (most at once)", static_cast<double>(max_leaked_), "none", 0.0,
                    max_leaked_ == 0});
    return rows;
  }

 private:
  double g_ = 0, rho0_ = 0, dp_ = 0, H_ = 0, margin_ = 0, fluid_weight_ = 0, tol_ = 0, force_tol_ = 0, noise_tol_ = 0;
  double end_ = 0, last_sampled_ = -1.0;
  int axis_ = -1, bottom_ = -1;
  bool down_is_min_ = true, kernel_walls_ = true;
  fluid::Vec<D> lo_, hi_;
  double pressure_sum_ = 0.0, force_pressure_sum_ = 0.0, force_pressure_sq_ = 0.0, force_sum_ = 0.0;
  std::size_t samples_ = 0, max_leaked_ = 0;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_hydrostatic_monitor(const Scene<D>& scene) {
  return std::make_unique<Hydrostatic<D>>(scene);
}
template std::unique_ptr<Monitor<2>> make_hydrostatic_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_hydrostatic_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

// Hydrostatic column: pressure of the first wall layer under the fluid against rho0 g (H + dp/2)
// (the layer sits dp/2 below the wall surface), and the total vertical wall force against the
// weight of the fluid. Both averaged over the second half of the run (acoustic oscillations).
template <int D>
class Hydrostatic final : public Monitor<D> {
 public:
  explicit Hydrostatic(const Scene<D>& s) {
    const auto& m = s.solver->model();
    g_ = m.gravity.norm();
    if (g_ == 0.0) throw std::runtime_error("validation: hydrostatic needs gravity");
    axis_ = -1;
    for (int a = 0; a < D; ++a)
      if (m.gravity[a] != 0.0) {
        if (axis_ >= 0) throw std::runtime_error("validation: hydrostatic needs gravity along one axis");
        axis_ = a;
      }
    const bool down_is_min = m.gravity[axis_] < 0.0;
    const std::string bottom = std::string(1, static_cast<char>('x' + axis_)) + (down_is_min ? "_min" : "_max");
    for (std::size_t b = 0; b < s.coupling.bodies().size(); ++b)
      if (s.coupling.bodies()[b].name == bottom) bottom_ = static_cast<int>(b);
    if (bottom_ < 0) throw std::runtime_error("validation: hydrostatic needs a wall named " + bottom);
    rho0_ = m.rho0;
    dp_ = m.dp;
    H_ = s.scales.depth;
    margin_ = m.support_radius();
    lo_ = s.solver->domain().lo;
    hi_ = s.solver->domain().hi;
    fluid_weight_ = static_cast<double>(s.fluid_count) * rho0_ * std::pow(dp_, D) * g_;
    tol_ = s.validation->tolerance;
    force_tol_ = s.validation->force_tolerance.value_or(tol_);
    end_ = s.run.end_time;
  }

  void sample(double t, Scene<D>& s) override {
    if (t < 0.5 * end_ || t == last_sampled_) return;
    last_sampled_ = t;
    const auto& p = s.solver->particles();
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.body[i] != bottom_ || std::abs(p.wall_distance[i] - 0.5 * dp_) > 1e-6 * dp_) continue;
      bool central = true;
      for (int a = 0; a < D; ++a)
        if (a != axis_ && (p.position[i][a] < lo_[a] + margin_ || p.position[i][a] > hi_[a] - margin_)) central = false;
      if (!central) continue;
      sum += p.pressure[i];
      ++n;
    }
    if (n == 0) return;
    pressure_sum_ += sum / static_cast<double>(n);
    double vertical = 0.0;
    for (const auto& b : s.coupling.bodies()) vertical += b.force.dot(s.solver->model().gravity) / g_;  // along g
    force_sum_ += vertical;
    ++samples_;
  }

  std::vector<MetricRow> results() const override {
    if (samples_ == 0) return {{"bottom wall pressure", std::nan(""), "no samples in the second half of the run", tol_, false}};
    const double p_ref = rho0_ * g_ * (H_ + 0.5 * dp_);
    const double p_err = std::abs(pressure_sum_ / samples_ / p_ref - 1.0);
    const double f_err = std::abs(force_sum_ / samples_ / fluid_weight_ - 1.0);
    return {{fmt::format("bottom wall pressure rel. error (mean {:.5g} Pa)", pressure_sum_ / samples_), p_err,
             fmt::format("rho0 g (H + dp/2) = {:.5g} Pa", p_ref), tol_, p_err <= tol_},
            {fmt::format("wall force vs fluid weight rel. error (mean {:.5g} N)", force_sum_ / samples_), f_err,
             fmt::format("M g = {:.5g} N", fluid_weight_), force_tol_, f_err <= force_tol_}};
  }

 private:
  double g_ = 0, rho0_ = 0, dp_ = 0, H_ = 0, margin_ = 0, fluid_weight_ = 0, tol_ = 0, force_tol_ = 0, end_ = 0;
  double last_sampled_ = -1.0;
  int axis_ = -1, bottom_ = -1;
  fluid::Vec<D> lo_, hi_;
  double pressure_sum_ = 0.0, force_sum_ = 0.0;
  std::size_t samples_ = 0;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_hydrostatic_monitor(const Scene<D>& scene) {
  return std::make_unique<Hydrostatic<D>>(scene);
}
template std::unique_ptr<Monitor<2>> make_hydrostatic_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_hydrostatic_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

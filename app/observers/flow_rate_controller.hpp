// SPDX-License-Identifier: MIT
// The flow-rate target of a vessel (body_force.target_mean_velocity): integral feedback on the
// driving force's scale, d ln(scale)/dt = (Q* f(t)/mean f - Q) / (Q* tau), tau the viscous time
// R0^2/nu of the vessel, from t = tau on: during the start-up from rest the flow lags the force, and
// integrating that lag would overshoot (by 34 % in the quick stenosis case). The scale itself is
// the solver's (checkpointed with it).
#pragma once
#include <algorithm>
#include <cmath>

#include "app/observers/observer.hpp"

namespace hemosph::app {

template <int D>
class FlowRateController final : public Observer<D> {
 public:
  std::string name() const override { return "flow_rate_controller"; }
  void on_step(Scene<D>& s, const StepInfo& step) override {
    if (s.solver->time() < s.run.target_time_constant) return;
    const auto& p = s.solver->particles();
    const auto& f = s.solver->model().body_force;
    double flux = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) flux += p.mass[i] / p.density[i] * p.velocity[i][0];
    if (auto* x = s.solver->exchange()) flux = x->sum(flux);  // across ranks: the whole vessel's
    const double q = flux / s.layout.vessel->length;
    const double target = *s.run.target_flow_rate * f.shape(s.solver->time())[0] / f.shape_mean_x();
    const double error = std::clamp((target - q) / *s.run.target_flow_rate, -1.0, 1.0);
    s.solver->set_forcing_scale(f.scale * std::exp(step.dt / s.run.target_time_constant * error));
  }
};

}  // namespace hemosph::app

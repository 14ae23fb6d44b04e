// SPDX-License-Identifier: MIT
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

// Fully developed flow in a plane channel (walls at y = y_c +- h) filled with a Darcy-Brinkman
// medium of permeability K, driven by a body force g: the exact profile (Brinkman 1947; the
// project's reference/brinkman_channel_profiles.csv tabulates it)
//   u(y) = (g K / nu) [1 - cosh((y - y_c)/l) / cosh(h/l)],   l = sqrt(K)  (effective viscosity = mu).
// At the end of the run: the largest and the RMS deviation of the fluid particles' velocity from it,
// relative to the Darcy plug speed g K / nu.
template <int D>
class BrinkmanChannel final : public Monitor<D> {
 public:
  explicit BrinkmanChannel(const Scene<D>& s) {
    const auto& m = s.solver->model();
    if (!(m.inverse_permeability > 0.0)) throw std::runtime_error("validation: brinkman_channel needs `porous_medium`");
    if (s.conduit != Conduit::channel || D != 2)
      throw std::runtime_error("validation: brinkman_channel needs a 2D channel (walls on y_min and y_max)");
    const auto& dom = s.solver->domain();
    yc_ = 0.5 * (dom.lo[1] + dom.hi[1]);
    h_ = 0.5 * (dom.hi[1] - dom.lo[1]);
    K_ = 1.0 / m.inverse_permeability;
    g_ = (m.body_force.scale * m.body_force.mean)[0];
    nu_ = s.scales.kinematic_viscosity;
    tol_ = s.validation->tolerance;
    end_ = s.run.end_time;
  }

  void sample(double t, Scene<D>& s) override {
    if (t < end_ * (1.0 - 1e-9)) return;
    const auto& p = s.solver->particles();
    const double l = std::sqrt(K_), plug = g_ * K_ / nu_;
    double worst = 0.0, sq = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double y = p.position[i][1] - yc_;
      const double exact = plug * (1.0 - std::cosh(y / l) / std::cosh(h_ / l));
      const double e = std::abs(p.velocity[i][0] - exact) / plug;
      worst = std::max(worst, e);
      sq += e * e;
      ++n;
    }
    max_ = worst;
    rms_ = std::sqrt(sq / static_cast<double>(n));
    sampled_ = true;
  }

  std::vector<MetricRow> results() const override {
    if (!sampled_) return {{"Brinkman profile", std::nan(""), "not sampled at the end", tol_, false}};
    const std::string da = fmt::format("Da = K/h^2 = {:.3g}", K_ / (h_ * h_));
    return {{"max velocity error / Darcy speed, " + da, max_, "exact Brinkman profile", tol_, max_ <= tol_},
            {"RMS velocity error / Darcy speed", rms_, "exact Brinkman profile", tol_, rms_ <= tol_}};
  }

 private:
  double yc_ = 0, h_ = 0, K_ = 0, g_ = 0, nu_ = 0, tol_ = 0, end_ = 0, max_ = 0, rms_ = 0;
  bool sampled_ = false;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_brinkman_channel_monitor(const Scene<D>& scene) {
  return std::make_unique<BrinkmanChannel<D>>(scene);
}

template std::unique_ptr<Monitor<2>> make_brinkman_channel_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_brinkman_channel_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

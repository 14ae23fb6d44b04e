// SPDX-License-Identifier: MIT
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

// Diffusion of a solute slab in fluid at rest against the exact solution: a slab a <= x <= b of
// concentration C1 in a background C0, periodic along x with period L, gives
//   C(x, t) = C0 + (C1 - C0)/2 sum_n [erf((x - a - nL)/s) - erf((x - b - nL)/s)],  s = 2 sqrt(D t),
// the 1D erfc solution of each edge summed over the periodic images. At the end of the run: the
// largest and the RMS deviation over all fluid particles, relative to C1 - C0, and the change of the
// solute amount sum V_i C_i (conserved by the antisymmetric pair terms: round-off).
template <int D>
class DiffusionErfc final : public Monitor<D> {
 public:
  explicit DiffusionErfc(const Scene<D>& s) {
    if (!s.solute || !s.solute->box) throw InputError("validation: diffusion_erfc needs `solute` with a `region`");
    const auto& dom = s.solver->domain();
    if (!dom.periodic[0]) throw InputError("validation: diffusion_erfc needs a domain periodic along x");
    for (int a = 1; a < D; ++a)
      if (s.solute->lo[a] > dom.lo[a] || s.solute->hi[a] < dom.hi[a])
        throw InputError("validation: diffusion_erfc needs the solute region to span the domain across x (a slab)");
    a_ = s.solute->lo[0];
    b_ = s.solute->hi[0];
    L_ = dom.hi[0] - dom.lo[0];
    c0_ = s.solute->outside;
    c1_ = s.solute->inside;
    d_ = s.solver->model().solute_diffusivity;
    tol_ = s.validation->tolerance;
    end_ = s.run.end_time;
    amount0_ = amount(s);
  }

  void sample(double t, Scene<D>& s) override {
    if (t < end_ * (1.0 - 1e-9)) return;
    const auto& p = s.solver->particles();
    const double sc = 2.0 * std::sqrt(d_ * t);
    double worst = 0.0, sq = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double x = p.position[i][0];
      double c = 0.0;
      for (int k = -3; k <= 3; ++k) c += std::erf((x - a_ - k * L_) / sc) - std::erf((x - b_ - k * L_) / sc);
      c = c0_ + 0.5 * (c1_ - c0_) * c;
      const double e = std::abs(p.solute[i] - c) / (c1_ - c0_);
      worst = std::max(worst, e);
      sq += e * e;
      ++n;
    }
    max_error_ = worst;
    rms_error_ = std::sqrt(sq / static_cast<double>(n));
    amount_change_ = std::abs(amount(s) / amount0_ - 1.0);
    spread_ = std::sqrt(d_ * t);
    sampled_ = true;
  }

  std::vector<MetricRow> results() const override {
    if (!sampled_) return {{"solute profile", std::nan(""), "not sampled at the end", tol_, false}};
    return {{fmt::format("max solute error / (C1 - C0), diffusion length sqrt(D t) = {:.3g} m", spread_), max_error_,
             "exact slab (erf, periodic images)", tol_, max_error_ <= tol_},
            {"RMS solute error / (C1 - C0)", rms_error_, "exact slab", tol_, rms_error_ <= tol_},
            {"solute amount change", amount_change_, "conserved", 1e-10, amount_change_ <= 1e-10}};
  }

 private:
  static double amount(const Scene<D>& s) {
    const auto& p = s.solver->particles();
    double sum = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) sum += p.mass[i] / p.density[i] * p.solute[i];
    return sum;
  }
  double a_ = 0, b_ = 0, L_ = 0, c0_ = 0, c1_ = 0, d_ = 0, tol_ = 0, end_ = 0, amount0_ = 0;
  double max_error_ = 0, rms_error_ = 0, amount_change_ = 0, spread_ = 0;
  bool sampled_ = false;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_diffusion_erfc_monitor(const Scene<D>& scene) {
  return std::make_unique<DiffusionErfc<D>>(scene);
}

template std::unique_ptr<Monitor<2>> make_diffusion_erfc_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_diffusion_erfc_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

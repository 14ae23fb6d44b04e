// SPDX-License-Identifier: MIT
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {
namespace {

// Fully developed flow in a plane channel (walls at y = y_c +- h) filled with a Darcy-Brinkman
// medium of permeability K, driven by a body force g: the exact profile (Brinkman 1947; the
// project's reference/brinkman_channel_profiles.csv tabulates it)
//   u(y) = (g K / nu) [1 - cosh((y - y_c)/l) / cosh(h/l)],   l = sqrt(K)  (effective viscosity = mu),
// whose mean over the channel is (g K / nu) [1 - tanh(h/l) / (h/l)].
// With `porous_medium` (the continuum): at the end of the run, the largest and the RMS deviation of
// the fluid particles' velocity from it, relative to the Darcy plug speed g K / nu.
// With a resolved matrix instead (obstacles: one per cell of a column of equal cells across the
// channel) and validation.permeability, the K of the same matrix measured in a periodic cell: the
// superficial velocity of each cell against the Darcy speed (the core cells, where Brinkman's
// profile is the Darcy plug) and the channel's flow rate against Brinkman's mean; reported: the
// wall cells against Brinkman's mean over them, and the effective viscosity mu_eff / mu for which
// Brinkman's flow rate (l = sqrt(mu_eff K / mu)) matches the measured one.
template <int D>
class BrinkmanChannel final : public Monitor<D> {
 public:
  explicit BrinkmanChannel(const Scene<D>& s) {
    const auto& m = s.solver->model();
    if (s.layout.conduit != Conduit::channel || D != 2)
      throw InputError("validation: brinkman_channel needs a 2D channel (walls on y_min and y_max)");
    if (m.inverse_permeability > 0.0) {
      K_ = 1.0 / m.inverse_permeability;
    } else if (!s.obstacles.bodies.empty() && s.validation->permeability) {
      K_ = *s.validation->permeability;
      cells_ = static_cast<int>(s.obstacles.bodies.size());
    } else {
      throw InputError(
          "validation: brinkman_channel needs `porous_medium`, or obstacles in the channel with "
          "validation.permeability (their K measured in a periodic cell)");
    }
    const auto& dom = s.solver->domain();
    yc_ = 0.5 * (dom.lo[1] + dom.hi[1]);
    h_ = 0.5 * (dom.hi[1] - dom.lo[1]);
    lo_ = dom.lo;
    width_ = dom.hi[0] - dom.lo[0];
    g_ = (m.body_force.scale * m.body_force.mean)[0];
    nu_ = s.scales.kinematic_viscosity;
    tol_ = s.validation->tolerance;
    darcy_tol_ = s.validation->darcy_tolerance.value_or(tol_);
    end_ = s.run.end_time;
  }

  void sample(double t, Scene<D>& s) override {
    if (t < end_ * (1.0 - 1e-9)) return;
    const auto& p = s.solver->particles();
    const double l = std::sqrt(K_), plug = g_ * K_ / nu_;
    if (cells_ > 0) {
      flux_.assign(static_cast<std::size_t>(cells_), 0.0);
      const double cell = 2.0 * h_ / cells_;
      for (std::size_t i = 0; i < p.n_real; ++i) {
        if (!p.is_fluid(i)) continue;
        const int c = std::clamp(static_cast<int>((p.position[i][1] - lo_[1]) / cell), 0, cells_ - 1);
        flux_[static_cast<std::size_t>(c)] += p.mass[i] / p.density[i] * p.velocity[i][0];
      }
      for (auto& f : flux_) f /= width_ * cell * plug;  // superficial velocity / Darcy speed
      sampled_ = true;
      return;
    }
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
    if (cells_ > 0) return matrix_rows(da);
    return {{"max velocity error / Darcy speed, " + da, max_, "exact Brinkman profile", tol_, max_ <= tol_},
            {"RMS velocity error / Darcy speed", rms_, "exact Brinkman profile", tol_, rms_ <= tol_}};
  }

 private:
  // Brinkman's mean velocity over the channel / Darcy speed, with layer width l.
  double brinkman_mean(double l) const { return 1.0 - std::tanh(h_ / l) / (h_ / l); }

  std::vector<MetricRow> matrix_rows(const std::string& da) const {
    std::vector<MetricRow> rows;
    const double l = std::sqrt(K_);
    double core = 0.0, total = 0.0;
    for (int c = 0; c < cells_; ++c) {
      total += flux_[static_cast<std::size_t>(c)] / cells_;
      if (c > 0 && c < cells_ - 1) core += flux_[static_cast<std::size_t>(c)] / (cells_ - 2);
    }
    if (cells_ >= 3) {
      const double e = std::abs(core - 1.0);
      rows.push_back({fmt::format("core cells' superficial velocity / g K / nu - 1 ({} cells)", cells_ - 2), e,
                      "Darcy (Brinkman's plug) at the measured K", darcy_tol_, e <= darcy_tol_});
    }
    const double brinkman = brinkman_mean(l), e = std::abs(total / brinkman - 1.0);
    rows.push_back({"flow rate / Brinkman's (mu_eff = mu) - 1, " + da, e,
                    fmt::format("Brinkman mean {:.4f} of the Darcy speed (measured {:.4f})", brinkman, total), tol_,
                    e <= tol_});
    // Brinkman's mean over a wall cell (0 .. 2h / cells from the wall), exact: with s = distance to
    // the wall, u = 1 - cosh((h - s)/l) / cosh(h/l).
    const double c = 2.0 * h_ / cells_;
    const double wall_exact = 1.0 - l * (std::sinh(h_ / l) - std::sinh((h_ - c) / l)) / (c * std::cosh(h_ / l));
    const double wall = 0.5 * (flux_.front() + flux_.back());
    MetricRow w{"wall cells' superficial velocity / Darcy speed", wall,
                fmt::format("Brinkman (mu_eff = mu): {:.4f}", wall_exact), 0.0, true};
    w.informational = true;
    rows.push_back(w);
    // mu_eff / mu matching the flow rate: bisection on l (the mean falls as l grows).
    double a = 1e-3 * l, b = 1e3 * l;
    if (total < brinkman_mean(a) && total > brinkman_mean(b)) {
      for (int k = 0; k < 200; ++k) {
        const double m = std::sqrt(a * b);
        (brinkman_mean(m) > total ? a : b) = m;
      }
      MetricRow f{"effective viscosity mu_eff / mu fitting the flow rate", (a / l) * (a / l),
                  "reported (Brinkman's effective viscosity)", 0.0, true};
      f.informational = true;
      rows.push_back(f);
    }
    return rows;
  }

  double yc_ = 0, h_ = 0, K_ = 0, g_ = 0, nu_ = 0, tol_ = 0, darcy_tol_ = 0, end_ = 0, max_ = 0, rms_ = 0, width_ = 0;
  fluid::Vec<D> lo_ = fluid::Vec<D>::Zero();
  int cells_ = 0;
  std::vector<double> flux_;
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

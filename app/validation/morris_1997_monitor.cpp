// SPDX-License-Identifier: MIT
// The start-up Poiseuille / Couette validation (Morris et al. 1997): relative L2 velocity error at the
// published times and, after the transient, against the steady profile.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/monitor.hpp"
#include "app/validation/morris_1997.hpp"

namespace hemosph::app {
namespace {

// Start-up Poiseuille / Couette (Morris et al. 1997): flow along x between walls on y_min / y_max.
template <int D>
class StartupChannel final : public Monitor<D> {
 public:
  StartupChannel(const Scene<D>& s, bool couette) : couette_(couette) {
    const auto& solver = *s.solver;
    const auto& d = solver.domain();
    y0_ = d.lo[1];
    L_ = d.hi[1] - d.lo[1];
    nu_ = s.scales.kinematic_viscosity;
    tol_ = s.validation->tolerance;
    transient_tol_ = s.validation->transient_tolerance.value_or(tol_);
    F_ = solver.model().body_force.mean[0];
    rho_ = solver.model().rho0;
    dp_ = solver.model().dp;
    kernel_walls_ = fluid::kernel_walls(solver.model().wall_model);
    noise_tol_ = s.validation->noise_tolerance.value_or(0.01);  // 1 % of the wall shear stress scale
    for (const auto& b : s.coupling.bodies())
      if (const auto* w = dynamic_cast<const coupling::WallBody<D>*>(b.get()))
        if (w->name() == "y_max" || w->velocity()[0] != 0.0) V0_ = std::max(V0_, w->velocity()[0]);
    if (!(nu_ > 0.0)) throw InputError("validation: the Morris start-up flows need a physical viscosity");
    if (couette_ && V0_ == 0.0) throw InputError("validation: Couette needs a moving wall (walls[].velocity along x)");
    if (!couette_ && F_ == 0.0) throw InputError("validation: Poiseuille needs body_force.mean along x");
    end_ = s.run.end_time;
    std::set<double> times;
    if (!s.validation->reference.empty()) {
      for (const auto& row : morris1997::read_reference(s.validation->reference))
        if (row.flow == (couette_ ? "couette" : "poiseuille") && std::isfinite(row.t) && row.t <= end_ + 1e-12)
          times.insert(row.t);
    }
    times_.assign(times.begin(), times.end());
  }

  std::vector<double> sample_times() const override { return times_; }

  void sample(double t, Scene<D>& s) override {
    // Each reference time and the end once: a probe or frame time within the match tolerance of one
    // is the same sample (matching by exact time took both).
    const auto it = std::find_if(times_.begin(), times_.end(), [&](double x) { return std::abs(x - t) < 1e-9 * end_; });
    taken_.resize(times_.size() + 1, false);  // the last entry: the end
    const std::size_t k = static_cast<std::size_t>(it - times_.begin());
    const bool listed = it != times_.end() && !taken_[k];
    const bool at_end = std::abs(t - end_) < 1e-9 * end_ && !taken_.back();
    if (!listed && !at_end) return;
    if (listed) taken_[k] = true;
    if (at_end) taken_.back() = true;
    const auto& p = s.solver->particles();
    std::vector<double> u, ue;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double y = p.position[i][1] - y0_;
      u.push_back(p.velocity[i][0]);
      ue.push_back(exact(y, t));
    }
    const double err = morris1997::relative_l2(u, ue);
    if (listed)
      rows_.push_back({fmt::format("L2 velocity error at t = {:g} s", t), err,
                       fmt::format("Morris 1997 series, t = {:g} s", t), transient_tol_, err <= transient_tol_});
    // The steady row only once the slowest start-up mode, exp(-pi^2 nu t / L^2) (Poiseuille decays
    // faster), has fallen below a tenth of the tolerance; earlier the comparison would be meaningless.
    const double slowest = std::exp(-std::numbers::pi * std::numbers::pi * nu_ * t / (L_ * L_));
    if (at_end && slowest < 0.1 * tol_) {
      std::vector<double> steady;
      for (std::size_t i = 0; i < p.n_real; ++i)
        if (p.is_fluid(i)) steady.push_back(exact(p.position[i][1] - y0_, std::numeric_limits<double>::infinity()));
      const double e = morris1997::relative_l2(u, steady);
      rows_.push_back({fmt::format("L2 velocity error vs steady state (t = {:g} s)", t), e,
                       "Morris 1997 steady profile", tol_, e <= tol_});
      // The wall pressure should be uniform: its spread over the first wall layer, in units of the
      // wall shear stress (rho F L / 2 or mu V0 / L), tells how noisy the wall model is.
      double sum = 0.0, sq = 0.0, n = 0.0;
      for (std::size_t i = 0; i < p.n_real; ++i)
        if (!p.is_fluid(i) && p.wall_distance[i] < 0.5 * dp_ * 1.000001) {
          sum += p.pressure[i];
          sq += p.pressure[i] * p.pressure[i];
          n += 1.0;
        }
      const double tau = couette_ ? rho_ * nu_ * V0_ / L_ : 0.5 * rho_ * F_ * L_;
      const double spread = n > 0 ? std::sqrt(std::max(0.0, sq / n - (sum / n) * (sum / n))) / tau : std::nan("");
      if (kernel_walls_)
        rows_.push_back({"wall pressure spread (RMS / wall shear stress)", spread, "uniform wall pressure", noise_tol_,
                         spread <= noise_tol_});
    }
  }

  std::vector<MetricRow> results() const override { return rows_; }

 private:
  double exact(double y, double t) const {
    return couette_ ? morris1997::couette(y, t, L_, V0_, nu_) : morris1997::poiseuille(y, t, L_, F_, nu_);
  }
  bool couette_;
  double y0_ = 0, L_ = 0, nu_ = 0, F_ = 0, V0_ = 0, tol_ = 0, transient_tol_ = 0, end_ = 0;
  std::vector<bool> taken_;  // per reference time, and the end: sampled already
  double rho_ = 0, dp_ = 0, noise_tol_ = 1.0;
  bool kernel_walls_ = true;
  std::vector<double> times_;
  std::vector<MetricRow> rows_;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_startup_channel_monitor(const Scene<D>& scene, bool couette) {
  return std::make_unique<StartupChannel<D>>(scene, couette);
}
template std::unique_ptr<Monitor<2>> make_startup_channel_monitor<2>(const Scene<2>&, bool);
template std::unique_ptr<Monitor<3>> make_startup_channel_monitor<3>(const Scene<3>&, bool);

}  // namespace hemosph::app

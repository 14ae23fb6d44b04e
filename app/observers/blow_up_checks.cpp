// SPDX-License-Identifier: MIT
#include "app/observers/blow_up_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "app/run_loop.hpp"
#include "fluid/simulation_error.hpp"

namespace hemosph::app {

template <int D>
std::string position_text(const fluid::Vec<D>& x) {
  std::string out;
  for (int a = 0; a < D; ++a) out += fmt::format("{}{:.6g}", a ? ", " : "", x[a]);
  return out;
}

namespace {

template <int D>
class DensityBand final : public Observer<D> {
 public:
  std::string name() const override { return "density_band"; }
  void on_step(Scene<D>& s, const StepInfo&) override {
    const auto& p = s.solver->particles();
    const double rho0 = s.solver->model().rho0, band = s.run.density_band;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (std::abs(p.density[i] / rho0 - 1.0) <= band) continue;
      throw fluid::SimulationError(
          fmt::format(
              "density {:.6g} kg/m^3 of {} particle id {} at ({}) m is outside rho0 (1 +- {:g}) (checks.density_band); "
              "likely cause: sound speed too low for the flow (Mach number too high) or an unstable time step",
              p.density[i], p.is_fluid(i) ? "fluid" : "boundary", p.id[i], position_text(p.position[i]), band),
          s.solver->time(), s.solver->step_count(), p.id[i]);
    }
  }
};

// The coupling ledger (coupling/ledger.hpp): the fluid's force on the bodies and the bodies' on the
// fluid cancel to round-off (~1e-15 of the force magnitudes); 1e-9 can only be a broken pair term.
template <int D>
class LedgerBalance final : public Observer<D> {
 public:
  std::string name() const override { return "ledger"; }
  void on_step(Scene<D>& s, const StepInfo&) override {
    constexpr double kLedgerTolerance = 1e-9;
    const auto& L = s.coupling.ledger();
    if (L.residual() <= kLedgerTolerance) return;
    throw fluid::SimulationError(
        fmt::format(
            "the coupling ledger does not balance: the fluid's force on the bodies ({}) N and the bodies' force on "
            "the fluid ({}) N differ by {:.3g} of their magnitude (above {:g}): a fluid-body pair term is not "
            "equal and opposite",
            position_text(L.on_bodies), position_text(L.on_fluid), L.residual(), kLedgerTolerance),
        s.solver->time(), s.solver->step_count());
  }
};

// Fluid beyond a vessel's wall surface (more than half a spacing past R(x)): it has penetrated the
// wall particles, which the domain check (the box around the vessel) would only see much later.
template <int D>
class VesselWall final : public Observer<D> {
 public:
  std::string name() const override { return "vessel_wall"; }
  void on_step(Scene<D>& s, const StepInfo&) override {
    const auto& p = s.solver->particles();
    const auto& v = *s.layout.vessel;
    const double tol = 0.5 * s.solver->model().dp;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      const double r = D == 2 ? std::abs(p.position[i][1]) : p.position[i].tail(D - 1).norm();
      const double R = v.R(p.position[i][0]);
      if (r <= R + tol) continue;
      throw fluid::SimulationError(
          fmt::format(
              "fluid particle id {} at ({}) m penetrated the vessel wall: {:.4g} m from the axis, where the wall "
              "surface is at {:.4g} m (likely cause: a time step or sound speed too small for the flow)",
              p.id[i], position_text(p.position[i]), r, R),
          s.solver->time(), s.solver->step_count(), p.id[i]);
    }
  }
};

// Geometric growth of the top fluid speed, step after step: the signature of a numerical
// instability (an explicit viscous step beyond its limit grows a checkerboard mode by a fixed factor
// each step). A physical flow changes by a small fraction per step (the force limit bounds a dt).
// Names the fastest particle and, when a time-step factor is above its measured stable value
// (docs/stability.md), that factor.
template <int D>
class GrowthWatch final : public Observer<D> {
 public:
  std::string name() const override { return "growth"; }
  void on_step(Scene<D>& s, const StepInfo&) override {
    const auto& p = s.solver->particles();
    double vmax = 0.0;
    std::size_t imax = 0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i) && p.velocity[i].squaredNorm() > vmax) vmax = p.velocity[i].squaredNorm(), imax = i;
    vmax = std::sqrt(vmax);
    const double own = vmax;  // across ranks: the streak follows the top speed of all of them
    if (auto* x = s.solver->exchange()) x->max(&vmax, 1);
    // From rest a flow grows like t or t^2 (a steady or a ramping force), a ratio ((n+1)/n)^2 per
    // step at step n: growth counts only beyond both that (cubed, for margin) and growth_factor.
    const double n = static_cast<double>(s.solver->step_count());
    const bool counting = n >= 2;
    const double allowed = counting ? std::max(s.run.growth_factor, std::pow(n / (n - 1.0), 3)) : 0.0;
    const bool growing = counting && last_ > 0.0 && vmax > allowed * last_;
    streak_ = growing ? streak_ + 1 : 0;
    last_ = vmax;
    const bool jump = jumped(counting, vmax);
    if (streak_ < s.run.growth_steps && !jump) return;
    if (own < vmax) return;  // another rank holds the fastest particle and reports it
    const auto above = factors_above_stable(s.solver->model());
    const std::string why =
        above.empty() ? "likely cause: a time step beyond the stability limit of the scheme" : above.front();
    throw fluid::SimulationError(
        fmt::format("numerical instability: the fastest fluid particle (id {} at ({}) m, {:.3g} m/s) {}; {}",
                    p.id[imax], position_text(p.position[imax]), vmax,
                    jump ? std::string("is 100x faster than the fastest particle 10 steps ago")
                         : fmt::format("sped up by more than {:g}x in each of the last {} steps (checks.growth_factor)",
                                       s.run.growth_factor, streak_),
                    why),
        s.solver->time(), s.solver->step_count(), p.id[imax]);
  }

 private:
  // A jump by 100x within 10 steps, however irregular (an instability whose growth slows the time
  // step through the artificial-viscosity term of the acoustic limit). From rest even a t^2 start
  // gains only 36x from step 2 to 12.
  bool jumped(bool counting, double vmax) {
    if (!counting) return false;
    window_.push_back(vmax);
    if (window_.size() > 10) window_.pop_front();
    const double low = *std::min_element(window_.begin(), window_.end());
    return window_.size() == 10 && low > 0.0 && vmax > 100.0 * low;
  }
  double last_ = 0.0;
  int streak_ = 0;
  std::deque<double> window_;  // top speeds of the last 10 steps (from step 2)
};

}  // namespace

template <int D>
std::unique_ptr<Observer<D>> make_ledger_check() {
  return std::make_unique<LedgerBalance<D>>();
}
template <int D>
std::unique_ptr<Observer<D>> make_density_band_check() {
  return std::make_unique<DensityBand<D>>();
}
template <int D>
std::unique_ptr<Observer<D>> make_vessel_wall_check() {
  return std::make_unique<VesselWall<D>>();
}
template <int D>
std::unique_ptr<Observer<D>> make_growth_check() {
  return std::make_unique<GrowthWatch<D>>();
}

#define HEMOSPH_CHECKS(D)                                             \
  template std::unique_ptr<Observer<D>> make_ledger_check<D>();       \
  template std::unique_ptr<Observer<D>> make_density_band_check<D>(); \
  template std::unique_ptr<Observer<D>> make_vessel_wall_check<D>();  \
  template std::unique_ptr<Observer<D>> make_growth_check<D>();       \
  template std::string position_text<D>(const fluid::Vec<D>&);
HEMOSPH_CHECKS(2)
HEMOSPH_CHECKS(3)
#undef HEMOSPH_CHECKS

}  // namespace hemosph::app

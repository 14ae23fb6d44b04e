// SPDX-License-Identifier: MIT
// The apparent viscosity of red cells in a straight tube (the Fahraeus-Lindqvist effect) against the
// in-vitro fit of Pries, Neuhaus & Gaehtgens (1992, Am. J. Physiol. 263:H1770; pries_fits.hpp) for
// high shear rates (pseudo-shear U/D >= 50 1/s) at the discharge haematocrit H_D.
//
// How it is measured: the relative apparent viscosity is the suspension's resistance over the
// plasma's in the same tube at the same resolution, eta_rel = (G / U)_cells / (G / U)_plasma, G the
// pressure gradient the driving force stands for (rho0 f, on the fluid and on the cells' volume)
// and U the bulk mean velocity (fluid flux plus the cells' volume times their velocity, over the
// lumen). The plasma's G / U comes from a reference run of the same case without its cells
// (`cell`, `cells` and `validation` removed), run to its steady flow before the first sample: the
// discretisation's own error in the tube's resistance (measured: +7 % flow at 12 spacings across
// the tube) cancels in the ratio, as it does in a viscometer calibrated with plasma. The cells' run
// is averaged over the last 30 % of its time. The discharge haematocrit is H_D = H_T V_cells / U
// (the cells' flux over the bulk flux), H_T the cells' volume over the lumen's.
// Rows: eta_rel against the fit at the measured H_D (relative error within the tolerance); for
// information H_T, H_D, H_T / H_D against the Fahraeus fit of Pries et al. (1990), the plasma run's
// mean velocity against Poiseuille's, the pseudo-shear rate and the cells' volume change.
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/run_loop.hpp"
#include "app/validation/monitor.hpp"
#include "app/validation/pries_fits.hpp"
#include "coupling/cell_markers.hpp"

namespace hemosph::app {
namespace {

// The bulk flux of fluid and cells along x over the lumen: the mean velocity U (m/s).
double bulk_mean_velocity(const Scene<3>& s, double lumen_volume) {
  const auto& p = s.solver->particles();
  double flux = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) flux += p.mass[i] / p.density[i] * p.velocity[i][0];
  if (s.cells)
    for (std::size_t c = 0; c < s.cells->markers->count(); ++c) {
      const auto& cell = s.cells->markers->cell(c);
      flux += cell.measure().volume_ratio * cell.rest().volume() * 1e-18 * s.cells->markers->cell_velocity(c)[0];
    }
  return flux / lumen_volume;
}

// The plasma-only reference run's result (at namespace scope: clang cannot construct a nested
// class with default member initialisers inside std::optional before the outer class is complete).
struct Plasma {
  double u = 0.0, g = 0.0;
  std::string error;
};

class FahraeusLindqvist final : public Monitor<3> {
 public:
  explicit FahraeusLindqvist(const Scene<3>& s) {
    if (!s.layout.vessel || s.layout.vessel->s0 > 0.0 || s.layout.conduit != Conduit::pipe)
      throw InputError("validation: fahraeus_lindqvist needs a straight tube vessel (vessel.shape: tube, no stenosis)");
    if (!s.cells || s.cells->markers->count() == 0)
      throw InputError("validation: fahraeus_lindqvist needs red cells in the tube (cells.haematocrit or cells.at)");
    if (s.solver->model().body_force.periodic())
      throw InputError("validation: fahraeus_lindqvist needs a steady driving force (no body_force.amplitude)");
    radius_ = s.layout.vessel->radius;
    lumen_ = std::numbers::pi * radius_ * radius_ * s.layout.vessel->length;
    end_ = s.run.end_time;
    tol_ = s.validation->tolerance;
    reader_ = s.validation->reader;
    mu_ = s.scales.kinematic_viscosity * s.solver->model().rho0;
    // The plasma reaches its steady flow within a few viscous times R^2 / nu; the flow-rate
    // controller starts after one and settles within a few more.
    const double tau = radius_ * radius_ / s.scales.kinematic_viscosity;
    plasma_end_ = std::min(end_, (s.run.target_flow_rate ? 30.0 : 10.0) * tau);
    re_ = s.scales.velocity * s.scales.length / s.scales.kinematic_viscosity;
  }

  void sample(double t, Scene<3>& s) override {
    if (!plasma_) run_plasma();
    if (t < 0.7 * end_ || t == last_) return;
    last_ = t;
    const auto& cells = *s.cells->markers;
    double volume = 0.0, cell_flux = 0.0;
    for (std::size_t c = 0; c < cells.count(); ++c) {
      const auto m = cells.cell(c).measure();
      const double v = m.volume_ratio * cells.cell(c).rest().volume() * 1e-18;
      volume += v;
      cell_flux += v * cells.cell_velocity(c)[0];
      volume_change_ = std::max(volume_change_, std::abs(m.volume_ratio - 1.0));
    }
    u_ += bulk_mean_velocity(s, lumen_);
    g_ += s.solver->model().rho0 * s.solver->model().body_force.at(t)[0];
    ht_ += volume / lumen_;
    cell_flux_ += cell_flux / lumen_;
    ++n_;
  }

  std::vector<MetricRow> results() const override {
    if (!plasma_ || !plasma_->error.empty())
      return {{"relative apparent viscosity", std::nan(""),
               "the plasma reference run failed: " + (plasma_ ? plasma_->error : std::string("not run")), tol_, false}};
    if (n_ < 2)
      return {{"relative apparent viscosity", std::nan(""), "no samples in the last 30 % of the run", tol_, false}};
    const double u = u_ / n_, g = g_ / n_, ht = ht_ / n_, hd = (cell_flux_ / n_) / u;
    const double eta = (g / u) / (plasma_->g / plasma_->u), d_um = 2e6 * radius_;
    const double pries = pries_1992_relative_viscosity(d_um, hd), err = std::abs(eta / pries - 1.0);
    std::vector<MetricRow> rows;
    rows.push_back(
        {fmt::format("relative apparent viscosity (G/U with cells over G/U of plasma) = {:.4g} at D = {:.3g} "
                     "um, H_D = {:.3f}",
                     eta, d_um, hd),
         err, fmt::format("Pries et al. (1992) in vitro: {:.4g}", pries), tol_, err <= tol_});
    auto info = [&](std::string what, double value, std::string reference) {
      MetricRow row{std::move(what), value, std::move(reference), 0.0, true};
      row.informational = true;
      rows.push_back(row);
    };
    info(fmt::format("excess viscosity eta_rel - 1 = {:.4g}", eta - 1.0), (eta - 1.0) / (pries - 1.0) - 1.0,
         fmt::format("relative to the fit's {:.4g} (the cells' own effect, stricter than eta_rel)", pries - 1.0));
    info("tube haematocrit H_T (cells' volume over the lumen, last 30 %)", ht, "as packed (cells.haematocrit)");
    const double fahraeus = pries_1990_fahraeus_ratio(d_um, hd);
    info(fmt::format("Fahraeus effect H_T/H_D = {:.4g}", ht / hd), ht / hd,
         fmt::format("Pries et al. (1990) fit: {:.4g}", fahraeus));
    const double poiseuille = plasma_->g * radius_ * radius_ / (8.0 * mu_);
    info(fmt::format("plasma reference: U = {:.4g} mm/s at G = {:.4g} Pa/m ({:.3g} ms run)", 1e3 * plasma_->u,
                     plasma_->g, 1e3 * plasma_end_),
         plasma_->u / poiseuille - 1.0, "relative to Poiseuille G R^2 / (8 mu) (the discretisation's, cancels)");
    info(fmt::format("pseudo-shear rate U/D = {:.3g} 1/s", u / (2.0 * radius_)), u / (2.0 * radius_),
         "the fit holds for >= 50 1/s");
    info("largest cell volume change |V/V0 - 1|", volume_change_, "volume conservation");
    info("Reynolds number U L / nu (with fluid.inertia_scale)", re_, "<< 1 (creeping flow)");
    return rows;
  }

 private:
  // The same case without its cells, to its steady flow, in a temporary folder that is removed.
  void run_plasma() {
    plasma_.emplace();
    const auto dir = std::filesystem::temp_directory_path() /
                     fmt::format("hemosph_plasma_reference_{}_{}", ::getpid(), static_cast<const void*>(this));
    try {
      const CaseReader plain = reader_->without(
          {"cell", "cells", "validation"},
          {fmt::format("time.end={:.9g} s", plasma_end_), fmt::format("output.interval={:.9g} s", plasma_end_),
           fmt::format("output.probe_interval={:.9g} s", plasma_end_ / 20.0)});
      std::clog << fmt::format("validation: the plasma reference (this case without its cells) to t = {:.3g} s first\n",
                               plasma_end_);
      auto scene = build_scene<3>(plain);
      std::ostream quiet(nullptr);
      RunOptions o;
      o.out_dir = dir.string();
      o.case_file = reader_->file();
      o.progress = false;
      o.log = &quiet;
      const RunOutcome outcome = run_scene(*scene, o);
      if (!outcome.completed) throw std::runtime_error(outcome.error);
      plasma_->u = bulk_mean_velocity(*scene, lumen_);
      plasma_->g = scene->solver->model().rho0 * scene->solver->model().body_force.at(scene->solver->time())[0];
      std::clog << fmt::format("validation: plasma reference U = {:.4g} m/s at G = {:.4g} Pa/m ({:.1f} s wall)\n",
                               plasma_->u, plasma_->g, outcome.wall_seconds);
    } catch (const std::exception& e) {
      plasma_->error = e.what();
    }
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }

  std::shared_ptr<const CaseReader> reader_;
  std::optional<Plasma> plasma_;
  double radius_ = 0, lumen_ = 0, end_ = 0, tol_ = 0, mu_ = 0, plasma_end_ = 0, re_ = 0, last_ = -1;
  double u_ = 0, g_ = 0, ht_ = 0, cell_flux_ = 0, volume_change_ = 0;
  int n_ = 0;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_fahraeus_lindqvist_monitor(const Scene<D>& scene) {
  if constexpr (D == 3)
    return std::make_unique<FahraeusLindqvist>(scene);
  else
    throw InputError("validation: fahraeus_lindqvist is a 3D case (cells are 3D bodies)");
}

template std::unique_ptr<Monitor<2>> make_fahraeus_lindqvist_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_fahraeus_lindqvist_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app

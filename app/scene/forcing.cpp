// SPDX-License-Identifier: MIT
// `gravity` and `body_force`: the steady, pulsatile or tabulated driving force, the time
// compression of its pulse (docs/time_compression.md), the inlet slab it may act in, and the
// flow-rate target that scales it (a lubrication feed-forward, then the run loop's feedback).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "app/case/vectors.hpp"
#include "app/case/waveform.hpp"
#include "app/scene/draft.hpp"
#include "app/validation/lubrication.hpp"

namespace hemosph::app::scene {
namespace {

template <int D>
void read_body_force(const CaseReader& r, fluid::Model<D>& m, double s_inertia) {
  m.gravity = to_vec<D>(r.vector("gravity")) / s_inertia;
  m.body_force.mean = to_vec<D>(r.vector("body_force.mean")) / s_inertia;
  m.body_force.amplitude = to_vec<D>(r.vector("body_force.amplitude")) / s_inertia;
  m.body_force.period = r.quantity("body_force.period");
  m.body_force.phase = r.quantity("body_force.phase");
  if (auto file = r.optional_text("body_force.waveform")) {
    if (m.body_force.mean.squaredNorm() > 0.0 || m.body_force.amplitude.squaredNorm() > 0.0)
      r.fail("body_force.waveform", "contradicts body_force.mean / amplitude: give either the waveform or them");
    read_waveform(r, (std::filesystem::path(r.directory()) / *file).string(), m.body_force);
    for (double& v : m.body_force.table_value) v /= s_inertia;
    const auto dir =
        r.has("body_force.direction") ? to_vec<D>(r.vector("body_force.direction")) : fluid::Vec<D>::Unit(0);
    if (!(dir.norm() > 0.0)) r.fail("body_force.direction", "must not be the zero vector");
    m.body_force.direction = dir.normalized();
  }
}

// Cells must follow the compressed pulse: their slowest response, the membrane's viscous relaxation
// eta_m / mu_s or the elastic response of the cell in the fluid mu D / mu_s (D = 7.8 um), at most a
// tenth of the compressed period.
template <int D>
void check_cells_follow(const CaseReader& r, const Draft<D>& d, double K) {
  const double mu_s = r.quantity("cell.shear_modulus") * r.quantity("cell.modulus_scale");
  const double t_viscous = r.quantity("cell.membrane_viscosity") / mu_s;
  const double t_elastic = d.nu * d.model.rho0 * 7.8e-6 / mu_s;
  const double t_cell = std::max(t_viscous, t_elastic);
  const double period = d.model.body_force.period;
  if (K > period / (10.0 * t_cell))
    r.fail("body_force.time_compression",
           fmt::format(
               "= {:g} runs the pulse with period {:.3g} s, under 10 times the cells' response time {:.3g} s ({}): "
               "the cells could not follow it; the largest factor is {:.4g}",
               K, period / K, t_cell,
               t_viscous >= t_elastic ? "membrane viscosity / shear modulus"
                                      : "plasma viscosity x cell diameter / shear modulus",
               period / (10.0 * t_cell)));
}

// body_force.time_compression = K: the pulse runs with period T / K, refused where the flow (its
// Womersley number) or the cells could no longer follow it quasi-steadily.
template <int D>
void compress_time(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  fluid::Model<D>& m = d.model;
  const Geometry<D>& geo = d.geometry;
  const double K = r.quantity("body_force.time_compression");
  if (K == 1.0) return;
  if (!m.body_force.periodic())
    r.fail("body_force.time_compression", "needs a pulsatile forcing (body_force.amplitude or a waveform) to compress");
  const double R = geo.vessel ? geo.vessel->radius : 0.5 * geo.gap;
  if (!std::isfinite(R) || !(d.nu > 0.0))
    r.fail("body_force.time_compression",
           "needs a channel or pipe (a vessel, or walls on both sides of one axis) and "
           "a viscosity: its error is that of the Womersley response");
  const double alpha = R * std::sqrt(2.0 * std::numbers::pi / m.body_force.period / d.nu);
  const double bound = r.quantity("body_force.max_compressed_womersley");
  if (alpha * std::sqrt(K) > bound)
    r.fail(
        "body_force.time_compression",
        fmt::format(
            "= {:g} raises the Womersley number from {:.3g} to {:.3g}, above body_force.max_compressed_womersley "
            "= {:g}: the flow would no longer be quasi-steady; {}",
            K, alpha, alpha * std::sqrt(K), bound,
            alpha < bound ? fmt::format("the largest factor allowed is {:.4g}", (bound / alpha) * (bound / alpha))
                          : std::string("this flow is not quasi-steady even uncompressed: no compression is allowed")));
  if (r.has("cells")) check_cells_follow(r, d, K);
  m.body_force.period /= K;
  for (double& t : m.body_force.table_time) t /= K;
  S.run.time_compression = K;
  S.notes.push_back(
      fmt::format("time compression {:g}: the {:g} s pulse runs with period {:.4g} s (Womersley {:.3g} -> {:.3g})", K,
                  S.run.physical_period, m.body_force.period, alpha, alpha * std::sqrt(K)));
}

template <int D>
void read_inlet_slab(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  if (r.choice("body_force.region") != "inlet_slab") return;
  fluid::Model<D>& m = d.model;
  const auto thickness = r.optional_quantity("body_force.slab_thickness");
  if (!thickness) r.fail("body_force.slab_thickness", "is required with body_force.region: inlet_slab");
  m.body_force.slab = true;
  m.body_force.slab_start = r.quantity("body_force.slab_start");
  m.body_force.slab_thickness = *thickness;
  if (d.geometry.domain.periodic[0]) m.body_force.slab_wrap = d.geometry.domain.hi[0] - d.geometry.domain.lo[0];
  if (m.body_force.slab_thickness < m.dp)
    r.fail("body_force.slab_thickness",
           fmt::format("is under one particle spacing ({:g} m): no fluid would be driven", m.dp));
  S.notes.push_back(fmt::format("body force acts only in the slab {:g} m <= x < {:g} m", m.body_force.slab_start,
                                m.body_force.slab_start + m.body_force.slab_thickness));
}

template <int D>
void read_flow_rate_target(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  const auto u = r.optional_quantity("body_force.target_mean_velocity");
  if (!u) return;
  fluid::Model<D>& m = d.model;
  const Geometry<D>& geo = d.geometry;
  if (!geo.vessel)
    r.fail("body_force.target_mean_velocity", "needs a vessel (the flow rate is measured through its lumen)");
  const double shape_mean = m.body_force.shape_mean_x();
  if (!(shape_mean > 0.0))
    r.fail("body_force.target_mean_velocity", "needs a driving force with a positive mean along x to scale");
  if (!(d.nu > 0.0)) r.fail("body_force.target_mean_velocity", "needs a viscosity");
  const auto& v = *geo.vessel;
  const double area0 = D == 2 ? 2.0 * v.radius : std::numbers::pi * v.radius * v.radius;
  const double q = *u * area0;
  const double driven = m.body_force.slab ? m.body_force.slab_thickness : v.length;
  // Feed-forward from the lubrication resistance, then the run loop's integral feedback.
  const double force = q * lubrication::period_resistance(v, d.nu * m.rho0, D == 3) / (m.rho0 * driven);
  m.body_force.scale = force / shape_mean;
  S.run.target_flow_rate = q;
  S.run.target_time_constant = v.radius * v.radius / d.nu;
  S.notes.push_back(
      fmt::format("flow-rate target {:.4g} m^{}/s: driving force scaled by {:.4g} (mean {:.4g} m/s^2, "
                  "lubrication estimate), then adjusted by feedback (time constant {:.3g} s)",
                  q, D, m.body_force.scale, force, S.run.target_time_constant));
}

}  // namespace

template <int D>
void read_forcing(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  read_body_force(r, d.model, S.inertia_scale);
  S.run.physical_period = d.model.body_force.period;
  compress_time(r, d, S);
  read_inlet_slab(r, d, S);
  read_flow_rate_target(r, d, S);
}

template void read_forcing<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void read_forcing<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene

// SPDX-License-Identifier: MIT
// `gravity` and `body_force`: the steady, pulsatile or tabulated driving force, the time
// compression of its pulse (time_compression_section.cpp), the inlet slab it may act in, and the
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
  compress_body_force(r, d, S);  // time_compression_section.cpp
  read_inlet_slab(r, d, S);
  read_flow_rate_target(r, d, S);
}

template void read_forcing<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void read_forcing<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene

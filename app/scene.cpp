// SPDX-License-Identifier: MIT
#include "app/scene.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>

#include "app/case/vectors.hpp"
#include "app/case/waveform.hpp"
#include "app/cells/cells_in_flow.hpp"
#include "app/free_obstacle.hpp"
#include "app/geometry.hpp"
#include "app/validation/lubrication.hpp"
#include "coupling/cell_markers.hpp"
#include "fluid/model.hpp"

namespace hemosph::app {

template <int D>
std::unique_ptr<Scene<D>> build_scene(const CaseReader& r) {
  auto scene = std::make_unique<Scene<D>>();
  Scene<D>& S = *scene;
  fluid::Model<D> m;

  // Run settings.
  S.run.name = r.optional_text("name").value_or(std::filesystem::path(r.file()).stem().string());
  S.run.end_time = r.quantity("time.end");
  S.run.output_interval = r.optional_quantity("output.interval").value_or(S.run.end_time / 20.0);
  S.run.probe_interval = r.optional_quantity("output.probe_interval").value_or(S.run.output_interval / 10.0);
  if (S.run.output_interval > S.run.end_time) r.fail("output.interval", "is longer than time.end");
  if (S.run.probe_interval > S.run.output_interval)
    r.fail("output.probe_interval", "must not be longer than output.interval");
  S.run.snapshots = r.boolean("output.snapshots");
  S.run.checkpoint_steps = r.integer("output.checkpoint_steps");
  S.run.checkpoint_wall_seconds = r.quantity("output.checkpoint_wall_time");
  S.run.max_steps = r.integer("time.max_steps");
  S.run.density_band = r.quantity("checks.density_band");
  S.run.dt_floor = r.quantity("checks.dt_floor");
  S.run.growth_factor = r.quantity("checks.growth_factor");
  S.run.growth_steps = static_cast<int>(r.integer("checks.growth_steps"));

  // Resolution, then the geometry it is built at.
  m.dp = r.quantity("particles.spacing");
  m.h = r.quantity("particles.smoothing_ratio") * m.dp;
  m.kernel = *fluid::kernel_by_name(r.choice("particles.kernel"));
  const double radius = m.support_radius();
  if (radius < 2.0 * m.dp * (1.0 - 1e-9))
    r.fail("particles.smoothing_ratio",
           fmt::format("gives the {} kernel a support radius of {:.3g} dp; it needs at least 2 dp to reach enough "
                       "neighbours (smoothing_ratio >= {:.3g} for this kernel)",
                       fluid::kernel_name(m.kernel), radius / m.dp, 2.0 / fluid::kernel_support(m.kernel)));
  const auto layers_given = r.optional_integer("particles.wall_layers");
  S.wall_layers = layers_given ? static_cast<int>(*layers_given) : static_cast<int>(std::ceil(radius / m.dp - 1e-9));
  if (layers_given && *layers_given * m.dp < radius - 0.5 * m.dp)
    S.notes.push_back(fmt::format("particles.wall_layers = {} covers {:g} m, less than the kernel support {:g} m: "
                                  "fluid next to walls sees a truncated kernel",
                                  *layers_given, *layers_given * m.dp, radius));
  Geometry<D> geo = read_geometry<D>(r, m.dp, radius, S.wall_layers);
  const fluid::Domain<D>& domain = geo.domain;
  S.conduit = geo.conduit;
  S.conduit_gap = geo.gap;
  S.vessel = geo.vessel;
  if (geo.vessel) {
    const long bins = r.optional_integer("output.axial_bins")
                          .value_or(std::max(4L, std::lround(geo.vessel->length / (2.0 * m.dp))));
    S.run.axial_bins = static_cast<int>(bins);
    S.run.reference_pressure = r.optional_quantity("vessel.reference_pressure");
  }
  const double grid_cells = ((domain.hi - domain.lo) / radius).prod();
  if (grid_cells > 2e9) r.fail("particles.spacing", fmt::format("too fine for this domain: {:.3g} neighbour cells", grid_cells));
  if (geo.vessel && geo.vessel->s0 > 0.0)
    S.notes.push_back(fmt::format("stenosis: s0 = {:.4g}, throat radius {:.4g} m of {:.4g} m, length {:.4g} m at x = {:.4g} m",
                                  geo.vessel->s0, geo.vessel->throat_radius(), geo.vessel->radius,
                                  geo.vessel->stenosis_length, geo.vessel->center));

  // Fluid. Inertia scaling (fluid.inertia_scale = s): density x s, driving accelerations / s.
  const double s_inertia = r.quantity("fluid.inertia_scale");
  S.inertia_scale = s_inertia;
  m.rho0 = r.quantity("fluid.density") * s_inertia;
  std::string viscosity = r.optional_text("methods.viscosity").value_or("morris_1997");
  m.viscosity = *fluid::choice_by_name(fluid::kViscosityModels, viscosity);
  // Free bodies: torques need a viscosity that conserves angular momentum (docs/coupling.md).
  for (std::size_t k = 0; k < r.list_size("obstacles"); ++k) {
    const std::string motion = fmt::format("obstacles[{}].motion", k);
    if (r.choice(motion) != "free" || m.viscosity == fluid::ViscosityModel::monaghan_2005 ||
        m.viscosity == fluid::ViscosityModel::artificial)
      continue;
    if (r.has("methods.viscosity"))
      r.fail("methods.viscosity", "is " + viscosity + " but the case has a free body (obstacles[" + std::to_string(k) +
                                      "]): use monaghan_2005, the central form that conserves angular momentum (the "
                                      "Morris form passes a free disc in shear a torque that spins it 56 % too fast, "
                                      "docs/coupling.md)");
    S.notes.push_back("methods.viscosity = monaghan_2005 (central laminar form): the case has free bodies");
    m.viscosity = fluid::ViscosityModel::monaghan_2005;
    viscosity = "monaghan_2005";
  }
  // Cells rotate and tank-tread: the same default, but the Morris form stays allowed (a cell's net
  // torque matters less than a rigid body's; the capillary shape is set by pressure and shear).
  if (r.has("cells") && !r.has("methods.viscosity") && m.viscosity == fluid::ViscosityModel::morris_1997) {
    S.notes.push_back("methods.viscosity = monaghan_2005 (central laminar form, angular momentum conserved): the case has cells");
    m.viscosity = fluid::ViscosityModel::monaghan_2005;
    viscosity = "monaghan_2005";
  } else if (r.has("cells") && m.viscosity == fluid::ViscosityModel::morris_1997) {
    S.notes.push_back("methods.viscosity = morris_1997 with cells: its pair force does not conserve angular momentum, which "
                      "errs in the torques on rotating bodies (docs/coupling.md); monaghan_2005 does not");
  }
  const auto nu_in = r.optional_quantity("fluid.kinematic_viscosity");
  const auto mu_in = r.optional_quantity("fluid.dynamic_viscosity");
  if (nu_in && mu_in)
    r.fail("fluid.dynamic_viscosity", "give either kinematic_viscosity or dynamic_viscosity, not both");
  const double nu = nu_in ? *nu_in / s_inertia : mu_in ? *mu_in / m.rho0 : 0.0;
  if (m.viscosity != fluid::ViscosityModel::artificial) {
    if (!nu_in && !mu_in)
      r.fail("fluid", "methods.viscosity = " + viscosity + " needs fluid.kinematic_viscosity or fluid.dynamic_viscosity");
    if (nu == 0.0)
      r.fail(nu_in ? "fluid.kinematic_viscosity" : "fluid.dynamic_viscosity",
             "is zero but methods.viscosity = " + viscosity + " is a physical viscosity; use artificial for inviscid flow");
  } else if (nu_in || mu_in) {
    S.notes.push_back("methods.viscosity = artificial: the fluid viscosity given is not used by the momentum equation");
  }
  m.artificial_alpha = r.quantity("methods.artificial_alpha");
  if (m.viscosity == fluid::ViscosityModel::artificial && m.artificial_alpha == 0.0)
    r.fail("methods.artificial_alpha", "is zero with methods.viscosity = artificial: the flow would have no viscosity at all");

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
    const auto dir = r.has("body_force.direction") ? to_vec<D>(r.vector("body_force.direction")) : fluid::Vec<D>::Unit(0);
    if (!(dir.norm() > 0.0)) r.fail("body_force.direction", "must not be the zero vector");
    m.body_force.direction = dir.normalized();
  }
  S.run.physical_period = m.body_force.period;
  if (const double K = r.quantity("body_force.time_compression"); K != 1.0) {
    if (!m.body_force.periodic())
      r.fail("body_force.time_compression", "needs a pulsatile forcing (body_force.amplitude or a waveform) to compress");
    const double R = geo.vessel ? geo.vessel->radius : 0.5 * geo.gap;
    if (!std::isfinite(R) || !(nu > 0.0))
      r.fail("body_force.time_compression", "needs a channel or pipe (a vessel, or walls on both sides of one axis) and "
                                            "a viscosity: its error is that of the Womersley response");
    const double alpha = R * std::sqrt(2.0 * std::numbers::pi / m.body_force.period / nu);
    const double bound = r.quantity("body_force.max_compressed_womersley");
    if (alpha * std::sqrt(K) > bound)
      r.fail("body_force.time_compression",
             fmt::format("= {:g} raises the Womersley number from {:.3g} to {:.3g}, above body_force.max_compressed_womersley "
                         "= {:g}: the flow would no longer be quasi-steady; {}",
                         K, alpha, alpha * std::sqrt(K), bound,
                         alpha < bound ? fmt::format("the largest factor allowed is {:.4g}", (bound / alpha) * (bound / alpha))
                                       : std::string("this flow is not quasi-steady even uncompressed: no compression is allowed")));
    // Cells must follow the compressed pulse: their slowest response, the membrane's viscous
    // relaxation eta_m / mu_s or the elastic response of the cell in the fluid mu D / mu_s
    // (D = 7.8 um), at most a tenth of the compressed period.
    if (r.has("cells")) {
      const double mu_s = r.quantity("cell.shear_modulus") * r.quantity("cell.modulus_scale");
      const double t_viscous = r.quantity("cell.membrane_viscosity") / mu_s;
      const double t_elastic = nu * m.rho0 * 7.8e-6 / mu_s;
      const double t_cell = std::max(t_viscous, t_elastic);
      if (K > m.body_force.period / (10.0 * t_cell))
        r.fail("body_force.time_compression",
               fmt::format("= {:g} runs the pulse with period {:.3g} s, under 10 times the cells' response time {:.3g} s ({}): "
                           "the cells could not follow it; the largest factor is {:.4g}",
                           K, m.body_force.period / K, t_cell,
                           t_viscous >= t_elastic ? "membrane viscosity / shear modulus" : "plasma viscosity x cell diameter / shear modulus",
                           m.body_force.period / (10.0 * t_cell)));
    }
    m.body_force.period /= K;
    for (double& t : m.body_force.table_time) t /= K;
    S.run.time_compression = K;
    S.notes.push_back(fmt::format("time compression {:g}: the {:g} s pulse runs with period {:.4g} s (Womersley {:.3g} -> {:.3g})",
                                  K, S.run.physical_period, m.body_force.period, alpha, alpha * std::sqrt(K)));
  }
  if (r.choice("body_force.region") == "inlet_slab") {
    const auto thickness = r.optional_quantity("body_force.slab_thickness");
    if (!thickness) r.fail("body_force.slab_thickness", "is required with body_force.region: inlet_slab");
    m.body_force.slab = true;
    m.body_force.slab_start = r.quantity("body_force.slab_start");
    m.body_force.slab_thickness = *thickness;
    if (geo.domain.periodic[0]) m.body_force.slab_wrap = geo.domain.hi[0] - geo.domain.lo[0];
    if (m.body_force.slab_thickness < m.dp)
      r.fail("body_force.slab_thickness", fmt::format("is under one particle spacing ({:g} m): no fluid would be driven", m.dp));
    S.notes.push_back(fmt::format("body force acts only in the slab {:g} m <= x < {:g} m", m.body_force.slab_start,
                                  m.body_force.slab_start + m.body_force.slab_thickness));
  }

  const fluid::Vec<D> region_lo = geo.region_lo, region_hi = geo.region_hi;

  if (auto u = r.optional_quantity("body_force.target_mean_velocity")) {
    if (!geo.vessel) r.fail("body_force.target_mean_velocity", "needs a vessel (the flow rate is measured through its lumen)");
    const double shape_mean = m.body_force.shape_mean_x();
    if (!(shape_mean > 0.0))
      r.fail("body_force.target_mean_velocity", "needs a driving force with a positive mean along x to scale");
    if (!(nu > 0.0)) r.fail("body_force.target_mean_velocity", "needs a viscosity");
    const auto& v = *geo.vessel;
    const double area0 = D == 2 ? 2.0 * v.radius : std::numbers::pi * v.radius * v.radius;
    const double q = *u * area0;
    const double driven = m.body_force.slab ? m.body_force.slab_thickness : v.length;
    // Feed-forward from the lubrication resistance, then the run loop's integral feedback.
    const double force = q * lubrication::period_resistance(v, nu * m.rho0, D == 3) / (m.rho0 * driven);
    m.body_force.scale = force / shape_mean;
    S.run.target_flow_rate = q;
    S.run.target_time_constant = v.radius * v.radius / nu;
    S.notes.push_back(fmt::format("flow-rate target {:.4g} m^{}/s: driving force scaled by {:.4g} (mean {:.4g} m/s^2, "
                                  "lubrication estimate), then adjusted by feedback (time constant {:.3g} s)",
                                  q, D, m.body_force.scale, force, S.run.target_time_constant));
  }

  // Flow scales (for the automatic sound speed and the dimensionless numbers of `check`).
  FlowScales& sc = S.scales;
  sc.kinematic_viscosity = nu;
  const double gap = geo.gap;
  const double g = m.gravity.norm();
  if (g > 0.0) {
    const fluid::Vec<D> up = -m.gravity / g;
    double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
    for (int c = 0; c < (1 << D); ++c) {
      fluid::Vec<D> corner;
      for (int a = 0; a < D; ++a) corner[a] = (c >> a) & 1 ? region_hi[a] : region_lo[a];
      top = std::max(top, corner.dot(up));
      bottom = std::min(bottom, corner.dot(up));
    }
    sc.depth = top - bottom;
  }
  sc.length = std::isfinite(gap) ? gap : (sc.depth > 0 ? sc.depth : (region_hi - region_lo).minCoeff());
  auto consider = [&](double u, std::string how) {
    if (u > sc.velocity) sc.velocity = u, sc.velocity_source = std::move(how);
  };
  for (const auto& w : geo.walls) consider(w.velocity.norm(), "wall speed of " + w.name);
  consider(to_vec<D>(r.vector("fluid.initial_velocity")).norm(), "initial velocity");
  const double f = m.body_force.peak_magnitude();
  if (f > 0.0) {
    if (const auto u_steady = geo.peak_speed(f, nu)) {
      double u = *u_steady;
      std::string how = geo.vessel && geo.vessel->s0 > 0.0 ? "body force, peak speed at the throat by lubrication"
                        : geo.conduit == Conduit::pipe   ? "body force in a pipe, F R^2/(4 nu)"
                                                         : "body force in a channel, F L^2/(8 nu)";
      if (m.body_force.periodic()) {
        const double omega = 2.0 * std::numbers::pi / m.body_force.period;
        // (The flow-rate controller's scale multiplies the mean as it does the peak.)
        const double steady = m.body_force.tabulated() ? 0.0 : m.body_force.scale * m.body_force.mean.norm();
        const double u_inertial = *geo.peak_speed(steady, nu) + (f - steady) / omega;
        if (u_inertial < u) u = u_inertial, how = "body force, steady part + oscillating part F/omega";
      }
      consider(u, how);
    } else {
      consider(std::sqrt(f * sc.length), "body force over the fluid extent, sqrt(F L)");
    }
  }
  if (s_inertia != 1.0) {
    if (!(nu > 0.0)) r.fail("fluid.inertia_scale", "needs a physical viscosity (inertia scaling is for creeping flow)");
    const double re = sc.velocity * sc.length / nu, bound = r.quantity("fluid.max_scaled_reynolds");
    if (re > bound)
      r.fail("fluid.inertia_scale",
             fmt::format("= {:g} lifts the Reynolds number U L / nu to {:.3g} (physical {:.3g}; U = {:.3g} m/s from the {}, "
                         "L = {:.3g} m), above fluid.max_scaled_reynolds = {:g}: the flow would no longer be creeping; "
                         "the largest factor allowed is {:.4g}",
                         s_inertia, re, re / s_inertia, sc.velocity, sc.velocity_source, sc.length, bound,
                         bound / (re / s_inertia)));
    S.notes.push_back(fmt::format("inertia scaling {:g}: density {:.4g} kg/m^3, driving accelerations / {:g}; Reynolds "
                                  "{:.3g} (physical {:.3g})",
                                  s_inertia, m.rho0, s_inertia, re, re / s_inertia));
  }
  if (auto c = r.optional_quantity("fluid.sound_speed")) {
    m.c0 = *c;
  } else {
    const double scale = std::max(sc.velocity, std::sqrt(2.0 * g * sc.depth));
    if (!(scale > 0.0))
      r.fail("fluid.sound_speed", "cannot be chosen automatically: nothing drives a flow (no body force, gravity, "
                                  "moving wall or initial velocity); give fluid.sound_speed");
    m.c0 = 10.0 * scale;
    std::string how = "10 max(U, sqrt(2 g H)), Eq. 3-19";
    // The pressure a body force builds through a stenosis must not compress the fluid by more than
    // 1 % either: c0^2 >= dp / (0.01 rho0), the pressure term of Morris et al. (1997, sec. 2.2),
    // with dp the range of the lubrication pressure at peak forcing.
    if (geo.vessel && nu > 0.0 && f > 0.0) {
      const double dp_range = lubrication::pressure_range(*geo.vessel, nu * m.rho0, D == 3, m.rho0 * f);
      const double c_pressure = std::sqrt(dp_range / (0.01 * m.rho0));
      if (c_pressure > m.c0) {
        m.c0 = c_pressure;
        how = fmt::format("raised from 10 max(U, sqrt(2 g H)) so that the lubrication pressure range {:.3g} Pa "
                          "changes the density by 1 %", dp_range);
      }
    }
    // Where the explicit viscous limit sets the step anyway, a faster sound costs nothing and lets
    // the pressure settle sooner (one crossing of the domain takes L/c0) with smaller density
    // errors: raise c0 to where the acoustic limit meets the viscous one.
    if (m.viscosity != fluid::ViscosityModel::artificial && nu > 0.0 && !r.boolean("methods.implicit_viscosity")) {
      // (The central form's viscous step is 2(D+2) times shorter: fluid/time_step.hpp.)
      const double stiffness = m.viscosity == fluid::ViscosityModel::monaghan_2005 ? 2.0 * (D + 2) : 1.0;
      const double c_free = r.quantity("time.cfl_acoustic") * nu * stiffness / (r.quantity("time.cfl_viscous") * m.h);
      if (c_free > m.c0) {
        m.c0 = c_free;
        how = "raised from 10 max(U, sqrt(2 g H)) to where the acoustic step equals the viscous one";
      }
    }
    S.notes.push_back(fmt::format("fluid.sound_speed = {:.4g} m/s (automatic: {})", m.c0, how));
  }
  const double gamma = r.quantity("fluid.gamma");
  const double background = r.quantity("fluid.background_pressure");
  if (r.choice("fluid.eos") == "tait") m.eos = fluid::eos::Tait{m.rho0, m.c0, gamma, background};
  else m.eos = fluid::eos::Linear{m.rho0, m.c0, background};

  // Methods and time-step control.
  m.density = *fluid::choice_by_name(fluid::kDensityModels, r.choice("methods.density"));
  m.diffusion = *fluid::choice_by_name(fluid::kDensityDiffusions, r.choice("methods.density_diffusion"));
  m.delta = r.quantity("methods.delta");
  m.xsph_epsilon = r.quantity("methods.xsph");
  m.integrator = *fluid::choice_by_name(fluid::kIntegrators, r.choice("methods.integrator"));
  m.verlet_reset_steps = static_cast<int>(r.integer("methods.verlet_reset_steps"));
  m.noslip_beta_max = r.quantity("methods.noslip_beta_max");
  m.viscosity_eta2 = r.quantity("methods.viscosity_eta2");
  m.clamp_boundary_density = r.boolean("methods.boundary_density_floor");
  m.implicit_viscosity = r.boolean("methods.implicit_viscosity");
  m.implicit_tolerance = r.quantity("methods.implicit_tolerance");
  m.implicit_max_iterations = static_cast<int>(r.integer("methods.implicit_max_iterations"));
  if (m.implicit_viscosity && m.viscosity == fluid::ViscosityModel::artificial)
    r.fail("methods.implicit_viscosity", "needs a laminar viscosity (methods.viscosity: morris_1997 or laminar_sps), not artificial");
  if (m.implicit_viscosity && m.integrator != fluid::IntegratorKind::symplectic)
    r.fail("methods.implicit_viscosity", "needs methods.integrator: symplectic (the Verlet scheme lags its viscous term)");
  m.wall_model = *fluid::choice_by_name(fluid::kWallModels, r.choice("methods.wall_model"));
  m.shifting = r.choice("methods.shifting") == "lind_2012";
  m.shifting_A = r.quantity("methods.shifting_coefficient");
  m.shifting_free_surface = r.boolean("methods.shifting_free_surface");
  m.concentration = geo.vessel.has_value();  // the vessel probes report voids
  if (r.has("porous_medium")) {
    m.inverse_permeability = 1.0 / r.quantity("porous_medium.permeability");
    if (r.has("porous_medium.region")) {
      m.porous_lo = to_vec<D>(r.vector("porous_medium.region.min"));
      m.porous_hi = to_vec<D>(r.vector("porous_medium.region.max"));
    }
  }
  m.solute = r.has("solute");
  m.solute_diffusivity = m.solute ? r.quantity("solute.diffusivity") : 0.0;
  m.lj_strength = r.optional_quantity("methods.lj_strength").value_or(m.c0 * m.c0 / 40.0);
  m.repulsive_coefficient = r.quantity("methods.repulsive_coefficient");
  m.lj_p1 = r.quantity("methods.lj_p1");
  m.lj_p2 = r.quantity("methods.lj_p2");
  if (m.lj_p2 >= m.lj_p1) r.fail("methods.lj_p2", "must be below methods.lj_p1 (the repulsive exponent)");
  m.lj_range = r.optional_quantity("methods.lj_range").value_or(m.dp);
  if (m.lj_range > m.support_radius())
    r.fail("methods.lj_range", fmt::format("({:g} m) exceeds the kernel support {:g} m: pairs beyond it are never "
                                           "visited, so the force would be cut off there",
                                           m.lj_range, m.support_radius()));
  m.cfl_acoustic = r.quantity("time.cfl_acoustic");
  m.cfl_force = r.quantity("time.cfl_force");
  m.cfl_viscous = r.quantity("time.cfl_viscous");
  if (auto cap = r.optional_quantity("time.max_step")) m.max_step = *cap;

  // Free obstacles (Bullet rigid bodies): their keys, and the ledger's fluid side.
  std::vector<char> free_obstacle(r.list_size("obstacles"), 0);
  for (std::size_t k = 0; k < free_obstacle.size(); ++k) {
    const std::string base = fmt::format("obstacles[{}]", k);
    free_obstacle[k] = r.choice(base + ".motion") == "free";
    if (!free_obstacle[k]) {
      for (const char* key : {".density", ".velocity", ".acceleration"})
        if (r.has(base + key)) r.fail(base + key, "applies to a free body only (give motion: free)");
      continue;
    }
    if (!r.has(base + ".density")) r.fail(base + ".motion", "a free body needs its density (obstacles[].density)");
    const double ratio = r.quantity(base + ".density") / m.rho0;
    if (ratio < 0.1)
      r.fail(base + ".density",
             fmt::format("is {:.3g} of the fluid's density: below 0.1 the explicit fluid-body coupling is unstable (added "
                         "mass: the body's response to the fluid's force outruns the fluid's, docs/coupling.md)",
                         ratio));
    if (m.implicit_viscosity)
      r.fail(base + ".motion", "free bodies need explicit viscosity (methods.implicit_viscosity: false): the coupling "
                               "ledger and the body's force are taken from the explicit pair terms");
    if (r.choice("body_force.region") != "all")
      r.fail(base + ".motion", "free bodies take the driving force on their volume, defined for body_force.region: all only");
    m.track_boundary_force = true;
  }

  // Red blood cells (3D): placed before the fluid, whose lattice points they displace.
  std::optional<CellsInFlow> cells;
  if (r.has("cells")) {
    if constexpr (D == 2) {
      r.fail("cells", "red blood cells are 3D bodies (Bullet soft bodies): give dimension: 3");
    } else {
      if (m.implicit_viscosity)
        r.fail("cells", "cells need explicit viscosity (methods.implicit_viscosity: false): the coupling ledger and the "
                        "membrane loads are taken from the explicit pair terms");
      if (r.choice("body_force.region") != "all")
        r.fail("cells", "cells take the driving force on their volume, defined for body_force.region: all only");
      cells.emplace(read_cells(r, geo, m.dp, s_inertia));
      if (cells->cytoplasm) {
        if (m.viscosity == fluid::ViscosityModel::artificial || m.viscosity == fluid::ViscosityModel::laminar_sps)
          r.fail("cell.interior", "cytoplasm needs a laminar viscosity (methods.viscosity: monaghan_2005 or morris_1997): "
                                  "the cytoplasm's viscosity enters through it");
        if (m.wall_model == fluid::WallModel::adami_2012)
          r.fail("cell.interior", "cytoplasm works with dynamic or repulsive walls: the Adami wall state would average the "
                                  "plasma and the cytoplasm on the membrane's markers (methods.wall_model)");
        m.compartments = true;
      }
      for (auto& note : cells->notes) S.notes.push_back(note);
      S.cell_modulus_scale = r.quantity("cell.modulus_scale");
      S.cell_shear_modulus = r.quantity("cell.shear_modulus") * S.cell_modulus_scale;
      m.track_boundary_force = true;
      auto inner = geo.holds_fluid;
      const CellsInFlow* c = &*cells;
      geo.holds_fluid = [inner, c](const fluid::Vec<D>& x) { return inner(x) && !c->displaces(x); };
      std::erase_if(geo.fluid_points, [c](const auto& fp) { return c->displaces(fp.position); });
    }
  }

  // Particles: fluid lattice lo + (k + 1/2) dp inside the region, hydrostatic density if asked.
  S.solver = std::make_unique<fluid::Solver<D>>(m, domain);
  fluid::ParticleSet<D>& p = S.solver->particles();
  const double volume = std::pow(m.dp, D);
  const double mu = nu * m.rho0;
  const bool hydrostatic = r.boolean("fluid.hydrostatic_start") && g > 0.0;
  double surface = 0.0;
  fluid::Vec<D> up = fluid::Vec<D>::Zero();
  if (hydrostatic) {
    up = -m.gravity / g;
    surface = -std::numeric_limits<double>::infinity();
    for (int c = 0; c < (1 << D); ++c) {
      fluid::Vec<D> corner;
      for (int a = 0; a < D; ++a) corner[a] = (c >> a) & 1 ? region_hi[a] : region_lo[a];
      surface = std::max(surface, corner.dot(up));
    }
  }
  auto start_density = [&](const fluid::Vec<D>& x, bool wall) {
    if (!hydrostatic) return m.rho0;
    const double p_h = m.rho0 * g * (surface - x.dot(up)) + background;
    const double rho = fluid::eos_density(m.eos, p_h);
    return wall && m.clamp_boundary_density ? std::max(rho, m.rho0) : rho;
  };
  const fluid::Vec<D> v_uniform = to_vec<D>(r.vector("fluid.initial_velocity"));
  const double shear = r.quantity("fluid.initial_shear_rate");
  const double y_mid = 0.5 * (region_lo[1] + region_hi[1]);
  auto initial_velocity = [&](const fluid::Vec<D>& x) {
    fluid::Vec<D> v = v_uniform;
    v[0] += shear * (x[1] - y_mid);
    return v;
  };
  if (!geo.fluid_points.empty()) {
    for (const auto& fp : geo.fluid_points) {
      const std::size_t i = p.add(fluid::Kind::fluid, fp.position, m.rho0 * fp.volume, start_density(fp.position, false), mu);
      p.velocity[i] = initial_velocity(fp.position);
    }
  } else {
    std::array<long, D> k0{}, k1{};
    for (int a = 0; a < D; ++a) {
      const auto A = static_cast<std::size_t>(a);
      k0[A] = static_cast<long>(std::ceil((region_lo[a] - geo.lattice_origin[a]) / m.dp - 0.5 - 1e-9));
      k1[A] = static_cast<long>(std::floor((region_hi[a] - geo.lattice_origin[a]) / m.dp - 0.5 + 1e-9));
      if (k1[A] < k0[A]) r.fail("fluid.region", fmt::format("holds no lattice point along {} at spacing {:g} m", axis_name(a), m.dp));
    }
    std::array<long, D> k = k0;
    for (bool more = true; more;) {
      fluid::Vec<D> x;
      for (int a = 0; a < D; ++a) x[a] = geo.lattice_origin[a] + (static_cast<double>(k[static_cast<std::size_t>(a)]) + 0.5) * m.dp;
      if (geo.holds_fluid(x)) {
        const std::size_t i = p.add(fluid::Kind::fluid, x, m.rho0 * volume, start_density(x, false), mu);
        p.velocity[i] = initial_velocity(x);
      }
      more = false;
      for (int a = 0; a < D; ++a) {
        if (++k[static_cast<std::size_t>(a)] <= k1[static_cast<std::size_t>(a)]) {
          more = true;
          break;
        }
        k[static_cast<std::size_t>(a)] = k0[static_cast<std::size_t>(a)];
      }
    }
  }
  if (p.n_real == 0) r.fail("particles.spacing", "no fluid particle fits in the fluid region at this spacing");
  S.fluid_count = p.n_real;
  if constexpr (D == 3) {
    if (cells && cells->cytoplasm)
      S.notes.push_back(fmt::format("cells: {} cytoplasm particles ({:g} Pa*s, viscosity ratio {:.3g}) inside the membranes",
                                    cells->tag_cytoplasm(p), cells->cytoplasm_viscosity, cells->cytoplasm_viscosity / mu));
  }
  if (m.solute) {
    const bool box = r.has("solute.region");
    const auto needle = read_needle<D>(r, "solute");
    const fluid::Vec<D> lo = box ? to_vec<D>(r.vector("solute.region.min")) : fluid::Vec<D>::Zero();
    const fluid::Vec<D> hi = box ? to_vec<D>(r.vector("solute.region.max")) : fluid::Vec<D>::Zero();
    if (box)
      for (int a = 0; a < D; ++a)
        if (!(hi[a] > lo[a])) r.fail("solute.region.max", fmt::format("must exceed solute.region.min along {}", axis_name(a)));
    const double inside = r.quantity("solute.initial"), outside = r.quantity("solute.background");
    std::vector<char> drug(p.n_real, 0);
    std::size_t drugs = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      bool in = true;
      for (int a = 0; a < D && box; ++a) in = in && p.position[i][a] >= lo[a] && p.position[i][a] <= hi[a];
      if (needle) in = needle->contains(p.position[i]);
      p.solute[i] = in ? inside : outside;
      if (needle && in) drug[p.id[i]] = 1, ++drugs;
    }
    if (needle && drugs == 0)
      r.fail("solute.needle", "holds no fluid particle at this spacing (is the needle inside the domain?)");
    typename Scene<D>::SoluteStart st;
    st.box = box;
    st.lo.assign(lo.data(), lo.data() + D);
    st.hi.assign(hi.data(), hi.data() + D);
    st.inside = inside;
    st.outside = outside;
    st.drug = std::move(drug);
    st.drug_count = drugs;
    st.depth_plane = r.optional_quantity("solute.depth_plane");
    st.dose = r.optional_quantity("solute.dose");
    st.effective = r.optional_quantity("solute.effective_concentration");
    if (st.depth_plane && !needle)
      r.fail("solute.depth_plane", "counts drug particles, which start in solute.needle: give the needle");
    if (st.depth_plane && needle && *st.depth_plane >= needle->tip[D - 1])
      r.fail("solute.depth_plane", "must lie below the needle's tip");
    S.solute = st;
    if (needle)
      S.notes.push_back(fmt::format("needle: {} drug particles at {:g} mol/m^3", drugs, inside));
  }

  S.solid_volume = geo.solid_volume;
  if (r.list_size("obstacles") > 0) S.obstacle_radius = r.quantity("obstacles[0].radius");
  if (r.has("porous_matrix")) {
    S.grain_radius = matrix_grain_radius(r);
    S.target_permeability = r.optional_quantity("porous_matrix.target_permeability");
    if (S.target_permeability)
      S.notes.push_back(fmt::format("porous matrix calibrated to K = {:.4g} m^2: grain radius {:.4g} m (K/d^2 = {:.4g})",
                                    *S.target_permeability, S.grain_radius,
                                    *S.target_permeability / (4.0 * S.grain_radius * S.grain_radius)));
  }
  if (geo.matrix_grains > 0)
    S.notes.push_back(fmt::format("porous matrix: {} grains, solid fraction {:.4f} of the domain", geo.matrix_grains,
                                  geo.solid_volume / [&] {
                                    double v = 1.0;
                                    for (int a = 0; a < D; ++a) v *= geo.domain.hi[a] - geo.domain.lo[a];
                                    return v;
                                  }()));
  for (auto& w : geo.walls) {
    const std::size_t first = p.n_real;
    const int index = static_cast<int>(&w - geo.walls.data());
    const auto obstacle = static_cast<std::size_t>(
        std::find(geo.obstacle_walls.begin(), geo.obstacle_walls.end(), index) - geo.obstacle_walls.begin());
    const int body = obstacle < free_obstacle.size() && free_obstacle[obstacle]
                         ? add_free_obstacle<D>(r, S, w, obstacle, m, mu, volume)
                         : S.coupling.add_wall(w, p, m.rho0, mu, volume);
    if (std::find(geo.obstacle_walls.begin(), geo.obstacle_walls.end(), index) != geo.obstacle_walls.end())
      S.obstacle_bodies.push_back(body);
    for (std::size_t i = first; i < p.n_real; ++i) p.density[i] = start_density(p.position[i], true);
  }
  if constexpr (D == 3) {
    if (cells) {
      const fluid::Solver<D>* solver = S.solver.get();
      const double rho0 = m.rho0;
      // The pressure gradient the driving body force stands for, on each cell's volume.
      // (A cytoplasm-filled cell's particles feel the body force themselves.)
      std::function<fluid::Vec<3>(double)> drive;
      if (!cells->cytoplasm)
        drive = [solver, rho0](double t) -> fluid::Vec<3> { return rho0 * solver->model().body_force.at(t); };
      auto body = std::make_unique<coupling::CellMarkers>("cells", std::move(cells->population), cells->time_step_safety, drive);
      const auto seeds = body->seeds();
      for (std::size_t c = 0; c < body->count(); ++c) S.cell_start_x.push_back(body->cell(c).measure().centroid.x() * 1e-6);
      S.cells_body = S.coupling.add_body(std::move(body), seeds, p, m.rho0, mu, volume);
    }
  }
  S.boundary_count = p.n_real - S.fluid_count;

  // Validation.
  if (r.has("validation")) {
    ValidationSpec v;
    v.type = r.choice("validation.type");
    if (auto ref = r.optional_text("validation.reference")) {
      v.reference = (std::filesystem::path(r.directory()) / *ref).lexically_normal().string();
      if (!file_exists(v.reference)) r.fail("validation.reference", "file not found: " + v.reference);
    }
    v.tolerance = r.quantity("validation.tolerance");
    v.transient_tolerance = r.optional_quantity("validation.transient_tolerance");
    v.force_tolerance = r.optional_quantity("validation.force_tolerance");
    v.permeability = r.optional_quantity("validation.permeability");
    v.darcy_tolerance = r.optional_quantity("validation.darcy_tolerance");
    v.noise_tolerance = r.optional_quantity("validation.noise_tolerance");
    if (auto regime = r.optional_text("validation.regime")) v.regime = *regime;
    if (auto ph = r.optional_quantity("validation.phase_tolerance")) v.phase_tolerance = *ph * 180.0 / std::numbers::pi;
    S.validation = v;
  }
  return scene;
}

template std::unique_ptr<Scene<2>> build_scene<2>(const CaseReader&);
template std::unique_ptr<Scene<3>> build_scene<3>(const CaseReader&);

}  // namespace hemosph::app

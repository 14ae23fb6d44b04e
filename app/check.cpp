// SPDX-License-Identifier: MIT
#include "app/check.hpp"
#include "app/ranks/split_scene.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "app/run_loop.hpp"
#include "app/scene.hpp"
#include "app/validation/time_compression.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/coupled_step.hpp"
#include "fluid/decomposition/slab_decomposition.hpp"
#include "fluid/time_step.hpp"

namespace hemosph::app {
namespace {

std::string human_bytes(double b) {
  return b > 1e9   ? fmt::format("{:.2f} GB", b / 1e9)
         : b > 1e6 ? fmt::format("{:.1f} MB", b / 1e6)
                   : fmt::format("{:.0f} kB", b / 1e3);
}

std::string human_time(double s) {
  if (s < 120) return fmt::format("{:.1f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  if (s < 172800) return fmt::format("{:.1f} h", s / 3600);
  return fmt::format("{:.1f} days", s / 86400);
}

// The report of `hemosph check`, section by section.
template <int D>
class CheckReport {
 public:
  CheckReport(const CaseReader& r, Scene<D>& S, std::ostream& o, const std::vector<int>& ranks)
      : r_(r), S_(S), o_(o), m_(S.solver->model()), ranks_(ranks) {}

  int write() {
    for (const auto& w : factors_above_stable(m_)) warn(w);
    o_ << fmt::format("case {} ({}), {}D\n", S_.run.name, r_.file(), D);
    for (const auto& note : S_.notes) o_ << "  note: " << note << "\n";
    o_ << fmt::format("particles: {} fluid + {} boundary = {} ({} wall layers)\n", S_.layout.fluid_count,
                      S_.layout.boundary_count, particles(), S_.layout.wall_layers);
    const double per_step = calibrate();
    const double dt = limits();
    const double wall = cost(dt, per_step);
    if (!ranks_.empty()) decomposition(wall);
    compression();
    numbers();
    o_ << (warnings_ ? fmt::format("{} warning(s)\n", warnings_) : std::string("case is valid\n"));
    return warnings_;
  }

 private:
  void warn(const std::string& w) {
    o_ << "  warning: " << w << "\n";
    ++warnings_;
  }
  std::size_t particles() const { return S_.layout.fluid_count + S_.layout.boundary_count; }

  // Initialise and take a few coupled steps of the case itself (the bodies' share, Bullet rigid
  // bodies and cell membranes, is in the time); prints cells, memory and kernel. Returns s/step.
  double calibrate() {
    auto& solver = *S_.solver;
    const std::size_t n = particles();
    S_.coupling.publish(solver.particles());
    solver.initialize();
    const double neighbours = static_cast<double>(solver.current_rates().pairs) / static_cast<double>(n);
    const auto initial = solver.limits();
    calib_steps_ = n > 1000000 ? 1 : n > 100000 ? 3 : 10;
    const auto t1 = std::chrono::steady_clock::now();
    const fluid::StageSeconds s0 = solver.stage_seconds();
    const double membranes0 = membrane_seconds();
    const std::uint64_t pressure0 = solver.total_pressure_iterations(), viscous0 = solver.total_iterations();
    S_.coupling.collect(solver.particles());
    for (int k = 0; k < calib_steps_; ++k) coupling::coupled_step(solver, S_.coupling, initial.min());
    const double per_step = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() / calib_steps_;
    pressure_iterations_ = static_cast<double>(solver.total_pressure_iterations() - pressure0) / calib_steps_;
    viscous_iterations_ = static_cast<double>(solver.total_iterations() - viscous0) / calib_steps_;
    // The moving bodies' share of a step (Bullet: cells, free rigid bodies): what the fluid's stages
    // did not take. Across ranks every rank steps them whole (they are replicated).
    if (S_.coupling.has_dynamic_bodies()) {
      const fluid::StageSeconds s1 = solver.stage_seconds();
      const double fluid = (s1.neighbours - s0.neighbours) + (s1.rates - s0.rates) + (s1.integrate - s0.integrate) +
                           (s1.implicit - s0.implicit) + (s1.pressure - s0.pressure);
      bodies_share_ = std::clamp(1.0 - fluid / (per_step * calib_steps_), 0.0, 1.0);
      membranes_share_ = std::clamp((membrane_seconds() - membranes0) / (per_step * calib_steps_), 0.0, bodies_share_);
      bodies_share_ -= membranes_share_;
    }
    if constexpr (D == 3) {
      if (S_.cells) {
        const auto& cells = *S_.cells->markers;
        if (cells.immersed())
          o_ << fmt::format(
              "cells: {} of {} vertices, immersed boundary (inertia-free nodes, implicit node drag); largest node "
              "stiffness {:.3g} N/m; step limit {:.3g} s\n",
              cells.count(), cells.cell(0).nodes(), cells.node_stiffness(), cells.immersed_limit());
        else
          o_ << fmt::format(
              "cells: {} of {} vertices; membrane stable step {:.3g} s, {} Bullet sub-steps per fluid step\n",
              cells.count(), cells.cell(0).nodes(), cells.cells().stable_time_step() * 1e-6, cells.last_substeps());
      }
    }
    const auto use = solver.memory();
    const double bytes = static_cast<double>(use.without_lists() + use.lists);
    const std::string lists = solver.pairs_once() ? fmt::format("half lists: each pair once over {} slabs",
                                                                solver.neighbour_list().slabs().count())
                                                  : std::string("full lists: each particle gathers its pairs");
    o_ << fmt::format(
        "memory: about {} ({:.0f} bytes per particle: fields {:.0f}, neighbour lists {:.0f} ({}), cells, images and "
        "workspace {:.0f})\n",
        human_bytes(bytes), bytes / static_cast<double>(n), static_cast<double>(use.fields) / static_cast<double>(n),
        static_cast<double>(use.lists) / static_cast<double>(n), lists,
        static_cast<double>(use.without_lists() - use.fields) / static_cast<double>(n));
    o_ << fmt::format("kernel {}: h = {:.4g} m (h/dp = {:.3g}), support {:.4g} m, {:.1f} neighbours per particle\n",
                      fluid::kernel_name(m_.kernel), m_.h, m_.h / m_.dp, m_.support_radius(), neighbours);
    return per_step;
  }

  // Every time-step limit from the case's scales (the state at t = 0 can be at rest), the
  // dominant one marked; returns the step.
  double limits() {
    const FlowScales& sc = S_.scales;
    const double f = m_.gravity.norm() + m_.body_force.peak_magnitude();
    // The viscous limit takes the most viscous fluid (a cell's cytoplasm may be 5x the plasma).
    double nu_max = sc.kinematic_viscosity;
    const auto& ps = S_.solver->particles();
    if (ps.viscosity.active())  // an artificial viscosity holds none
      for (std::size_t i = 0; i < ps.n_real; ++i)
        if (ps.is_fluid(i)) nu_max = std::max(nu_max, ps.viscosity[i] / ps.density[i]);
    const double nu_limit = m_.viscosity == fluid::ViscosityModel::artificial ? 0.0 : nu_max;
    L_ = fluid::time_step_limits(m_, m_.c0, sc.velocity, f, nu_limit, sc.velocity);
    const bool isph = m_.integrator == fluid::IntegratorKind::isph;
    struct Row {
      const char* name;
      std::string formula;
      double value;
    };
    std::vector<Row> rows = {
        isph ? Row{"acoustic", "none: incompressible (isph)", L_.acoustic}
             : Row{"acoustic", fmt::format("{:g} h / (c0 + U)", m_.cfl_acoustic), L_.acoustic},
        {"force", fmt::format("{:g} sqrt(h / |f|), |f| = {:.3g} m/s^2", m_.cfl_force, f), L_.force},
        {"viscous",
         m_.implicit_viscosity ? fmt::format("implicit (explicit: {:g} h^2 / nu = {:.4g} s)", m_.cfl_viscous,
                                             m_.cfl_viscous * m_.h * m_.h / nu_max)
         : m_.viscosity == fluid::ViscosityModel::monaghan_2005
             ? fmt::format("{:g} h^2 / ({:g} nu), central form", m_.cfl_viscous,
                           fluid::viscous_stiffness(m_.viscosity, D))
             : fmt::format("{:g} h^2 / nu", m_.cfl_viscous),
         L_.viscous},
    };
    if (isph)
      rows.push_back(
          {"advection", fmt::format("{:g} h / U, U = {:.3g} m/s", m_.cfl_advection, sc.velocity), L_.advection});
    if (std::isfinite(L_.cap)) rows.push_back({"max_step", "time.max_step", L_.cap});
    const double coupling_limit = S_.coupling.max_step();
    if (std::isfinite(coupling_limit))
      rows.push_back({"coupling",
                      S_.cells && S_.cells->markers->immersed()
                          ? fmt::format("immersed membrane: min({:g} mu h / k, {:g} mu R / ka), k = {:.3g} N/m",
                                        coupling::CellMarkers::kImmersedStepFactor * S_.cells->markers->safety(),
                                        coupling::CellMarkers::kCellModeStepFactor * S_.cells->markers->safety(),
                                        S_.cells->markers->node_stiffness())
                          : std::string("membrane stable step (explicit coupling)"),
                      coupling_limit});
    const double dt = std::min(L_.min(), coupling_limit);
    const std::string dominant = coupling_limit < L_.min() ? std::string("coupling") : L_.dominant();
    o_ << "time-step limits (Eq. 4-1..4-4 and the viscous limit):\n";
    for (const auto& row : rows)
      o_ << fmt::format("  {:<9} {:<48} {}{}\n", row.name, row.formula,
                        std::isfinite(row.value) ? fmt::format("{:.4g} s", row.value) : std::string("none"),
                        row.value == dt ? "   <- dominates" : "");
    std::vector<double> finite;
    for (const auto& row : rows)
      if (std::isfinite(row.value)) finite.push_back(row.value);
    std::sort(finite.begin(), finite.end());
    const bool free_body = has_free_rigid_body();
    if (finite.size() >= 2 && finite[1] > 10.0 * finite[0])
      warn(fmt::format("the {} limit is {:.0f}x smaller than the next one: the run pays for it at every step{}",
                       dominant, finite[1] / finite[0],
                       dominant == "viscous" && free_body
                           ? " (a larger spacing would lift it; implicit viscosity does not take free bodies)"
                       : dominant == "viscous"  ? " (implicit viscosity or a larger spacing would lift it)"
                       : dominant == "acoustic" ? " (the sound speed may be higher than the flow needs)"
                       : dominant == "coupling" ? " (a softer membrane, or membrane viscosity, would lift it)"
                                                : ""));
    if (!isph) advise_creeping_flow(dt, f, nu_limit, coupling_limit, free_body);
    return dt;
  }

  // A free rigid body needs the explicit central viscosity (the implicit solve takes the Morris
  // form, which free bodies refuse): check does not offer what the case cannot take.
  bool has_free_rigid_body() const {
    for (const auto& b : S_.coupling.bodies())
      if (b->dynamic() && std::string(b->kind()) == "rigid") return true;
    return false;
  }

  // Creeping flow on the weakly compressible scheme: what the incompressible one would take.
  void advise_creeping_flow(double dt, double f, double nu_limit, double coupling_limit, bool free_body) {
    const FlowScales& sc = S_.scales;
    const double Re = sc.kinematic_viscosity > 0.0 ? sc.velocity * sc.length / sc.kinematic_viscosity : 0.0;
    if (Re > 0.0 && Re < 0.1) {
      fluid::Model<D> inc = m_;
      inc.integrator = fluid::IntegratorKind::isph;
      inc.implicit_viscosity = m_.viscosity != fluid::ViscosityModel::artificial && !free_body;
      const auto Li = fluid::time_step_limits(inc, inc.c0, sc.velocity, f, nu_limit, sc.velocity);
      const double dt_inc = std::min(Li.min(), coupling_limit);
      if (dt_inc > 2.0 * dt)
        warn(fmt::format(
            "creeping flow (Re = {:.2g}) on the weakly compressible scheme: methods.integrator: isph with "
            "{} would step {:.4g} s ({} limit) instead of {:.4g} s, {:.0f}x fewer steps, each with a pressure "
            "solve (docs/isph.md)",
            Re, inc.implicit_viscosity ? "methods.implicit_viscosity: true" : "the explicit viscosity (free bodies)",
            dt_inc, coupling_limit < Li.min() ? std::string("coupling") : Li.dominant(), dt, dt_inc / dt));
    }
  }

  // Prints the step count and the estimated wall time; returns the time.
  double cost(double dt, double per_step) {
    const double steps = std::ceil(S_.run.end_time / dt);
    const double evals = m_.integrator == fluid::IntegratorKind::symplectic ? 2.0 : 1.0;
    o_ << fmt::format("steps to t = {:g} s: {:.4g} ({} rate evaluation{} per step{})\n", S_.run.end_time, steps, evals,
                      evals > 1 ? "s" : "",
                      m_.integrator == fluid::IntegratorKind::isph ? " and one pressure Poisson solve" : "");
    o_ << fmt::format("estimated wall time: {} at {:.3g} s per step ({} threads, measured over {} calibration steps)\n",
                      human_time(steps * per_step), per_step, omp_get_max_threads(), calib_steps_);
    if (const auto pl = pulse()) {
      const double T = pl->period, per_period = std::ceil(T / dt), K = S_.run.time_compression;
      o_ << fmt::format(
          "one forcing period ({:g} s{}): {:.4g} steps, {}{}\n", S_.run.physical_period,
          K != 1.0 ? fmt::format(" physical, run as {:.4g} s with time compression {:g}", T, K) : "", per_period,
          human_time(per_period * per_step),
          S_.run.end_time < T ? fmt::format("; this run covers {:.3g} % of it", 100.0 * S_.run.end_time / T) : "");
      if (per_period * per_step > 7200.0)
        warn(fmt::format(
            "a full {:g} s period is not affordable here with the explicit {} limit ({}); run a window of it "
            "(quasi-steady flow), or lift the limit",
            T, L_.viscous <= 1.01 * dt ? "viscous" : L_.dominant(), human_time(per_period * per_step)));
    }
    return steps * per_step;
  }

  // The slab decomposition a run on N ranks would take (fluid/decomposition/slab_decomposition.hpp):
  // slabs along the vessel's axis (else the domain's longest), cut by particle count; the halo is
  // every particle within the lists' reach (support plus skin) of a slab. The time is the largest
  // rank's share of this machine's estimate at the same threads per rank, the halo exchange not
  // included (its volume is printed); the moving bodies' share of a step is not divided (every rank
  // steps every body).
  void decomposition(double wall) {
    const auto& solver = *S_.solver;
    const auto& p = solver.particles();
    const auto& dom = solver.domain();
    const int axis = slab_axis(S_);
    std::optional<std::pair<double, double>> period;
    if (dom.periodic[static_cast<std::size_t>(axis)]) period = std::make_pair(dom.lo[axis], dom.hi[axis]);
    std::vector<double> x(p.n_real);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      fluid::Vec<D> y = p.position[i];
      dom.wrap(y);  // into [lo, hi) along the periodic axes
      x[i] = y[axis];
    }
    std::size_t imaged_bytes = 0;
    for (const auto* f : p.registry.fields())
      if (f->active() && f->has(fluid::kImaged)) imaged_bytes += f->element_bytes();
    const double reach = m_.support_radius() + solver.skin();  // what the lists and the images reach
    o_ << fmt::format(
        "domain decomposition (the plan of `mpirun -np N hemosph run`, compute only): slabs along {}{}, halo "
        "reach {:.4g} m (support + skin), {} bytes per halo particle\n",
        "xyz"[axis], period ? " (periodic)" : "", reach, imaged_bytes);
    if (bodies_share_ + membranes_share_ > 0.0)
      o_ << fmt::format(
          "  the moving bodies (cells, free rigid bodies) are held whole by every rank: of a step here the cells' "
          "membranes take {:.1f} % (rank r steps the cells c with c mod N = r), the rest of the bodies' part "
          "(contact, rigid bodies, markers) {:.1f} %, every rank's whatever N\n",
          100.0 * membranes_share_, 100.0 * bodies_share_);
    solves_across_ranks();
    o_ << "    ranks  particles of the largest rank (over the mean)  largest halo  all halos / particles  "
          "estimated wall time\n";
    for (const int N : ranks_) {
      try {
        const auto s = fluid::decompose_slabs(x, static_cast<std::size_t>(N), reach, period);
        const double share = static_cast<double>(s.max_owned()) / static_cast<double>(p.n_real);
        o_ << fmt::format(
            "  {:>7}  {:>29} ({:>+6.1f} %)  {:>12}  {:>19.1f} %  {}\n", N, s.max_owned(), 100.0 * s.imbalance(),
            s.max_halo(), 100.0 * s.halo_fraction(),
            human_time(wall * ((1.0 - bodies_share_ - membranes_share_) * share + bodies_share_ +
                               membranes_share_ / std::min<double>(N, std::max<std::size_t>(1, cells())))));
        if (const int r = fluid::thin_slab(s, reach, period.has_value()); r >= 0)
          warn(fmt::format(
              "{} ranks: the slab of rank {} is {:.3g} m wide, less than the reach {:.3g} m: "
              "`mpirun -np {} hemosph run` refuses it (run on fewer ranks)",
              N, r, s.bounds[static_cast<std::size_t>(r) + 1] - s.bounds[static_cast<std::size_t>(r)], reach, N));
        else if (s.max_halo() > s.max_owned())
          warn(
              fmt::format("{} ranks: a rank receives more halo ({}) than it owns ({}); slabs this thin cost more "
                          "in exchange than they save",
                          N, s.max_halo(), s.max_owned()));
      } catch (const std::invalid_argument& e) {
        warn(fmt::format("{} ranks: {}", N, e.what()));
      }
    }
  }

  // The linear solves' traffic across ranks, per step at the calibration's iterations: a pressure
  // BiCGSTAB iteration refreshes the halo four times (one double a particle: the fluid ghosts and
  // the halo walls' increments, for each of its two products) and reduces three times; a
  // dynamic-wall viscosity CG iteration once (D doubles) and twice; with Adami walls a BiCGSTAB per
  // component (fluid/halo_walls.hpp; at most D times the iterations the slowest one reports). Latency the estimate
  // below leaves out: docs/scaling.md.
  void solves_across_ranks() {
    if (pressure_iterations_ <= 0.0 && viscous_iterations_ <= 0.0) return;
    const bool adami = m_.wall_model == fluid::WallModel::adami_2012;
    const double refreshes = 4.0 * pressure_iterations_ + (adami ? 4.0 * D : 1.0) * viscous_iterations_;
    const double reductions = 3.0 * pressure_iterations_ + (adami ? 3.0 * D : 2.0) * viscous_iterations_;
    o_ << fmt::format(
        "  the linear solves across ranks: {:.0f} pressure and {:.0f} viscosity iterations a step here, so about "
        "{:.0f} "
        "halo refreshes and {:.0f} reductions a step (each a message to each neighbouring rank; not in the "
        "estimated time)\n",
        pressure_iterations_, viscous_iterations_, refreshes, reductions);
  }

  // Time compression of the pulse: the largest factors for 1 % and 5 % error (time_compression.hpp).
  void compression() {
    const FlowScales& sc = S_.scales;
    const double R_conduit = S_.layout.vessel ? S_.layout.vessel->radius : 0.5 * S_.layout.gap;
    const auto pl = pulse();
    if (pl && S_.layout.conduit != Conduit::none && R_conduit > 0.0 && sc.kinematic_viscosity > 0.0) {
      const auto g = S_.layout.conduit == Conduit::pipe ? womersley::Geometry::pipe : womersley::Geometry::channel;
      const double T_phys = pl->period * S_.run.time_compression;
      const double alpha = R_conduit * std::sqrt(2.0 * std::numbers::pi / T_phys / sc.kinematic_viscosity);
      const auto w = compression::waveform_from_samples(pl->samples);
      const double k1 = compression::largest_factor(g, alpha, w, 0.01),
                   k5 = compression::largest_factor(g, alpha, w, 0.05);
      o_ << fmt::format(
          "time compression of the {} (Womersley alpha = R sqrt(omega/nu) = {:.3g} at the physical period):\n",
          pl->what, alpha);
      o_ << fmt::format(
          "  largest factor K for 1 % error: {:.4g} (alpha' = {:.3g}); for 5 %: {:.4g} (alpha' = {:.3g})\n", k1,
          alpha * std::sqrt(k1), k5, alpha * std::sqrt(k5));
      const std::string key = std::string(pl->key) + ".max_compressed_womersley";
      const double bound = r_.quantity(key);
      o_ << fmt::format("  {} = {:g} allows K <= {:.4g} ({}.time_compression)\n", key, bound,
                        std::pow(bound / alpha, 2), pl->key);
      o_ << "  (error: flow rate, wall shear stress and profile of the Womersley response at equal phase, "
            "time_compression.hpp)\n";
      const double K = S_.run.time_compression;
      if (K != 1.0) {
        const auto e = compression::compression_error(g, alpha, w, K);
        o_ << fmt::format(
            "  this case: K = {:g}, predicted error flow rate {:.3g} %, wall shear {:.3g} %, profile {:.3g} %\n", K,
            100.0 * e.flow_rate, 100.0 * e.wall_shear, 100.0 * e.profile);
        if (e.max() > 0.05)
          warn(fmt::format("time compression {:g} costs {:.3g} % error (over 5 %)", K, 100.0 * e.max()));
      }
    }
  }

  void numbers() {
    const FlowScales& sc = S_.scales;
    const double nu = sc.kinematic_viscosity;
    o_ << "dimensionless numbers:\n";
    o_ << fmt::format("  velocity scale U = {:.4g} m/s ({}), length L = {:.4g} m\n", sc.velocity,
                      sc.velocity_source.empty() ? "nothing drives a flow" : sc.velocity_source, sc.length);
    if (nu > 0) o_ << fmt::format("  Reynolds U L / nu = {:.4g}\n", sc.velocity * sc.length / nu);
    o_ << fmt::format("  Mach U / c0 = {:.3g}\n", sc.velocity / m_.c0);
    if (const auto pl = pulse()) {
      const double omega = 2.0 * std::numbers::pi / pl->period;
      if (nu > 0)
        o_ << fmt::format("  Womersley (L/2) sqrt(omega / nu) = {:.4g} (period {:g} s)\n",
                          0.5 * sc.length * std::sqrt(omega / nu), pl->period);
    }
    const double g = m_.gravity.norm();
    const double bound = 10.0 * std::max(sc.velocity, std::sqrt(2.0 * g * sc.depth));
    if (m_.c0 < bound * (1 - 1e-12))
      warn(
          fmt::format("sound speed c0 = {:.4g} m/s breaks Eq. 3-19, c0 >= 10 max(U, sqrt(2 g H)) = {:.4g} m/s: "
                      "density errors above 1 %",
                      m_.c0, bound));
    else
      o_ << fmt::format("  sound speed rule Eq. 3-19: c0 = {:.4g} m/s >= {:.4g} m/s, ok\n", m_.c0, bound);
  }

  // The case's pulse as run: the body force's, else the open inlet's oscillating inflow; its shape
  // sampled over one (simulated) period.
  struct Pulse {
    double period;
    std::vector<double> samples;
    const char* what;
    const char* key;  // the section of its time_compression key
  };
  std::optional<Pulse> pulse() const {
    std::vector<double> samples(256);
    if (m_.body_force.periodic()) {
      const fluid::Vec<D> dir = m_.body_force.tabulated() ? m_.body_force.direction : fluid::Vec<D>::Unit(0);
      for (std::size_t k = 0; k < samples.size(); ++k)
        samples[k] =
            m_.body_force.shape(m_.body_force.period * static_cast<double>(k) / static_cast<double>(samples.size()))
                .dot(dir);
      return Pulse{m_.body_force.period, samples, "pulse", "body_force"};
    }
    if (m_.open_boundary && !m_.open_boundary->harmonics.empty()) {
      const auto& ob = *m_.open_boundary;
      for (std::size_t k = 0; k < samples.size(); ++k)
        samples[k] = ob.mean_speed_at(ob.period * static_cast<double>(k) / static_cast<double>(samples.size()));
      return Pulse{ob.period, samples, "inflow's pulse", "open_boundaries.inlet"};
    }
    return std::nullopt;
  }

  const CaseReader& r_;
  Scene<D>& S_;
  std::ostream& o_;
  const fluid::Model<D>& m_;
  std::vector<int> ranks_;
  double bodies_share_ = 0.0;  // of a calibration step, the moving bodies' but their membranes' (calibrate)
  double pressure_iterations_ = 0.0, viscous_iterations_ = 0.0;  // a calibration step's, its solves' (calibrate)
  double membranes_share_ = 0.0;                                 // the cells' Bullet steps (split among the ranks)
  // The cells' count, and the seconds their Bullet steps took so far (3D cases with cells).
  std::size_t cells() const {
    if constexpr (D == 3)
      if (S_.cells) return S_.cells->markers->count();
    return 0;
  }
  double membrane_seconds() const {
    if constexpr (D == 3)
      if (S_.cells) return S_.cells->markers->cells().stage_seconds().cells;
    return 0.0;
  }
  fluid::TimeStepLimits L_;
  int warnings_ = 0, calib_steps_ = 0;
};

}  // namespace

template <int D>
int check_scene(const CaseReader& r, Scene<D>& S, std::ostream& o, const std::vector<int>& ranks) {
  return CheckReport<D>(r, S, o, ranks).write();
}

template int check_scene<2>(const CaseReader&, Scene<2>&, std::ostream&, const std::vector<int>&);
template int check_scene<3>(const CaseReader&, Scene<3>&, std::ostream&, const std::vector<int>&);

}  // namespace hemosph::app

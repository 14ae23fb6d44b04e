// SPDX-License-Identifier: MIT
#include "app/run_loop.hpp"
#include "coupling/coupled_step.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "app/output/cell_flow_probe.hpp"
#include "app/output/checkpoint.hpp"
#include "app/output/probe_writer.hpp"
#include "app/output/snapshot_writer.hpp"
#include "app/output/drug_crossing_probe.hpp"
#include "app/output/vessel_probe.hpp"
#include "app/validation/monitor.hpp"
#include "fluid/simulation_error.hpp"

namespace hemosph::app {
namespace {

using Clock = std::chrono::steady_clock;

// SIGINT/SIGTERM: the first asks the run to stop after its current step (checkpoint and outputs
// written); a second one terminates at once with the default action. Files are never left torn:
// checkpoints are renamed into place, CSV rows and HDF5 frames are flushed as they are written.
std::atomic<int> g_signal{0};
extern "C" void on_stop_signal(int sig) {
  if (g_signal.exchange(sig) != 0) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}
struct SignalScope {
  bool active;
  void (*old_int)(int) = nullptr, (*old_term)(int) = nullptr;
  explicit SignalScope(bool on) : active(on) {
    if (!active) return;
    g_signal = 0;
    old_int = std::signal(SIGINT, on_stop_signal);
    old_term = std::signal(SIGTERM, on_stop_signal);
  }
  ~SignalScope() {
    if (!active) return;
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

std::string hms(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60) : fmt::format("{}:{:02d}", s / 60, s % 60);
}

// "x, y[, z]" of a position, for the located messages of the checks below.
template <int D>
std::string position_text(const fluid::Vec<D>& x) {
  std::string out;
  for (int a = 0; a < D; ++a) out += fmt::format("{}{:.6g}", a ? ", " : "", x[a]);
  return out;
}

template <int D>
void check_density_band(const Scene<D>& s) {
  const auto& p = s.solver->particles();
  const double rho0 = s.solver->model().rho0, band = s.run.density_band;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (std::abs(p.density[i] / rho0 - 1.0) <= band) continue;
    const std::string where = position_text(p.position[i]);
    throw fluid::SimulationError(
        fmt::format("density {:.6g} kg/m^3 of {} particle id {} at ({}) m is outside rho0 (1 +- {:g}) (checks.density_band); "
                    "likely cause: sound speed too low for the flow (Mach number too high) or an unstable time step",
                    p.density[i], p.is_fluid(i) ? "fluid" : "boundary", p.id[i], where, band),
        s.solver->time(), s.solver->step_count(), p.id[i]);
  }
}

// The coupling ledger (coupling/ledger.hpp): the fluid's force on the bodies and the bodies' on the
// fluid cancel to round-off (~1e-15 of the force magnitudes); 1e-9 can only be a broken pair term.
template <int D>
void check_ledger(const Scene<D>& s) {
  constexpr double kLedgerTolerance = 1e-9;
  const auto& L = s.coupling.ledger();
  if (L.residual() <= kLedgerTolerance) return;
  throw fluid::SimulationError(
      fmt::format("the coupling ledger does not balance: the fluid's force on the bodies ({}) N and the bodies' force on "
                  "the fluid ({}) N differ by {:.3g} of their magnitude (above {:g}): a fluid-body pair term is not "
                  "equal and opposite",
                  position_text(L.on_bodies), position_text(L.on_fluid), L.residual(), kLedgerTolerance),
      s.solver->time(), s.solver->step_count());
}

}  // namespace

template <int D>
std::vector<std::string> factors_above_stable(const fluid::Model<D>& m) {
  const auto stable = fluid::measured_stable_factors(m.integrator, m.viscosity, D);
  const char* scheme = m.integrator == fluid::IntegratorKind::verlet ? "Verlet" : "symplectic";
  std::vector<std::string> out;
  if (!m.implicit_viscosity && m.viscosity != fluid::ViscosityModel::artificial && m.cfl_viscous > stable.viscous)
    out.push_back(fmt::format("time.cfl_viscous = {:g} is above {:g}, the largest value measured stable for the {} scheme "
                              "with explicit {} viscosity (docs/stability.md)",
                              m.cfl_viscous, stable.viscous, scheme,
                              m.viscosity == fluid::ViscosityModel::monaghan_2005 ? "central-form" : "Morris"));
  if (m.cfl_acoustic > stable.acoustic)
    out.push_back(fmt::format("time.cfl_acoustic = {:g} is above {:g}, the largest value measured stable for the {} scheme "
                              "(docs/stability.md)",
                              m.cfl_acoustic, stable.acoustic, scheme));
  return out;
}

namespace {

// Geometric growth of the top fluid speed, step after step: the signature of a numerical
// instability (an explicit viscous step beyond its limit grows a checkerboard mode by a fixed factor
// each step). A physical flow changes by a small fraction per step (the force limit bounds a dt).
// Names the fastest particle and, when a time-step factor is above its measured stable value
// (docs/stability.md), that factor.
template <int D>
struct GrowthWatch {
  double last = 0.0;
  int streak = 0;
  std::deque<double> window;  // top speeds of the last 10 steps (from step 2)
  void check(const Scene<D>& s) {
    const auto& p = s.solver->particles();
    double vmax = 0.0;
    std::size_t imax = 0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i) && p.velocity[i].squaredNorm() > vmax) vmax = p.velocity[i].squaredNorm(), imax = i;
    vmax = std::sqrt(vmax);
    // From rest a flow grows like t or t^2 (a steady or a ramping force), a ratio ((n+1)/n)^2 per
    // step at step n: growth counts only beyond both that (cubed, for margin) and growth_factor.
    const double n = static_cast<double>(s.solver->step_count());
    const bool counting = n >= 2;
    const double allowed = counting ? std::max(s.run.growth_factor, std::pow(n / (n - 1.0), 3)) : 0.0;
    const bool growing = counting && last > 0.0 && vmax > allowed * last;
    streak = growing ? streak + 1 : 0;
    last = vmax;
    // Also a jump by 100x within 10 steps, however irregular (an instability whose growth slows the
    // time step through the artificial-viscosity term of the acoustic limit).
    bool jump = false;
    if (counting) {  // from rest even a t^2 start gains only 36x from step 2 to 12
      window.push_back(vmax);
      if (window.size() > 10) window.pop_front();
      const double low = *std::min_element(window.begin(), window.end());
      jump = window.size() == 10 && low > 0.0 && vmax > 100.0 * low;
    }
    if (streak < s.run.growth_steps && !jump) return;
    const auto above = factors_above_stable(s.solver->model());
    const std::string why = above.empty() ? "likely cause: a time step beyond the stability limit of the scheme" : above.front();
    throw fluid::SimulationError(
        fmt::format("numerical instability: the fastest fluid particle (id {} at ({}) m, {:.3g} m/s) {}; {}", p.id[imax],
                    position_text(p.position[imax]), vmax,
                    jump ? std::string("is 100x faster than the fastest particle 10 steps ago")
                         : fmt::format("sped up by more than {:g}x in each of the last {} steps (checks.growth_factor)",
                                       s.run.growth_factor, streak),
                    why),
        s.solver->time(), s.solver->step_count(), p.id[imax]);
  }
};

// Fluid beyond a vessel's wall surface (more than half a spacing past R(x)): it has penetrated the
// wall particles, which the domain check (the box around the vessel) would only see much later.
template <int D>
void check_inside_vessel(const Scene<D>& s) {
  if (!s.vessel) return;
  const auto& p = s.solver->particles();
  const auto& v = *s.vessel;
  const double tol = 0.5 * s.solver->model().dp;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (!p.is_fluid(i)) continue;
    const double r = D == 2 ? std::abs(p.position[i][1]) : p.position[i].tail(D - 1).norm();
    const double R = v.R(p.position[i][0]);
    if (r <= R + tol) continue;
    const std::string where = position_text(p.position[i]);
    throw fluid::SimulationError(
        fmt::format("fluid particle id {} at ({}) m penetrated the vessel wall: {:.4g} m from the axis, where the wall "
                    "surface is at {:.4g} m (likely cause: a time step or sound speed too small for the flow)",
                    p.id[i], where, r, R),
        s.solver->time(), s.solver->step_count(), p.id[i]);
  }
}

// Integral feedback of the flow-rate target: the force scale follows
// d ln(scale)/dt = (Q* f(t)/mean f - Q) / (Q* tau), tau the viscous time R0^2/nu of the vessel,
// from t = tau on: during the start-up from rest the flow lags the force, and integrating that lag
// would overshoot (by 34 % in the quick stenosis case).
template <int D>
void steer_flow_rate(Scene<D>& s, double dt) {
  if (s.solver->time() < s.run.target_time_constant) return;
  const auto& p = s.solver->particles();
  const auto& f = s.solver->model().body_force;
  double flux = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) flux += p.mass[i] / p.density[i] * p.velocity[i][0];
  const double q = flux / s.vessel->length;
  const double target = *s.run.target_flow_rate * f.shape(s.solver->time())[0] / f.shape_mean_x();
  const double error = std::clamp((target - q) / *s.run.target_flow_rate, -1.0, 1.0);
  s.solver->set_forcing_scale(f.scale * std::exp(dt / s.run.target_time_constant * error));
}

template <int D>
nlohmann::json parameters_json(const Scene<D>& s) {
  const auto& m = s.solver->model();
  nlohmann::json j;
  j["dimension"] = D;
  j["spacing_m"] = m.dp;
  j["smoothing_length_m"] = m.h;
  j["kernel"] = fluid::kernel_name(m.kernel);
  j["rest_density_kg_m3"] = m.rho0;
  j["sound_speed_m_s"] = m.c0;
  j["kinematic_viscosity_m2_s"] = s.scales.kinematic_viscosity;
  j["viscosity"] = std::string(fluid::choice_name(fluid::kViscosityModels, m.viscosity));
  j["density"] = std::string(fluid::choice_name(fluid::kDensityModels, m.density));
  j["density_diffusion"] = std::string(fluid::choice_name(fluid::kDensityDiffusions, m.diffusion));
  j["integrator"] = std::string(fluid::choice_name(fluid::kIntegrators, m.integrator));
  j["fluid_particles"] = s.fluid_count;
  j["boundary_particles"] = s.boundary_count;
  j["end_time_s"] = s.run.end_time;
  if (s.run.time_compression != 1.0) {
    j["time_compression"] = s.run.time_compression;
    j["physical_period_s"] = s.run.physical_period;
  }
  return j;
}

}  // namespace

bool RunOutcome::validation_passed() const {
  if (!completed || metrics.empty()) return false;
  for (const auto& m : metrics)
    if (!m.pass && !m.informational) return false;
  return true;
}

template <int D>
RunOutcome run_scene(Scene<D>& s, const RunOptions& opt) {
  std::ostream& log = opt.log ? *opt.log : std::cerr;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec || access(opt.out_dir.c_str(), W_OK) != 0)
    throw std::runtime_error("output folder " + opt.out_dir + " cannot be created or is not writable" +
                             (ec ? ": " + ec.message() : ""));

  RunOutcome out;
  const auto wall0 = Clock::now();
  auto monitor = make_monitor(s);
  auto& solver = *s.solver;
  // A restart restores the particles, the clock and the loop's schedule, then continues the files.
  std::optional<LoopState> resumed;
  typename fluid::Solver<D>::Grid grid;
  if (!opt.restart.empty()) {
    if (monitor)
      throw std::runtime_error("validation cases cannot be restarted (their monitors accumulate over the whole run); "
                               "run the case again");
    resumed = read_checkpoint(opt.restart, s, grid);
    log << fmt::format("note: continuing from {} at t = {:.6g} s, step {}\n", opt.restart, solver.time(), solver.step_count());
  }
  // The files keep what the stopped run had written on its schedule up to the checkpoint; a forced
  // last sample of a run that stopped (written after its checkpoint) is dropped.
  auto cut = [&](double LoopState::*when) { return resumed ? std::optional<double>((*resumed).*when) : std::nullopt; };
  std::unique_ptr<SnapshotWriter> snapshots;
  if (s.run.snapshots) snapshots = std::make_unique<SnapshotWriter>(opt.out_dir, cut(&LoopState::last_frame));
  ProbeWriter<D> probes((fs::path(opt.out_dir) / "probes.csv").string(), s, cut(&LoopState::last_probe));
  std::unique_ptr<VesselProbe<D>> vessel;
  if (s.vessel)
    vessel = std::make_unique<VesselProbe<D>>(opt.out_dir, s, s.run.axial_bins, s.run.reference_pressure,
                                              cut(&LoopState::last_probe), cut(&LoopState::last_profile));
  if (vessel && resumed) vessel->restore({resumed->peak_pressure, resumed->peak_x, resumed->peak_t}, resumed->last_flow_rate);
  std::unique_ptr<DrugCrossingProbe<D>> crossing;
  if (s.solute && s.solute->depth_plane)
    crossing = std::make_unique<DrugCrossingProbe<D>>(opt.out_dir, s, cut(&LoopState::last_probe));
  std::unique_ptr<CellFlowProbe> cells;
  if constexpr (D == 3)
    if (s.cells_body >= 0)
      cells = std::make_unique<CellFlowProbe>(opt.out_dir, s, s.run.snapshots, cut(&LoopState::last_probe),
                                              solver.step_count());
  for (const auto& note : s.notes) log << "note: " << note << "\n";

  s.coupling.publish(solver.particles());
  solver.initialize(resumed ? std::optional(grid) : std::nullopt);
  s.coupling.collect(solver.particles());
  const std::uint64_t particle_steps0 = solver.particle_updates();
  const SignalScope signals(opt.handle_signals);

  const double T = s.run.end_time;
  const double eps = 1e-9 * std::min(s.run.probe_interval, T);
  std::vector<double> extra = monitor ? monitor->sample_times() : std::vector<double>{};
  std::size_t next_extra = 0;
  long k_out = 0, k_probe = 0;
  double last_dt = 0.0;
  std::string last_limit = "-";
  double last_probe = -1.0, last_frame = -1.0, last_profile = -1.0;
  long k_profile = 0;
  if (resumed) {
    k_out = resumed->k_out, k_probe = resumed->k_probe, k_profile = resumed->k_profile;
    next_extra = resumed->next_extra;
    last_dt = resumed->last_dt, last_probe = resumed->last_probe, last_frame = resumed->last_frame;
    last_profile = resumed->last_profile;
  }
  auto checkpoint = [&]() {
    LoopState L{k_out, k_probe, k_profile, next_extra, last_dt, last_probe, last_frame, last_profile};
    if (vessel) L.peak_pressure = vessel->peak().pressure, L.peak_x = vessel->peak().x, L.peak_t = vessel->peak().t,
                L.last_flow_rate = vessel->mean_flow_rate();
    write_checkpoint(opt.out_dir, s, L);
  };
  auto last_checkpoint = Clock::now();
  double first_limit = 0.0;  // the stability limit of the first step, for checks.dt_floor
  const std::uint64_t step_at_start = solver.step_count();
  auto sample_all = [&](bool force) {
    const double t = solver.time();
    bool probe_due = (force && t != last_probe) || t >= (static_cast<double>(k_probe) * s.run.probe_interval) - eps;
    if (probe_due) {
      probes.write(s, last_dt, last_limit);
      if (vessel) vessel->write_series(s);
      if (crossing) crossing->write(s);
      if constexpr (D == 3)
        if (cells) cells->write(s);
      last_probe = t;
      while (static_cast<double>(k_probe) * s.run.probe_interval <= t + eps) ++k_probe;
    }
    bool extra_due = next_extra < extra.size() && t >= extra[next_extra] - eps;
    while (next_extra < extra.size() && extra[next_extra] <= t + eps) ++next_extra;
    if (monitor && (probe_due || extra_due)) monitor->sample(t, s);
    // The frame schedule runs with or without snapshots (the vessel profiles and the step landing
    // follow it; with output.snapshots: false a stalled k_out made the next output time 0).
    if ((force && t != last_frame) || t >= static_cast<double>(k_out) * s.run.output_interval - eps) {
      if (snapshots) snapshots->write(solver.particles(), t, solver.step_count());
      if constexpr (D == 3)
        if (cells) cells->write_surfaces(t);
      last_frame = t;
      while (static_cast<double>(k_out) * s.run.output_interval <= t + eps) ++k_out;
    }
    if (vessel && ((force && t != last_profile) || t >= static_cast<double>(k_profile) * s.run.output_interval - eps)) {
      vessel->write_profile(s);
      last_profile = t;
      while (static_cast<double>(k_profile) * s.run.output_interval <= t + eps) ++k_profile;
    }
  };

  const std::size_t n = solver.particles().n_real;
  const bool tty = isatty(STDERR_FILENO) && opt.log == nullptr;
  auto last_print = Clock::now();
  auto progress = [&](bool final_line) {
    const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    const double t = solver.time();
    const double rate = wall > 0 ? static_cast<double>(solver.particle_updates() - particle_steps0) / wall : 0.0;
    const double eta = t > 0 ? wall * (T - t) / t : std::nan("");
    const std::string krylov =
        solver.model().implicit_viscosity ? fmt::format("  {} {} it/step", solver.implicit_viscosity().symmetric() ? "CG" : "BiCGSTAB",
                                                        solver.last_step_iterations())
                                          : "";
    const std::string line = fmt::format(
        "[{}] t = {:.5g} s / {:.5g} s ({:5.1f}%)  step {}  dt {:.3e} s ({}){}  {:.3g} particle-steps/s  ETA {}", s.run.name,
        t, T, 100.0 * t / T, solver.step_count(), last_dt, last_limit, krylov, rate, hms(eta));
    log << (tty ? "\r" + line + "   " : line) << (final_line || !tty ? "\n" : "") << std::flush;
  };

  try {
    if (!resumed) sample_all(true);
    GrowthWatch<D> growth;
    const bool dynamic_bodies = s.coupling.has_dynamic_bodies();
    while (solver.time() < T - eps) {
      double t_next = std::min(T, static_cast<double>(k_probe) * s.run.probe_interval);
      t_next = std::min(t_next, static_cast<double>(k_out) * s.run.output_interval);
      if (next_extra < extra.size()) t_next = std::min(t_next, extra[next_extra]);
      const auto lim = solver.limits();
      const double remaining = t_next - solver.time();
      // The bodies' coupling limit (a stiff membrane: coupling::CellMarkers::max_step) joins the fluid's.
      const double coupling_limit = s.coupling.max_step();
      const double limit = std::min(lim.min(), coupling_limit);
      const std::string dominant = coupling_limit < lim.min() ? std::string("coupling") : lim.dominant();
      if (first_limit == 0.0) first_limit = limit;
      if (limit < s.run.dt_floor * first_limit)
        throw fluid::SimulationError(
            fmt::format("the time step collapsed: the {} limit is {:.3g} s, below checks.dt_floor = {:g} of the first step's "
                        "{:.3g} s (likely cause: an instability growing velocities or accelerations without bound; the "
                        "state written last is the last good one)",
                        dominant, limit, s.run.dt_floor, first_limit),
            solver.time(), solver.step_count());
      // Land exactly on t_next in as few equal steps as the limit allows (no sliver of a step).
      const double dt_max = remaining / std::max(1.0, std::ceil(remaining / limit - 1e-9));
      last_dt = coupling::coupled_step(solver, s.coupling, dt_max);
      last_limit = last_dt < 0.5 * limit ? "output time" : dominant;
      if (dynamic_bodies) check_ledger(s);
      if (s.run.target_flow_rate) steer_flow_rate(s, last_dt);
      check_density_band(s);
      check_inside_vessel(s);
      growth.check(s);
      sample_all(false);
      if (opt.progress && std::chrono::duration<double>(Clock::now() - last_print).count() > (tty ? 0.5 : 10.0)) {
        progress(false);
        last_print = Clock::now();
      }
      if (s.run.max_steps > 0 && solver.step_count() >= static_cast<std::uint64_t>(s.run.max_steps)) {
        out.error = fmt::format("stopped after time.max_steps = {} steps at t = {:.6g} s", s.run.max_steps, solver.time());
        break;
      }
      if (const int sig = g_signal.load(); sig != 0) {
        out.interrupted = true;
        out.error = fmt::format("interrupted by signal {} at t = {:.6g} s, step {}; continue with --restart {}", sig,
                                solver.time(), solver.step_count(), (fs::path(opt.out_dir) / "checkpoint.h5").string());
        break;
      }
      const auto steps_done = solver.step_count() - step_at_start;
      if ((s.run.checkpoint_steps > 0 && steps_done % static_cast<std::uint64_t>(s.run.checkpoint_steps) == 0) ||
          (s.run.checkpoint_wall_seconds > 0.0 &&
           std::chrono::duration<double>(Clock::now() - last_checkpoint).count() > s.run.checkpoint_wall_seconds)) {
        checkpoint();
        last_checkpoint = Clock::now();
      }
    }
    if (out.error.empty()) out.completed = true;
    // The state the run ends in, before its forced last sample: a later --restart (with a larger
    // time.end, or after an interruption) continues the schedule as if never stopped.
    checkpoint();
    if (!out.interrupted) sample_all(true);
  } catch (const fluid::SimulationError& e) {
    out.error = fmt::format("run stopped at t = {:.6g} s, step {}: {}", e.time, e.step, e.what());
  } catch (const std::exception& e) {
    // An output that could not be written (disk full, a file gone): stop, say which, keep the rest.
    out.output_failed = true;
    out.error = fmt::format("run stopped at t = {:.6g} s, step {}: an output could not be written: {}; everything "
                            "written before stays",
                            solver.time(), solver.step_count(), e.what());
  }
  if (opt.progress) progress(true);

  out.steps = solver.step_count();
  out.simulated_time = solver.time();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  out.particle_steps_per_second =
      static_cast<double>(solver.particle_updates() - particle_steps0) / std::max(out.wall_seconds, 1e-9);
  if (monitor && out.completed) out.metrics = monitor->results();

  nlohmann::json j;
  j["case"] = s.run.name;
  j["case_file"] = opt.case_file;
  j["status"] = out.completed ? "completed" : out.interrupted ? "interrupted" : "stopped";
  if (!out.error.empty()) j["error"] = out.error;
  j["parameters"] = parameters_json(s);
  j["notes"] = s.notes;
  j["steps"] = out.steps;
  j["simulated_time_s"] = out.simulated_time;
  j["wall_seconds"] = out.wall_seconds;
  j["threads"] = omp_get_max_threads();
  j["particles"] = n;
  j["particle_steps_per_second"] = out.particle_steps_per_second;
  j["pair_interactions_per_second"] = static_cast<double>(solver.pair_interactions()) / std::max(out.wall_seconds, 1e-9);
  const auto& st = solver.stage_seconds();
  j["stage_seconds"] = {{"neighbours", st.neighbours}, {"rates", st.rates}, {"integrate", st.integrate}, {"implicit_viscosity", st.implicit}};
  if (solver.model().implicit_viscosity)
    j["implicit_viscosity"] = {{"solver", solver.implicit_viscosity().symmetric() ? "conjugate gradient" : "BiCGSTAB"},
                               {"tolerance", solver.model().implicit_tolerance},
                               {"iterations_total", solver.total_iterations()},
                               {"iterations_per_step", out.steps > 0 ? static_cast<double>(solver.total_iterations()) / out.steps : 0.0}};
  if (vessel) {
    const auto& pk = vessel->peak();
    j["vessel"] = {{"peak_wall_pressure_Pa", pk.pressure}, {"peak_wall_pressure_x_m", pk.x}, {"peak_wall_pressure_t_s", pk.t},
                   {"flow_rate_last", vessel->mean_flow_rate()},
                   {"pressure_reference", s.run.reference_pressure ? "outlet bin" : "relative (WCSPH)"}};
  }
  if (crossing) {
    j["drug_crossing"] = {{"depth_plane_m", *s.solute->depth_plane},
                          {"drug_particles", s.solute->drug_count},
                          {"below_at_end", crossing->last_below()},
                          {"fraction_below_at_end", crossing->last_fraction()}};
    if (auto t = crossing->effective_reached()) j["drug_crossing"]["effective_concentration_reached_s"] = *t;
  }
  if (cells) {
    j["cells"] = {{"count", s.cell_start_x.size()}, {"mean_deformation_index_at_end", cells->mean_deformation_index()}};
    if (cells->has_throat()) j["cells"]["passed_throat"] = cells->passed_throat();
  }
  if (monitor) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& m : out.metrics)
      rows.push_back({{"metric", m.metric}, {"value", m.value}, {"reference", m.reference}, {"tolerance", m.tolerance},
                      {"pass", m.pass}, {"informational", m.informational}});
    j["validation"] = {{"type", s.validation->type}, {"reference_file", s.validation->reference}, {"rows", rows},
                       {"pass", out.validation_passed()}};
  }
  {
    const std::string path = (fs::path(opt.out_dir) / "summary.json").string();
    std::ofstream o(path + ".tmp");
    o << j.dump(2) << "\n";
    o.close();
    std::error_code ec;
    if (o) fs::rename(path + ".tmp", path, ec);
    if (!o || ec) {
      out.output_failed = true;
      out.error += (out.error.empty() ? "" : "; ") + std::string("summary.json could not be written");
    }
  }

  // One-paragraph summary.
  log << fmt::format(
      "\n{} {} {} steps to t = {:.6g} s in {} wall ({:.3g} particle-steps/s, {} particles: {} fluid, {} boundary, "
      "{} threads). Output in {}: {}probes.csv, summary.json.{}\n",
      s.run.name, out.completed ? "completed" : out.interrupted ? "INTERRUPTED after" : "STOPPED after", out.steps, out.simulated_time, hms(out.wall_seconds),
      out.particle_steps_per_second, n, s.fluid_count, s.boundary_count, omp_get_max_threads(), opt.out_dir,
      snapshots ? fmt::format("snapshots.xdmf/.h5 ({} frames), ", snapshots->frames()) : "",
      out.error.empty() ? "" : "\n" + out.error);
  if (vessel)
    log << fmt::format("  peak wall pressure {:.6g} Pa at x = {:.4g} m, t = {:.4g} s; vessel.csv and wall_profile.csv written\n",
                       vessel->peak().pressure, vessel->peak().x, vessel->peak().t);
  for (const auto& m : out.metrics)
    log << fmt::format("  {}: {:.4g} (tolerance {:g}) vs {} -> {}\n", m.metric, m.value, m.tolerance, m.reference,
                       m.informational ? "info" : m.pass ? "pass" : "FAIL");
  return out;
}

template RunOutcome run_scene<2>(Scene<2>&, const RunOptions&);
template RunOutcome run_scene<3>(Scene<3>&, const RunOptions&);
template std::vector<std::string> factors_above_stable<2>(const fluid::Model<2>&);
template std::vector<std::string> factors_above_stable<3>(const fluid::Model<3>&);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// The run loop: the schedule of a flow run. Steps land exactly on probe, frame and monitor times;
// after each step the observers act (app/observers/: checks, controller, writers, monitor); the
// loop checkpoints on its schedule, shows progress and writes the outcome.
#include "app/run_loop.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/errors.hpp"
#include "app/observers/observer.hpp"
#include "app/output/checkpoint.hpp"
#include "app/output/provenance.hpp"
#include "app/output/summary_file.hpp"
#include "app/ranks/rank_group.hpp"
#include "app/ranks/split_scene.hpp"
#include "app/validation/monitor.hpp"
#include "coupling/coupled_step.hpp"
#include "fluid/decomposition/mpi_slabs.hpp"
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
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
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
  j["fluid_particles"] = s.layout.fluid_count;
  j["boundary_particles"] = s.layout.boundary_count;
  j["end_time_s"] = s.run.end_time;
  if (s.run.time_compression != 1.0) {
    j["time_compression"] = s.run.time_compression;
    j["physical_period_s"] = s.run.physical_period;
  }
  return j;
}

// One run of a scene: its schedule, its observers and its outcome.
template <int D>
class RunLoop {
 public:
  RunLoop(Scene<D>& s, const RunOptions& opt, std::unique_ptr<Scene<D>> view)
      : s_(s),
        opt_(opt),
        log_(opt.log ? *opt.log : std::cerr),
        solver_(*s.solver),
        own_view_(std::move(view)),
        view_(opt.ranks > 1 ? own_view_.get() : &s),
        ranked_(opt.ranks > 1),
        wall0_(Clock::now()) {}

  RunOutcome run();

 private:
  void open_output_folder() const;
  void together(const std::function<void()>& f) { on_every_rank_if(ranked_, f); }
  template <class F>
  void for_each_observer(F&& f) const {
    for (const auto& o : own_) f(*o);
    for (const auto& o : bodies_) f(*o);
    for (const auto& o : on_view_) f(*o);
  }
  void restore(typename fluid::Solver<D>::Grid& grid);
  void start_observers();
  void sample(bool force);
  double next_step_limit(std::string& dominant);
  void step_once();
  bool stop_requested(RunOutcome& out);
  void maybe_checkpoint();
  void checkpoint();
  void progress(bool final_line);
  void finish(RunOutcome& out);
  nlohmann::json summary(const RunOutcome& out) const;
  void close_paragraph(const RunOutcome& out) const;

  Scene<D>& s_;
  const RunOptions& opt_;
  std::ostream& log_;
  fluid::Solver<D>& solver_;
  std::unique_ptr<Scene<D>> own_view_;
  Scene<D>* view_;  // the whole state the view's observers read: the scene itself, or rank 0's gathered view
  std::size_t all_particles_ = 0;  // across ranks: every rank's (the count stays: no open boundaries there)
  bool ranked_;
  std::shared_ptr<fluid::MpiSlabs<D>> x_;
  fluid::ParticleSet<D> gathered_;  // the other ranks' (empty) share of the view
  Observers<D> own_;                // the checks and the collective writers: this rank's particles (every rank)
  Observers<D> bodies_;             // the bodies' writers on rank 0's own scene (every rank holds the bodies whole)
  Observers<D> on_view_;            // the monitor: the whole state (the view; none on other ranks)
  std::optional<LoopState> resumed_;
  std::vector<double> extra_;  // the observers' own sample times, sorted
  std::size_t next_extra_ = 0;
  long k_out_ = 0, k_probe_ = 0;
  double last_probe_ = -1.0, last_frame_ = -1.0, eps_ = 0.0, first_limit_ = 0.0;
  StepInfo step_;
  Clock::time_point wall0_, last_checkpoint_ = Clock::now(), last_print_ = Clock::now();
  std::uint64_t particle_steps0_ = 0, step_at_start_ = 0;
};

template <int D>
void RunLoop<D>::open_output_folder() const {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(opt_.out_dir, ec);
  if (ec || access(opt_.out_dir.c_str(), W_OK) != 0)
    throw OutputError("output folder " + opt_.out_dir + " cannot be created or is not writable" +
                      (ec ? ": " + ec.message() : ""));
}

// A restart restores the particles, the clock, the schedule and the observers' states, then
// continues the files: they keep what the stopped run had written on its schedule up to the
// checkpoint (a forced last sample of a run that stopped, written after its checkpoint, is dropped).
template <int D>
void RunLoop<D>::restore(typename fluid::Solver<D>::Grid& grid) {
  if (opt_.restart.empty()) return;
  if (s_.monitor)
    throw InputError(
        "validation cases cannot be restarted (their monitors accumulate over the whole run); run the case again");
  resumed_ = read_checkpoint(opt_.restart, s_, grid);
  k_out_ = resumed_->k_out, k_probe_ = resumed_->k_probe, next_extra_ = resumed_->next_extra;
  // A changed output schedule (output.interval, output.probe_interval may change on a restart)
  // continues from the next multiple of its new interval after the checkpoint's time.
  const double t = solver_.time();
  if (resumed_->output_interval != s_.run.output_interval)
    k_out_ = static_cast<long>(std::floor(t / s_.run.output_interval + 1e-9)) + 1;
  if (resumed_->probe_interval != s_.run.probe_interval)
    k_probe_ = static_cast<long>(std::floor(t / s_.run.probe_interval + 1e-9)) + 1;
  step_.dt = resumed_->last_dt, last_probe_ = resumed_->last_probe, last_frame_ = resumed_->last_frame;
  log_ << fmt::format("note: continuing from {} at t = {:.6g} s, step {}\n", opt_.restart, solver_.time(),
                      solver_.step_count());
}

template <int D>
void RunLoop<D>::start_observers() {
  Resume r;
  if (resumed_) r.last_probe = resumed_->last_probe, r.last_frame = resumed_->last_frame;
  own_ = make_observers(s_, opt_.out_dir, r, ObserverRole::checks);
  for (auto& o : make_observers(s_, opt_.out_dir, r, ObserverRole::collective)) own_.push_back(std::move(o));
  if (opt_.rank == 0) bodies_ = make_observers(s_, opt_.out_dir, r, ObserverRole::bodies);
  if (view_) on_view_ = make_observers(*view_, opt_.out_dir, r, ObserverRole::view);
  for_each_observer([&](Observer<D>& o) {
    if (resumed_)
      if (auto it = resumed_->observers.find(o.name()); it != resumed_->observers.end()) o.restore(it->second);
    for (double t : o.sample_times()) extra_.push_back(t);
  });
  if (ranked_) {  // every rank lands on the monitor's times (only rank 0 has the monitor)
    auto n = static_cast<int>(extra_.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, x_->communicator());
    extra_.resize(static_cast<std::size_t>(n));
    MPI_Bcast(extra_.data(), n, MPI_DOUBLE, 0, x_->communicator());
  }
  std::sort(extra_.begin(), extra_.end());
}

// Probes at probe times, the observers' own sample times, frames at output times. The frame
// schedule runs with or without snapshots (the vessel profiles and the step landing follow it).
template <int D>
void RunLoop<D>::sample(bool force) {
  const double t = solver_.time();
  const double probe_interval = s_.run.probe_interval, output_interval = s_.run.output_interval;
  const bool probe_due = (force && t != last_probe_) || t >= static_cast<double>(k_probe_) * probe_interval - eps_;
  const bool extra_due = next_extra_ < extra_.size() && t >= extra_[next_extra_] - eps_;
  const bool frame_due = (force && t != last_frame_) || t >= static_cast<double>(k_out_) * output_interval - eps_;
  while (next_extra_ < extra_.size() && extra_[next_extra_] <= t + eps_) ++next_extra_;
  const auto samples = [&](const Observer<D>& o) { return probe_due || (extra_due && !o.sample_times().empty()); };
  // Each observer of this rank's particles on its own: an error in one (a file that cannot be
  // written) is every rank's before the next one's reductions.
  for (auto& o : own_)
    if (samples(*o)) together([&] { o->on_sample(s_, step_); });
  if (frame_due)
    for (auto& o : own_) together([&] { o->on_frame(s_); });
  // Only a validation monitor reads the view (every rank knows: the same case everywhere).
  if (ranked_ && s_.monitor && (probe_due || extra_due || frame_due)) gather_view(*x_, s_, view_, gathered_);
  together([&] {
    for (auto& o : bodies_)
      if (samples(*o)) o->on_sample(s_, step_);
    for (auto& o : on_view_)
      if (samples(*o)) o->on_sample(*view_, step_);
    if (frame_due) {
      for (auto& o : bodies_) o->on_frame(s_);
      for (auto& o : on_view_) o->on_frame(*view_);
    }
  });
  if (probe_due) {
    last_probe_ = t;
    while (static_cast<double>(k_probe_) * probe_interval <= t + eps_) ++k_probe_;
  }
  if (frame_due) {
    last_frame_ = t;
    while (static_cast<double>(k_out_) * output_interval <= t + eps_) ++k_out_;
  }
}

// The step's limit (the fluid's, joined by the bodies' coupling limit: a stiff membrane,
// coupling::CellMarkers::max_step); a collapse below checks.dt_floor of the first step stops the run.
template <int D>
double RunLoop<D>::next_step_limit(std::string& dominant) {
  const auto lim = solver_.limits();
  const double coupling_limit = s_.coupling.max_step();
  const double limit = std::min(lim.min(), coupling_limit);
  dominant = coupling_limit < lim.min() ? std::string("coupling") : lim.dominant();
  if (first_limit_ == 0.0) {
    first_limit_ = limit;
    // Incompressible SPH has no sound: at rest its first limit is the flow's, possibly infinite.
    // The reference is then what the case's own velocity scale allows (as hemosph check prints it).
    const auto& m = solver_.model();
    if (m.integrator == fluid::IntegratorKind::isph) {
      const auto& sc = s_.scales;
      const auto ref = fluid::time_step_limits(m, m.c0, sc.velocity, m.gravity.norm() + m.body_force.peak_magnitude(),
                                               sc.kinematic_viscosity, sc.velocity);
      first_limit_ = std::min({limit, ref.min(), coupling_limit});
    }
  }
  if (limit < s_.run.dt_floor * first_limit_)
    throw fluid::SimulationError(
        fmt::format(
            "the time step collapsed: the {} limit is {:.3g} s, below checks.dt_floor = {:g} of the first step's "
            "{:.3g} s (likely cause: an instability growing velocities or accelerations without bound; the "
            "state written last is the last good one)",
            dominant, limit, s_.run.dt_floor, first_limit_),
        solver_.time(), solver_.step_count());
  return limit;
}

// One coupled step landing exactly on the next scheduled time in as few equal steps as the limit
// allows (no sliver of a step), then the observers.
template <int D>
void RunLoop<D>::step_once() {
  const double T = s_.run.end_time;
  double t_next = std::min(T, static_cast<double>(k_probe_) * s_.run.probe_interval);
  t_next = std::min(t_next, static_cast<double>(k_out_) * s_.run.output_interval);
  if (next_extra_ < extra_.size()) t_next = std::min(t_next, extra_[next_extra_]);
  std::string dominant;
  const double limit = next_step_limit(dominant);
  const double remaining = t_next - solver_.time();
  const double dt_max = remaining / std::max(1.0, std::ceil(remaining / limit - 1e-9));
  step_.dt = coupling::coupled_step(solver_, s_.coupling, dt_max);
  step_.limit = step_.dt < 0.5 * limit ? "output time" : dominant;
  together([&] {
    for (auto& o : own_) o->on_step(s_, step_);
    for (auto& o : bodies_) o->on_step(s_, step_);
    for (auto& o : on_view_) o->on_step(*view_, step_);
  });
  sample(false);
}

template <int D>
bool RunLoop<D>::stop_requested(RunOutcome& out) {
  namespace fs = std::filesystem;
  if (s_.run.max_steps > 0 && solver_.step_count() >= static_cast<std::uint64_t>(s_.run.max_steps)) {
    out.error =
        fmt::format("stopped after time.max_steps = {} steps at t = {:.6g} s", s_.run.max_steps, solver_.time());
    return true;
  }
  double signal = g_signal.load();
  if (ranked_) x_->max(&signal, 1);  // mpirun passes a signal on to every rank, not at the same step
  if (const int sig = static_cast<int>(signal); sig != 0) {
    out.interrupted = true;
    out.error = fmt::format("interrupted by signal {} at t = {:.6g} s, step {}; continue with --restart {}", sig,
                            solver_.time(), solver_.step_count(), (fs::path(opt_.out_dir) / "checkpoint.h5").string());
    return true;
  }
  return false;
}

template <int D>
void RunLoop<D>::checkpoint() {
  LoopState L{
      k_out_, k_probe_, next_extra_, step_.dt, last_probe_, last_frame_, s_.run.output_interval, s_.run.probe_interval,
      {}};
  for_each_observer([&](const Observer<D>& o) {
    if (auto state = o.state(); !state.empty()) L.observers[o.name()] = std::move(state);
  });
  if (!ranked_) {
    write_checkpoint(opt_.out_dir, s_, L);
    return;
  }
  // Across ranks every rank writes its particles into the one file, rank 0 the loop's state: the
  // checkpoint of one process, which continues on any number of ranks (the lists are then built
  // afresh: round-off, not bit for bit).
  together([&] { write_checkpoint(opt_.out_dir, s_, L, x_->communicator()); });
}

template <int D>
void RunLoop<D>::maybe_checkpoint() {
  const auto steps_done = solver_.step_count() - step_at_start_;
  double due =
      (s_.run.checkpoint_steps > 0 && steps_done % static_cast<std::uint64_t>(s_.run.checkpoint_steps) == 0) ||
      (s_.run.checkpoint_wall_seconds > 0.0 &&
       std::chrono::duration<double>(Clock::now() - last_checkpoint_).count() > s_.run.checkpoint_wall_seconds);
  if (ranked_) x_->max(&due, 1);  // the ranks' clocks differ: when one is due, all are
  if (due > 0.0) {
    checkpoint();
    last_checkpoint_ = Clock::now();
  }
}

template <int D>
void RunLoop<D>::progress(bool final_line) {
  if (opt_.rank != 0) return;
  const bool tty = isatty(STDERR_FILENO) && opt_.log == nullptr;
  if (!final_line && std::chrono::duration<double>(Clock::now() - last_print_).count() <= (tty ? 0.5 : 10.0)) return;
  last_print_ = Clock::now();
  const double wall = std::chrono::duration<double>(Clock::now() - wall0_).count();
  const double t = solver_.time(), T = s_.run.end_time;
  // Across ranks rank 0's own rate times the ranks (it holds about its share: the slabs balance).
  const double rate = wall > 0 ? static_cast<double>(solver_.particle_updates() - particle_steps0_) / wall *
                                     static_cast<double>(opt_.ranks)
                               : 0.0;
  const double eta = t > 0 ? wall * (T - t) / t : std::nan("");
  const std::string krylov =
      solver_.model().implicit_viscosity
          ? fmt::format("  {} {} it/step", solver_.implicit_viscosity().symmetric() ? "CG" : "BiCGSTAB",
                        solver_.last_step_iterations())
          : "";
  const std::string pressure = solver_.model().integrator == fluid::IntegratorKind::isph
                                   ? fmt::format("  PPE {} it/step", solver_.last_pressure_solve().iterations)
                                   : "";
  const std::string line = fmt::format(
      "[{}] t = {:.5g} s / {:.5g} s ({:5.1f}%)  step {}  dt {:.3e} s ({}){}{}  {:.3g} particle-steps/s  ETA {}",
      s_.run.name, t, T, 100.0 * t / T, solver_.step_count(), step_.dt, step_.limit, krylov, pressure, rate, hms(eta));
  log_ << (tty ? "\r" + line + "   " : line) << (final_line || !tty ? "\n" : "") << std::flush;
}

template <int D>
RunOutcome RunLoop<D>::run() {
  RunOutcome out;
  typename fluid::Solver<D>::Grid grid;
  together([&] {  // an error here is every rank's (none waits in an exchange for another)
    if (opt_.rank == 0) open_output_folder();
    restore(grid);  // every rank reads the whole checkpoint, then keeps its slab
  });
  if (ranked_) {
    together([&] { x_ = split_across_ranks(s_, opt_, log_); });
    all_particles_ = static_cast<std::size_t>(std::llround(x_->sum(static_cast<double>(solver_.particles().n_real))));
  }
  start_observers();
  for (const auto& note : s_.notes) log_ << "note: " << note << "\n";
  s_.coupling.publish(solver_.particles());
  solver_.initialize(resumed_ ? std::optional(grid) : std::nullopt);
  s_.coupling.collect(solver_.particles(), true, solver_.exchange());
  particle_steps0_ = solver_.particle_updates();
  step_at_start_ = solver_.step_count();
  const SignalScope signals(opt_.handle_signals);
  eps_ = 1e-9 * std::min(s_.run.probe_interval, s_.run.end_time);
  try {
    if (!resumed_) sample(true);
    while (solver_.time() < s_.run.end_time - eps_) {
      step_once();
      if (opt_.progress) progress(false);
      if (stop_requested(out)) break;
      maybe_checkpoint();
    }
    if (out.error.empty()) out.completed = true;
    // The state the run ends in, before its forced last sample: a later --restart (with a larger
    // time.end, or after an interruption) continues the schedule as if never stopped.
    checkpoint();
    if (!out.interrupted) sample(true);
  } catch (const fluid::SimulationError& e) {
    out.failure = ExitStatus::stopped;
    out.error = fmt::format("run stopped at t = {:.6g} s, step {}: {}", e.time, e.step, e.what());
  } catch (const std::exception& e) {
    // An output that could not be written (disk full, a file gone), or anything else: stop, say
    // what, keep what was written and write the summary.
    out.failure = exit_status_of(e);
    const char* what = out.failure == ExitStatus::output_failed ? "an output could not be written"
                       : out.failure == ExitStatus::bad_input   ? "bad input"
                                                              : "internal error (please report it with the case file)";
    out.error = fmt::format("run stopped at t = {:.6g} s, step {}: {}: {}; everything written before stays",
                            solver_.time(), solver_.step_count(), what, e.what());
  }
  if (opt_.progress) progress(true);
  finish(out);
  return out;
}

template <int D>
nlohmann::json RunLoop<D>::summary(const RunOutcome& out) const {
  nlohmann::json j;
  j["case"] = s_.run.name;
  j["case_file"] = opt_.case_file;
  j["provenance"] = provenance(s_.record);
  j["status"] = status_text(out);
  if (!out.error.empty()) j["error"] = out.error;
  j["parameters"] = parameters_json(s_);
  j["notes"] = s_.notes;
  j["steps"] = out.steps;
  j["simulated_time_s"] = out.simulated_time;
  j["wall_seconds"] = out.wall_seconds;
  j["threads"] = omp_get_max_threads();                                           // per rank
  j["particles"] = all_particles_ ? all_particles_ : solver_.particles().n_real;  // of every rank
  if (ranked_) {
    const auto& c = x_->counters();
    j["ranks"] = {{"ranks", opt_.ranks},
                  {"decomposition", fmt::format("slabs along {}", "xyz"[x_->axis()])},
                  {"rank0_particles", solver_.particles().n_real},
                  {"rank0_halo_particles", solver_.particles().n_halo},
                  {"rank0_halo_bytes_sent", c.halo_bytes},
                  {"rank0_halo_messages", c.halo_messages},
                  {"rank0_migrated", c.migrated},
                  {"rebalances", c.rebalances},
                  {"rank0_exchange_seconds", c.seconds}};
  }
  if (solver_.model().open_boundary) {  // what crossed the inlet and the outlet
    const auto& L = solver_.open_boundary_ledger();
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < solver_.particles().n_real; ++i) fluid += solver_.particles().is_fluid(i) ? 1 : 0;
    j["open_boundaries"] = {{"fluid_particles_now", fluid},
                            {"entered", L.entered},
                            {"left", L.left},
                            {"created", L.created},
                            {"removed", L.removed},
                            {"mass_in_kg", L.mass_in},
                            {"mass_out_kg", L.mass_out},
                            {"list_rebuilds_for_transfers", L.transfers}};
  }
  j["particle_steps_per_second"] = out.particle_steps_per_second;
  j["pair_interactions_per_second"] =
      static_cast<double>(solver_.pair_interactions()) / std::max(out.wall_seconds, 1e-9);
  const auto& st = solver_.stage_seconds();
  j["stage_seconds"] = {{"neighbours", st.neighbours},
                        {"rates", st.rates},
                        {"integrate", st.integrate},
                        {"implicit_viscosity", st.implicit},
                        {"pressure", st.pressure}};
  if (solver_.model().implicit_viscosity)
    j["implicit_viscosity"] = {
        {"solver", solver_.implicit_viscosity().symmetric() ? "conjugate gradient" : "BiCGSTAB"},
        {"tolerance", solver_.model().implicit_tolerance},
        {"iterations_total", solver_.total_iterations()},
        {"iterations_per_step", out.steps > 0 ? static_cast<double>(solver_.total_iterations()) / out.steps : 0.0}};
  if (solver_.model().integrator == fluid::IntegratorKind::isph) {
    const auto& ps = solver_.last_pressure_solve();
    j["pressure_solve"] = {
        {"equation", "pressure Poisson (Cummins & Rudman 1999, Shao & Lo 2003 Laplacian), Adami wall pressure"},
        {"solver", "BiCGSTAB, Jacobi preconditioner"},
        {"tolerance", solver_.model().pressure_tolerance},
        {"iterations_total", solver_.total_pressure_iterations()},
        {"iterations_per_step",
         out.steps > 0 ? static_cast<double>(solver_.total_pressure_iterations()) / out.steps : 0.0},
        {"density_error_max_at_end", ps.density_error_max},
        {"density_error_mean_at_end", ps.density_error_mean},
        {"divergence_dt_max_at_end", ps.divergence_dt}};
  }
  for_each_observer([&](const Observer<D>& o) {
    if (auto part = o.summary()) j[o.name()] = *part;
  });
  if (s_.monitor)
    j["validation"] = {{"type", s_.validation->type},
                       {"reference_file", s_.validation->reference},
                       {"rows", metric_rows_json(out.metrics)},
                       {"pass", out.validation_passed()}};
  return j;
}

// The closing paragraph on the log, then each observer's line and the validation rows.
template <int D>
void RunLoop<D>::close_paragraph(const RunOutcome& out) const {
  std::string files;
  for_each_observer([&](const Observer<D>& o) { files += o.files(); });
  log_ << fmt::format(
      "\n{} {} {} steps to t = {:.6g} s in {} wall ({:.3g} particle-steps/s, {} particles: {} fluid, {} boundary, "
      "{}). Output in {}: {}probes.csv, summary.json.{}\n",
      s_.run.name,
      out.completed     ? "completed"
      : out.interrupted ? "INTERRUPTED after"
                        : "STOPPED after",
      out.steps, out.simulated_time, hms(out.wall_seconds), out.particle_steps_per_second,
      all_particles_ ? all_particles_ : solver_.particles().n_real, s_.layout.fluid_count, s_.layout.boundary_count,
      ranked_ ? fmt::format("{} ranks x {} threads", opt_.ranks, omp_get_max_threads())
              : fmt::format("{} threads", omp_get_max_threads()),
      opt_.out_dir, files, out.error.empty() ? "" : "\n" + out.error);
  for_each_observer([&](const Observer<D>& o) { o.report(log_); });
  for (const auto& m : out.metrics)
    log_ << fmt::format("  {}: {:.4g} (tolerance {:g}) vs {} -> {}\n", m.metric, m.value, m.tolerance, m.reference,
                        m.informational ? "info"
                        : m.pass        ? "pass"
                                        : "FAIL");
}

template <int D>
void RunLoop<D>::finish(RunOutcome& out) {
  out.steps = solver_.step_count();
  out.simulated_time = solver_.time();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0_).count();
  double updates = static_cast<double>(solver_.particle_updates() - particle_steps0_);
  if (ranked_) updates = x_->sum(updates);  // every rank's particles
  out.particle_steps_per_second = updates / std::max(out.wall_seconds, 1e-9);
  if (opt_.rank != 0) return;  // rank 0 reports for all
  if (view_ && view_->monitor && out.completed) out.metrics = view_->monitor->results();
  write_summary(opt_.out_dir, summary(out), out);
  close_paragraph(out);
}

}  // namespace

template <int D>
std::vector<std::string> factors_above_stable(const fluid::Model<D>& m) {
  const auto stable = fluid::measured_stable_factors(m.integrator, m.viscosity, D);
  const char* scheme = m.integrator == fluid::IntegratorKind::verlet ? "Verlet" : "symplectic";
  std::vector<std::string> out;
  if (!m.implicit_viscosity && m.viscosity != fluid::ViscosityModel::artificial && m.cfl_viscous > stable.viscous)
    out.push_back(
        fmt::format("time.cfl_viscous = {:g} is above {:g}, the largest value measured stable for the {} scheme "
                    "with explicit {} viscosity (docs/stability.md)",
                    m.cfl_viscous, stable.viscous, scheme,
                    m.viscosity == fluid::ViscosityModel::monaghan_2005 ? "central-form" : "Morris"));
  if (m.cfl_acoustic > stable.acoustic)
    out.push_back(
        fmt::format("time.cfl_acoustic = {:g} is above {:g}, the largest value measured stable for the {} scheme "
                    "(docs/stability.md)",
                    m.cfl_acoustic, stable.acoustic, scheme));
  return out;
}

ExitStatus RunOutcome::exit_status() const {
  if (interrupted) return ExitStatus::interrupted;
  if (failure != ExitStatus::success) return failure;
  if (!completed) return ExitStatus::stopped;  // time.max_steps
  if (!metrics.empty() && !validation_passed()) return ExitStatus::validation_failed;
  return ExitStatus::success;
}

bool RunOutcome::validation_passed() const {
  if (!completed || metrics.empty()) return false;
  for (const auto& m : metrics)
    if (!m.pass && !m.informational) return false;
  return true;
}

template <int D>
RunOutcome run_scene(Scene<D>& s, const RunOptions& opt, std::unique_ptr<Scene<D>> view) {
  return RunLoop<D>(s, opt, std::move(view)).run();
}

template RunOutcome run_scene<2>(Scene<2>&, const RunOptions&, std::unique_ptr<Scene<2>>);
template RunOutcome run_scene<3>(Scene<3>&, const RunOptions&, std::unique_ptr<Scene<3>>);
template std::vector<std::string> factors_above_stable<2>(const fluid::Model<2>&);
template std::vector<std::string> factors_above_stable<3>(const fluid::Model<3>&);

}  // namespace hemosph::app

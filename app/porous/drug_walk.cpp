// SPDX-License-Identifier: MIT
#include "app/porous/drug_walk.hpp"
#include "app/errors.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>

#include "app/case/vectors.hpp"
#include "app/geometry.hpp"
#include "app/output/provenance.hpp"
#include "app/output/summary_file.hpp"
#include "app/porous/advection_diffusion_1d.hpp"
#include "app/porous/drug_walk_case.hpp"
#include "app/porous/drug_walk_reference.hpp"
#include "app/scene.hpp"
#include "app/validation/reference_csv.hpp"
#include "app/validation/validation_types.hpp"
#include "bodies/porous/overlapping_grains.hpp"
#include "fluid/brownian_drug.hpp"
#include "fluid/sampled_velocity.hpp"
#include "fluid/simulation_error.hpp"

namespace hemosph::app {
namespace {

using drug_walk::make_matrix;
using drug_walk::read_walk;
using drug_walk::starts;
using drug_walk::Walk;

struct TrialResult {
  std::vector<double> below;      // per probe
  std::vector<double> msd;        // mean squared displacement per probe (for drug_walk_matrix)
  std::vector<double> var_x;      // variance of the displacement along x per probe (taylor_dispersion)
  std::size_t inside_grains = 0;  // particles found inside a grain at any probe
  std::uint64_t blocked = 0, moves = 0;
  double porosity = 1.0;
  std::size_t grains = 0;
  std::vector<double> start_height;  // each particle's start along the depth axis
};

template <int D>
class DrugWalkRun {
 public:
  DrugWalkRun(const CaseReader& r, const std::string& out_dir, std::ostream& log)
      : r_(r), w_(read_walk<D>(r)), out_(out_dir), log_(log) {}

  RunOutcome run() {
    RunOutcome o;
    const auto t0 = std::chrono::steady_clock::now();
    std::filesystem::create_directories(out_);
    if (!w_.flow_case.empty()) make_flow();  // first: its speed can shorten the step
    const std::size_t probes = static_cast<std::size_t>(std::llround(w_.end / w_.probe));
    const std::size_t per_probe = static_cast<std::size_t>(std::llround(w_.probe / w_.dt));
    const std::size_t per_output = static_cast<std::size_t>(std::llround(w_.interval / w_.probe));
    log_ << fmt::format(
        "drug particles: {} x {} trials, D = {:.3g} m^2/s{}, drift {:.3g} m/s{}, step {:.3g} s ({:.3g} m rms)\n",
        w_.count, w_.trials, w_.diffusivity,
        w_.tortuosity != 1.0
            ? fmt::format(" (in the medium's pores D / {:g} = {:.3g} m^2/s)", w_.tortuosity, w_.pore_diffusivity())
            : "",
        w_.drift.norm(),
        w_.force_drift > 0
            ? fmt::format(" (force: {:.3g} m/s for {:.3g} molecules per particle)", w_.force_drift, w_.molecules)
            : "",
        w_.dt, std::sqrt(2.0 * w_.pore_diffusivity() * w_.dt));
    std::ofstream snap((std::filesystem::path(out_) / "drug_particles.csv").string());
    snap << "# trial 1: drug particle positions at every output time\ntime_s,particle";
    for (int a = 0; a < D; ++a)
      snap << ","
           << "xyz"[a] << "_m";
    snap << "\n";
    const auto scaled = [this](const fluid::Vec<D>& x) -> fluid::Vec<D> { return w_.velocity_factor() * (*flow_)(x); };
    for (int trial = 0; trial < w_.trials; ++trial) {
      TrialResult tr;
      if (flow_ && flow_grains_) {  // the flow case's own matrix: the grains its fluid went around
        tr.grains = flow_grains_->centres().size();
        tr.porosity = flow_grains_->sampled_porosity(200000, 77 + static_cast<std::uint64_t>(trial));
        if (trial == 0) write_matrix(*flow_grains_);
        walk(*flow_grains_, trial, tr, probes, per_probe, per_output, snap, scaled);
      } else if (flow_) {
        walk(fluid::NoGrains<D>{}, trial, tr, probes, per_probe, per_output, snap, scaled);
      } else if (w_.has_matrix) {
        const auto grains = make_matrix<D>(w_, trial);
        tr.grains = grains.centres().size();
        tr.porosity = grains.sampled_porosity(200000, 77 + static_cast<std::uint64_t>(trial));
        if (trial == 0) write_matrix(grains);
        walk(grains, trial, tr, probes, per_probe, per_output, snap, fluid::NoFlow<D>{});
      } else {
        walk(fluid::NoGrains<D>{}, trial, tr, probes, per_probe, per_output, snap, fluid::NoFlow<D>{});
      }
      results_.push_back(std::move(tr));
    }
    write_crossing(probes);
    o.steps = static_cast<std::uint64_t>(probes * per_probe) * static_cast<std::uint64_t>(w_.trials);
    o.simulated_time = w_.end;
    o.completed = true;
    o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r_.has("validation")) validate(o, probes);
    for (const auto& m : o.metrics)
      log_ << fmt::format("  {}: {:.4g} vs {} -> {}\n", m.metric, m.value, m.reference,
                          m.informational ? "info"
                          : m.pass        ? "pass"
                                          : "FAIL");
    log_ << fmt::format("  {:.1f} s wall; drug_crossing.csv, drug_particles.csv, summary.json in {}\n", o.wall_seconds,
                        out_);
    summarise(o, probes);
    return o;
  }

 private:
  // Runs the flow case to its end (the same fluid solver as any case) and freezes its velocity on
  // a grid at half its particle spacing; the domains must agree.
  void make_flow() {
    const CaseReader fr(w_.flow_case);
    auto scene = build_scene<D>(fr);
    const auto& dom = scene->solver->domain();  // read_walk checked it is this case's
    RunOptions opt;
    opt.out_dir = (std::filesystem::path(out_) / "flow").string();
    opt.case_file = w_.flow_case;
    opt.progress = false;
    opt.log = &log_;
    log_ << fmt::format("flow: running {} to t = {:g} s (output in {})\n", w_.flow_case, scene->run.end_time,
                        opt.out_dir);
    const RunOutcome o = run_scene<D>(*scene, opt);
    if (!o.completed) {  // the flow run's own failure, with its class
      const std::string why = "the flow case " + w_.flow_case + " stopped: " + o.error;
      if (o.failure == ExitStatus::output_failed) throw OutputError(why);
      if (o.failure == ExitStatus::bad_input) throw InputError(why);
      throw fluid::SimulationError(why, o.simulated_time, o.steps);
    }
    const auto& m = scene->solver->model();
    const auto& p = scene->solver->particles();
    // The flow case's matrix grains (read_flow allowed only a porous_matrix: grains of one radius):
    // the drug particles reflect off them and sample the flow in the pores only.
    std::function<bool(const fluid::Vec<D>&)> solid;
    if (const auto& discs = scene->fixed_discs; !discs.empty()) {
      std::vector<fluid::Vec<D>> centres;
      for (const auto& [c, R] : discs) centres.push_back(c);
      flow_grains_.emplace(dom.lo, dom.hi, dom.periodic, discs.front().second, std::move(centres));
      solid = [g = &*flow_grains_](const fluid::Vec<D>& x) { return g->find(x) >= 0; };
    }
    flow_.emplace(p, dom, m.kernel, m.h, 0.5 * m.dp, solid);
    fluid::Vec<D> flux = fluid::Vec<D>::Zero();
    double volume = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) flux += p.mass[i] / p.density[i] * p.velocity[i], volume += p.mass[i] / p.density[i];
    mean_velocity_ = w_.velocity_factor() * flux / volume;  // in a continuum medium: the pore liquid's
    for (std::size_t i = 0; i < p.n_real; ++i)              // how far the frozen flow is from a uniform one
      if (p.is_fluid(i))
        flow_nonuniformity_ =
            std::max(flow_nonuniformity_, (w_.velocity_factor() * p.velocity[i] - mean_velocity_).norm() /
                                              std::max(mean_velocity_.norm(), 1e-300));
    mean_flow_ = mean_velocity_[0];
    // The step: no longer than what moves a particle by its step length at the flow's peak speed.
    double peak = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) peak = std::max(peak, w_.velocity_factor() * p.velocity[i].norm());
    if (peak * w_.dt > w_.step_length) w_.dt = w_.probe / std::ceil(w_.probe * peak / w_.step_length);
    log_ << fmt::format(
        "flow: frozen at t = {:g} s{}, mean {} ({:.4g}) m/s{} ({} steps, {:.1f} s wall)\n", scene->solver->time(),
        w_.flow_scale != 1.0 ? fmt::format(" and scaled by {:g}", w_.flow_scale) : "",
        w_.flow_porosity < 1.0
            ? fmt::format("pore velocity of the drug (the Darcy velocity over the porosity {:g})", w_.flow_porosity)
            : "fluid velocity",
        fmt::join(mean_velocity_.data(), mean_velocity_.data() + D, ", "),
        flow_grains_ ? fmt::format(", {} grains of its porous matrix", flow_grains_->centres().size()) : "", o.steps,
        o.wall_seconds);
  }

  template <class Grains, class Flow>
  void walk(const Grains& grains, int trial, TrialResult& tr, std::size_t probes, std::size_t per_probe,
            std::size_t per_output, std::ofstream& snap, const Flow& flow) {
    auto x0 = starts<D>(w_, grains, trial);
    for (const auto& x : x0) tr.start_height.push_back(x[D - 1]);
    fluid::BrownianDrug<D> drug(x0, w_.pore_diffusivity(), w_.drift, w_.box,
                                w_.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(trial));
    auto record = [&](std::size_t p) {
      const auto& x = drug.positions();
      std::size_t below = 0, inside = 0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i][D - 1] < w_.plane) ++below;
        if (grains.find(x[i]) >= 0) ++inside;
      }
      tr.below.push_back(static_cast<double>(below));
      tr.msd.push_back(drug.mean_squared_displacement());
      tr.var_x.push_back(drug.displacement_variance(0));
      tr.inside_grains = std::max(tr.inside_grains, inside);
      if (trial == 0 && p % per_output == 0) {
        const double t = static_cast<double>(p) * w_.probe;
        for (std::size_t i = 0; i < x.size(); ++i) {
          snap << fmt::format("{:.6g},{}", t, i);
          for (int a = 0; a < D; ++a) snap << fmt::format(",{:.6g}", x[i][a]);
          snap << "\n";
        }
      }
    };
    record(0);
    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    for (std::size_t p = 1; p <= probes; ++p) {
      for (std::size_t s = 0; s < per_probe; ++s) drug.advance(w_.dt, grains, flow);
      record(p);
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() > 10.0 || p == probes) {
        last = now;
        const double spent = std::chrono::duration<double>(now - t0).count();
        log_ << fmt::format(
            "  trial {}/{}: t = {:.4g} s of {:.4g} s, {:.0f} below the plane ({:.1f} s wall, {:.0f} s left)\n",
            trial + 1, w_.trials, static_cast<double>(p) * w_.probe, w_.end, tr.below.back(), spent,
            spent * static_cast<double>(probes - p) / static_cast<double>(p));
        log_.flush();
      }
    }
    tr.blocked = drug.blocked_moves();
    tr.moves = drug.steps() * w_.count;
  }

  void write_matrix(const bodies::OverlappingGrains<D>& g) {
    std::ofstream m((std::filesystem::path(out_) / "matrix.csv").string());
    m << fmt::format("# trial 1: {} overlapping grains of radius {:.6g} m (target porosity {:g})\n", g.centres().size(),
                     g.radius(), w_.porosity);
    m << (D == 2 ? "x_m,y_m\n" : "x_m,y_m,z_m\n");
    for (const auto& c : g.centres()) {
      for (int a = 0; a < D; ++a) m << (a ? "," : "") << fmt::format("{:.6g}", c[a]);
      m << "\n";
    }
  }

  double mean_at(std::size_t p) const {
    double s = 0.0;
    for (const auto& t : results_) s += t.below[p];
    return s / static_cast<double>(results_.size());
  }
  double sd_at(std::size_t p) const {
    if (results_.size() < 2) return 0.0;
    const double m = mean_at(p);
    double s = 0.0;
    for (const auto& t : results_) s += (t.below[p] - m) * (t.below[p] - m);
    return std::sqrt(s / static_cast<double>(results_.size() - 1));
  }
  double concentration(double count) const {
    return count / static_cast<double>(w_.count) * *w_.dose / w_.volume_below;
  }

  void write_crossing(std::size_t probes) {
    std::ofstream c((std::filesystem::path(out_) / "drug_crossing.csv").string());
    c << fmt::format("# drug particles below the plane {} = {:.6g} m; {} particles per trial, {} trials{}\n",
                     D == 2 ? "y" : "z", w_.plane, w_.count, w_.trials,
                     w_.dose ? fmt::format("; concentration = fraction x {:.4g} mol / {:.4g} m^3{}", *w_.dose,
                                           w_.volume_below, w_.per_metre ? " (2D: per metre of thickness)" : "")
                             : "");
    c << "time_s";
    for (int k = 0; k < w_.trials; ++k) c << ",below_trial_" << k + 1;
    c << ",mean_below,sd_below,mean_fraction,sd_fraction"
      << (w_.dose ? ",mean_concentration_mol_m3,sd_concentration_mol_m3" : "") << "\n";
    const double n = static_cast<double>(w_.count);
    for (std::size_t p = 0; p <= probes; ++p) {
      c << fmt::format("{:.6g}", static_cast<double>(p) * w_.probe);
      for (const auto& t : results_) c << fmt::format(",{:.0f}", t.below[p]);
      const double m = mean_at(p), s = sd_at(p);
      c << fmt::format(",{:.6g},{:.6g},{:.6g},{:.6g}", m, s, m / n, s / n);
      if (w_.dose) c << fmt::format(",{:.6g},{:.6g}", concentration(m), concentration(s));
      c << "\n";
    }
    if (!c) throw OutputError("cannot write drug_crossing.csv in " + out_);
  }

  std::size_t probe_at(double t) const {
    return static_cast<std::size_t>(std::llround(std::clamp(t, 0.0, w_.end) / w_.probe));
  }

  void validate(RunOutcome& o, std::size_t probes);
  void validate_erfc(RunOutcome& o, std::size_t probes);
  void validate_matrix(RunOutcome& o, std::size_t probes);
  void validate_taylor(RunOutcome& o, std::size_t probes);
  void validate_microneedle(RunOutcome& o, std::size_t probes);
  void diffusion_rows(RunOutcome& o, std::size_t probes);
  void continuum_rows(RunOutcome& o);

  void summarise(RunOutcome& o, std::size_t probes) {
    nlohmann::json j;
    j["case"] = r_.case_name();
    j["case_file"] = r_.file();
    j["provenance"] = provenance(record_of(r_));
    j["experiment"] = "drug_walk";
    j["particles_per_trial"] = w_.count;
    j["trials"] = w_.trials;
    j["time_step_s"] = w_.dt;
    j["drift_m_per_s"] = w_.drift.norm();
    if (w_.force_drift > 0) j["drift_from_force_m_per_s"] = w_.force_drift, j["molecules_per_particle"] = w_.molecules;
    j["depth_plane_m"] = w_.plane;
    j["domain_min_m"] = std::vector<double>(w_.box.lo.data(), w_.box.lo.data() + D);
    j["domain_max_m"] = std::vector<double>(w_.box.hi.data(), w_.box.hi.data() + D);
    const double n = static_cast<double>(w_.count);
    j["final_fraction_below_mean"] = mean_at(probes) / n;
    j["final_fraction_below_sd"] = sd_at(probes) / n;
    if (w_.dose) {
      j["final_concentration_below_mol_m3"] = concentration(mean_at(probes));
      j["concentration_per_fraction_mol_m3"] = concentration(static_cast<double>(w_.count));
      if (w_.effective) {
        j["effective_concentration_mol_m3"] = *w_.effective;
        std::optional<double> reached;
        for (std::size_t p = 0; p <= probes && !reached; ++p)
          if (concentration(mean_at(p)) >= *w_.effective) reached = static_cast<double>(p) * w_.probe;
        j["effective_concentration_reached_s"] = reached ? nlohmann::json(*reached) : nlohmann::json(nullptr);
      }
    }
    if (w_.has_matrix) {
      nlohmann::json por = nlohmann::json::array(), gr = nlohmann::json::array();
      for (const auto& t : results_) por.push_back(t.porosity), gr.push_back(t.grains);
      j["matrix_porosity_sampled"] = por;
      j["matrix_grains"] = gr;
    }
    if (flow_) {
      j["flow_case"] = w_.flow_case;
      j["flow_scale"] = w_.flow_scale;
      j["drug_mean_velocity_m_per_s"] = std::vector<double>(mean_velocity_.data(), mean_velocity_.data() + D);
      if (w_.flow_porosity < 1.0)
        j["continuum_medium"] = {{"porosity", w_.flow_porosity},
                                 {"tortuosity_factor", w_.tortuosity},
                                 {"pore_diffusivity_m2_per_s", w_.pore_diffusivity()}};
    }
    std::uint64_t blocked = 0, moves = 0;
    for (const auto& t : results_) blocked += t.blocked, moves += t.moves;
    j["blocked_move_fraction"] = moves ? static_cast<double>(blocked) / static_cast<double>(moves) : 0.0;
    j["wall_seconds"] = o.wall_seconds;
    j["status"] = status_text(o);
    j["validation"] = metric_rows_json(o.metrics);
    write_summary(out_, j, o);
  }

  const CaseReader& r_;
  Walk<D> w_;
  std::string out_;
  std::ostream& log_;
  std::vector<TrialResult> results_;
  std::optional<fluid::SampledVelocity<D>> flow_;
  std::optional<bodies::OverlappingGrains<D>> flow_grains_;  // the flow case's porous matrix, if it has one
  fluid::Vec<D> mean_velocity_ = fluid::Vec<D>::Zero();      // of the flow case's fluid (interstitial)
  double mean_flow_ = 0.0;                                   // its x component
  double flow_nonuniformity_ = 0.0;  // largest |v - mean| / |mean| over the flow's fluid particles
};

template <int D>
void DrugWalkRun<D>::validate(RunOutcome& o, std::size_t probes) {
  const std::string type = r_.choice("validation.type");
  if (type == "drug_walk_erfc") return validate_erfc(o, probes);
  if (type == "drug_walk_matrix") return validate_matrix(o, probes);
  if (type == "taylor_dispersion") return validate_taylor(o, probes);
  if (type == "microneedle") return validate_microneedle(o, probes);
  r_.fail("validation.type",
          "a drug_particles case validates as drug_walk_erfc, drug_walk_matrix, taylor_dispersion or microneedle");
}

template <int D>
void DrugWalkRun<D>::validate_erfc(RunOutcome& o, std::size_t probes) {
  const double n_all = static_cast<double>(w_.count) * w_.trials;
  if (w_.has_matrix || w_.needle || w_.drift.norm() > 0.0)
    r_.fail("validation.type", "drug_walk_erfc is a slab (drug_particles.region) diffusing without grains or drift");
  // Every output time: the fraction below the plane against the exact solution; tolerance 4
  // binomial standard deviations of the fraction of n_all independent particles (a false alarm
  // about once in 16 000 rows).
  const std::size_t per_output = static_cast<std::size_t>(std::llround(w_.interval / w_.probe));
  for (std::size_t p = per_output; p <= probes; p += per_output) {
    const double t = static_cast<double>(p) * w_.probe;
    const double exact = slab_fraction_below(w_.region_lo[D - 1], w_.region_hi[D - 1], w_.box.lo[D - 1],
                                             w_.box.hi[D - 1], w_.plane, w_.diffusivity * t);
    const double measured = mean_at(p) / static_cast<double>(w_.count);
    const double sigma = std::sqrt(std::max(exact * (1.0 - exact), 1.0 / n_all) / n_all);
    o.metrics.push_back({fmt::format("fraction below the plane at {:.3g} s", t), measured,
                         fmt::format("exact {:.4f} (erfc + wall images)", exact), 4.0 * sigma,
                         std::abs(measured - exact) <= 4.0 * sigma});
  }
}

template <int D>
void DrugWalkRun<D>::validate_matrix(RunOutcome& o, std::size_t probes) {
  const double n_all = static_cast<double>(w_.count) * w_.trials;
  if (!w_.has_matrix) r_.fail("validation.type", "drug_walk_matrix needs drug_particles.matrix");
  for (int a = 0; a < D; ++a)
    if (!w_.box.periodic[static_cast<std::size_t>(a)] && a < D - 1)
      r_.fail("domain.periodic",
              "drug_walk_matrix measures diffusion in an unbounded matrix: make the lateral axes periodic");
  // The long-time slope of the mean squared displacement over the second half of the run,
  // D_pore = d MSD / dt / (2 dim), times the porosity: the medium's effective diffusivity
  // (Fick's flux per total area). Hashin & Shtrikman's (1962) upper bound (Maxwell's formula for
  // insulating grains) holds for every isotropic medium at that porosity.
  double msd_end = 0.0, msd_half = 0.0, eps = 0.0;
  const std::size_t half = probes / 2;
  for (const auto& t : results_) msd_end += t.msd[probes], msd_half += t.msd[half], eps += t.porosity;
  msd_end /= results_.size(), msd_half /= results_.size(), eps /= results_.size();
  const double span = static_cast<double>(probes - half) * w_.probe;
  const double d_pore = (msd_end - msd_half) / (2.0 * D * span) / w_.diffusivity;
  const double f = 1.0 - eps;
  const double bound = D == 2 ? (1.0 - f) / (1.0 + f) : 2.0 * (1.0 - f) / (2.0 + f);
  const double d_eff = eps * d_pore;
  // Statistical error of the slope: the MSD of n_all particles has relative SD ~ sqrt(2 / (dim
  // n_all)); the difference of two such estimates roughly doubles it. Three of them.
  const double noise = 3.0 * 2.0 * std::sqrt(2.0 / (D * n_all)) * msd_end / (msd_end - msd_half) * d_eff;
  o.metrics.push_back({"effective diffusivity D_e / D (porosity x pore value)", d_eff,
                       fmt::format("Hashin-Shtrikman bound {:.4f} at porosity {:.3f}", bound, eps), noise,
                       d_eff <= bound + noise && d_eff > 0.0});
  MetricRow tort{"tortuosity factor D / D_pore", 1.0 / d_pore, "reported (pore-space diffusion slowed by the grains)",
                 0.0, true};
  tort.informational = true;
  o.metrics.push_back(tort);
  std::size_t inside = 0;
  for (const auto& t : results_) inside = std::max(inside, t.inside_grains);
  o.metrics.push_back({"drug particles inside a grain (largest count at a probe)", static_cast<double>(inside), "none",
                       0.0, inside == 0});
  o.metrics.push_back({"matrix porosity (sampled) - target", eps - w_.porosity,
                       fmt::format("target {:.3f}", w_.porosity), 0.02, std::abs(eps - w_.porosity) <= 0.02});
}

template <int D>
void DrugWalkRun<D>::validate_taylor(RunOutcome& o, std::size_t probes) {
  const double n_all = static_cast<double>(w_.count) * w_.trials;
  if (!flow_ || w_.has_matrix || w_.needle)
    r_.fail("validation.type",
            "taylor_dispersion needs drug_particles.flow (a channel flow along x) and a start region");
  // Taylor-Aris dispersion in plane Poiseuille flow between walls at y = +-h: the axial spread
  // grows at D_eff = D [1 + (2/105) Pe^2], Pe = U h / D with U the mean velocity (Wooding 1960,
  // J. Fluid Mech. 7:501; Aris 1956), once t >> h^2 / D (the slowest cross-channel mode decays
  // on 4 h^2 / (pi^2 D)). Measured: the slope of the variance of the axial displacement between a
  // third of the run and its end.
  const double h = 0.5 * (w_.box.hi[1] - w_.box.lo[1]);
  const double pe = mean_flow_ * h / w_.diffusivity;
  const double exact = 1.0 + 2.0 / 105.0 * pe * pe;
  const std::size_t first = probes / 3;
  const double t1 = static_cast<double>(first) * w_.probe, t2 = static_cast<double>(probes) * w_.probe;
  double v1 = 0.0, v2 = 0.0;
  for (const auto& t : results_) v1 += t.var_x[first], v2 += t.var_x[probes];
  v1 /= results_.size(), v2 /= results_.size();
  const double measured = (v2 - v1) / (2.0 * (t2 - t1)) / w_.diffusivity;
  const double settle = t1 * w_.diffusivity / (h * h);
  if (settle < 1.0)
    r_.fail("time.end",
            fmt::format("a third of the run is {:.2g} h^2/D: run at least 3 h^2/D = {:.3g} s for Taylor's regime",
                        settle, 3.0 * h * h / w_.diffusivity));
  // Statistics: a variance of n_all particles has relative SD sqrt(2 / n_all); the slope's is
  // that times v2 / (v2 - v1) (the two estimates are correlated, this bounds it); 4 of them.
  const double noise = 4.0 * std::sqrt(2.0 / n_all) * v2 / (v2 - v1);
  const double e = std::abs(measured / exact - 1.0);
  const double tol = std::max(w_.tolerance, noise);
  o.metrics.push_back({fmt::format("D_eff / D, Pe = U h / D = {:.3g}", pe), measured,
                       fmt::format("Taylor-Aris 1 + 2 Pe^2/105 = {:.4g}", exact), tol * exact, e <= tol});
  MetricRow m{"mean flow velocity (m/s) from the fluid case", mean_flow_, "the SPH channel flow, frozen", 0.0, true};
  m.informational = true;
  o.metrics.push_back(m);
}

// What the physics fixes (issue 24 item 8): without grains or drift the depth of every particle is
// a 1D diffusion between the reflecting skin surface and the domain's bottom, so the expected
// fraction below the plane is the mean of the image solution over the particles' actual start
// heights; the measured fraction must lie within 4 binomial standard deviations of it (n = particles
// x trials). With grains the walk can only be slower across the plane: the fraction must not exceed
// the diffusion-only value by more than that.
template <int D>
void DrugWalkRun<D>::diffusion_rows(RunOutcome& o, std::size_t probes) {
  if (w_.drift.norm() > 0.0) return;
  const double n_all = static_cast<double>(w_.count) * w_.trials;
  const std::size_t per_output = static_cast<std::size_t>(std::llround(w_.interval / w_.probe));
  for (std::size_t p = per_output; p <= probes; p += per_output) {
    const double t = static_cast<double>(p) * w_.probe;
    double expected = 0.0;
    for (const auto& tr : results_)
      for (double y0 : tr.start_height)
        expected += point_fraction_below(y0, w_.box.lo[D - 1], w_.box.hi[D - 1], w_.plane, w_.diffusivity * t);
    expected /= n_all;
    const double measured = mean_at(p) / static_cast<double>(w_.count);
    const double sigma = std::sqrt(std::max(expected * (1.0 - expected), 1.0 / n_all) / n_all);
    if (w_.has_matrix)
      o.metrics.push_back({fmt::format("fraction below the plane at {:.3g} s, not above diffusion without grains", t),
                           measured, fmt::format("at most {:.4f} (erfc + images, no grains)", expected), 4.0 * sigma,
                           measured <= expected + 4.0 * sigma});
    else
      o.metrics.push_back({fmt::format("fraction below the plane at {:.3g} s, diffusion only", t), measured,
                           fmt::format("exact {:.4f} (erfc + images)", expected), 4.0 * sigma,
                           std::abs(measured - expected) <= 4.0 * sigma});
  }
}

template <int D>
void DrugWalkRun<D>::validate_microneedle(RunOutcome& o, std::size_t probes) {
  std::size_t inside = 0;
  double eps = 0.0;
  for (const auto& t : results_) inside = std::max(inside, t.inside_grains), eps += t.porosity;
  eps /= results_.size();
  if (w_.has_matrix || flow_grains_)  // (without grains the row could not fail)
    o.metrics.push_back({"drug particles inside a grain (largest count at a probe)", static_cast<double>(inside),
                         "none", 0.0, inside == 0});
  if (flow_) {
    // Carried by the flow: the Peclet number of the transport from the start to the plane,
    // Pe = v L / D with v the fluid's mean (interstitial) speed and L the start's mean height above
    // the plane. The diffusion-only rows do not apply.
    double height = 0.0;
    std::size_t n = 0;
    for (const auto& t : results_)
      for (double y0 : t.start_height) height += y0 - w_.plane, ++n;
    height /= static_cast<double>(std::max<std::size_t>(n, 1));
    MetricRow pe{"Peclet number v L / D of the flow from the start to the plane",
                 mean_velocity_.norm() * height / w_.diffusivity,
                 fmt::format("v = {:.3g} m/s (the fluid's mean), L = {:.3g} m", mean_velocity_.norm(), height), 0.0,
                 true};
    pe.informational = true;
    o.metrics.push_back(pe);
    if (w_.flow_porosity < 1.0) continuum_rows(o);
    if (flow_grains_) {
      MetricRow e{"porosity of the flow case's matrix over the walk's domain (sampled)", eps,
                  fmt::format("{} grains", flow_grains_->centres().size()), 0.0, true};
      e.informational = true;
      o.metrics.push_back(e);
    }
  } else {
    diffusion_rows(o, probes);
  }
  if (w_.has_matrix)
    o.metrics.push_back({"matrix porosity (sampled) - target", eps - w_.porosity,
                         fmt::format("target {:.3f}", w_.porosity), 0.02, std::abs(eps - w_.porosity) <= 0.02});
  // The study's figures (reported next to ours, no pass criterion: see docs/porous.md for why
  // they differ).
  if (r_.has("validation.reference")) {
    const auto path =
        (std::filesystem::path(r_.directory()) / r_.text("validation.reference")).lexically_normal().string();
    if (!file_exists(path)) r_.fail("validation.reference", "file not found: " + path);
    for (const auto& row : read_reference_csv(path)) {
      if (row.size() < 4)
        r_.fail("validation.reference",
                fmt::format("{}:{}: expected dimension,time_s,fraction_below,source", path, row.line));
      if (row.number(0) != D) continue;
      const double t = row.number(1), study = row.number(2);
      if (t > w_.end * (1.0 + 1e-9)) continue;
      const std::size_t p = probe_at(t);
      MetricRow m{fmt::format("fraction below the plane at {:.0f} s (mean of {})", t, w_.trials), mean_at(p) / w_.count,
                  fmt::format("study {:.3f} ({}); ours sd {:.3f}", study, row.text(3), sd_at(p) / w_.count), 0.0, true};
      m.informational = true;
      o.metrics.push_back(m);
    }
  }
  if (w_.dose && w_.effective) {
    MetricRow m{"concentration below the plane at the end (mol/m^3)", concentration(mean_at(probes)),
                fmt::format("minimum effective {:.4g}", *w_.effective), 0.0, true};
    m.informational = true;
    o.metrics.push_back(m);
  }
}

// Riding a uniform flow through a continuum medium, the walk is the volume-averaged transport
// equation's particle form: its fraction below the plane against that equation in one dimension
// (advection_diffusion_1d.hpp) at three times, within 4 binomial standard deviations of the
// count x trials independent particles (+ 0.005 for the walk's finite step at the reflecting ends).
// Only where the frozen flow is uniform (within 1 %) and along the depth axis.
template <int D>
void DrugWalkRun<D>::continuum_rows(RunOutcome& o) {
  const double v = mean_velocity_[D - 1];
  if (flow_nonuniformity_ > 0.01 || std::abs(v) < 0.999 * mean_velocity_.norm() || w_.needle) return;
  drug_walk::AdvectionDiffusion1D ref(w_.box.lo[D - 1], w_.box.hi[D - 1], w_.region_lo[D - 1], w_.region_hi[D - 1], v,
                                      w_.pore_diffusivity());
  const double n = static_cast<double>(w_.count) * static_cast<double>(w_.trials);
  for (int k = 1; k <= 3; ++k) {
    const double t = w_.end * k / 3.0;
    ref.advance_to(t, w_.end / 3000.0);
    const double expected = ref.fraction_below(w_.plane), got = mean_at(probe_at(t)) / w_.count;
    const double tol = 4.0 * std::sqrt(std::max(expected * (1.0 - expected), 1.0 / n) / n) + 0.005;
    o.metrics.push_back(
        {fmt::format("fraction below the plane at {:.3g} s - the 1D volume-averaged equation", t), got - expected,
         fmt::format("{:.4f} (v = {:.3g} m/s, D_p = {:.3g} m^2/s; finite volumes)", expected, v, w_.pore_diffusivity()),
         tol, std::abs(got - expected) <= tol});
  }
}

}  // namespace

std::vector<ValidationType> drug_walk_validation_types() {
  return {{"drug_walk_erfc", "drug_walk", "drug particles diffusing from a slab against erfc with wall images"},
          {"drug_walk_matrix", "drug_walk",
           "drug particles through a grain matrix: effective diffusivity under the Hashin-Shtrikman bound"},
          {"taylor_dispersion", "drug_walk",
           "drug particles carried by an SPH channel flow against Taylor-Aris dispersion"},
          {"microneedle", "drug_walk",
           "the microneedle study: drug crossing the depth plane, next to the dissertation's figures"}};
}

RunOutcome run_drug_walk(const CaseReader& reader, const std::string& out_dir, std::ostream& log) {
  return with_dimension(reader.dimension(), [&]<int D>() { return DrugWalkRun<D>(reader, out_dir, log).run(); });
}

}  // namespace hemosph::app

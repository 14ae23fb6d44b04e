// SPDX-License-Identifier: MIT
// The observers of a scene's run, and the adapters that make the output writers and the
// validation monitor observers. The order is the order they act in after a step.
#include <fmt/format.h>

#include <filesystem>

#include "app/cells/cell_inflow.hpp"
#include "app/observers/blow_up_checks.hpp"
#include "app/observers/flow_rate_controller.hpp"
#include "app/observers/observer.hpp"
#include "app/output/cell_flow_probe.hpp"
#include "app/output/drug_crossing_probe.hpp"
#include "app/output/probe_writer.hpp"
#include "app/output/provenance.hpp"
#include "app/output/snapshot_writer.hpp"
#include "app/output/suspension_probe.hpp"
#include "app/output/vessel_probe.hpp"
#include "app/validation/monitor.hpp"
#include "fluid/decomposition/mpi_slabs.hpp"

namespace hemosph::app {
namespace {

template <int D>
class Probes final : public Observer<D> {
 public:
  Probes(const std::string& dir, const Scene<D>& s, const Resume& r)
      : writer_((std::filesystem::path(dir) / "probes.csv").string(), s, r.last_probe) {}
  std::string name() const override { return "probes"; }
  void on_sample(Scene<D>& s, const StepInfo& step) override { writer_.write(s, step.dt, step.limit); }

 private:
  ProbeWriter<D> writer_;
};

// vessel.csv at probe times, wall_profile.csv at frame times; the running peak wall pressure and
// the last flow rate are its state.
template <int D>
class Vessel final : public Observer<D> {
 public:
  Vessel(const std::string& dir, const Scene<D>& s, const Resume& r)
      : probe_(dir, s, s.run.axial_bins, s.run.reference_pressure, r.last_probe, r.last_frame),
        relative_(!s.run.reference_pressure) {}
  std::string name() const override { return "vessel"; }
  void on_sample(Scene<D>& s, const StepInfo&) override { probe_.write_series(s); }
  void on_frame(Scene<D>& s) override { probe_.write_profile(s); }
  std::vector<double> state() const override {
    const auto& pk = probe_.peak();
    return {pk.pressure, pk.x, pk.t, probe_.mean_flow_rate()};
  }
  void restore(const std::vector<double>& v) override { probe_.restore({v.at(0), v.at(1), v.at(2)}, v.at(3)); }
  std::optional<nlohmann::json> summary() const override {
    const auto& pk = probe_.peak();
    return nlohmann::json{{"peak_wall_pressure_Pa", pk.pressure},
                          {"peak_wall_pressure_x_m", pk.x},
                          {"peak_wall_pressure_t_s", pk.t},
                          {"flow_rate_last", probe_.mean_flow_rate()},
                          {"pressure_reference", relative_ ? "relative (WCSPH)" : "outlet bin"}};
  }
  void report(std::ostream& log) const override {
    log << fmt::format(
        "  peak wall pressure {:.6g} Pa at x = {:.4g} m, t = {:.4g} s; vessel.csv and wall_profile.csv written\n",
        probe_.peak().pressure, probe_.peak().x, probe_.peak().t);
  }

 private:
  VesselProbe<D> probe_;
  bool relative_;
};

template <int D>
class DrugCrossing final : public Observer<D> {
 public:
  DrugCrossing(const std::string& dir, const Scene<D>& s, const Resume& r)
      : probe_(dir, s, r.last_probe), plane_(*s.solute->depth_plane), count_(s.solute->drug_count) {}
  std::string name() const override { return "drug_crossing"; }
  void on_sample(Scene<D>& s, const StepInfo&) override { probe_.write(s); }
  std::optional<nlohmann::json> summary() const override {
    nlohmann::json j = {{"depth_plane_m", plane_},
                        {"drug_particles", count_},
                        {"below_at_end", probe_.last_below()},
                        {"fraction_below_at_end", probe_.last_fraction()}};
    if (auto t = probe_.effective_reached()) j["effective_concentration_reached_s"] = *t;
    return j;
  }

 private:
  DrugCrossingProbe<D> probe_;
  double plane_;
  std::size_t count_;
};

// cells.csv (and cell_traffic.csv) at probe times, the membranes (cells.h5) at frame times.
class Cells final : public Observer<3> {
 public:
  Cells(const std::string& dir, const Scene<3>& s, const Resume& r)
      : probe_(dir, s, s.run.snapshots, r.last_probe, r.last_frame), count_(s.cells->start_x.size()) {}
  std::string name() const override { return "cells"; }
  void on_sample(Scene<3>& s, const StepInfo&) override { probe_.write(s); }
  void on_frame(Scene<3>& s) override { probe_.write_surfaces(s.solver->time()); }
  std::optional<nlohmann::json> summary() const override {
    nlohmann::json j = {{"count", count_}, {"mean_deformation_index_at_end", probe_.mean_deformation_index()}};
    if (probe_.has_throat()) {
      j["passed_throat"] = probe_.passed_throat();
      const auto& [n, mean, m2] = probe_.congestion();
      if (n > 0) j["congestion_index"] = {{"mean", mean}, {"sd", n > 1 ? std::sqrt(m2 / (n - 1)) : 0.0}, {"probes", n}};
    }
    return j;
  }
  std::vector<double> state() const override {
    const auto& c = probe_.congestion();
    return {c[0], c[1], c[2]};
  }
  void restore(const std::vector<double>& v) override { probe_.restore_congestion({v.at(0), v.at(1), v.at(2)}); }

 private:
  CellFlowProbe probe_;
  std::size_t count_;
};

// suspension.csv (red cells in a vessel): the cells along the axis at frame times.
class Suspension final : public Observer<3> {
 public:
  Suspension(const std::string& dir, const Scene<3>& s, const Resume& r) : probe_(dir, s, r.last_frame) {}
  std::string name() const override { return "suspension"; }
  void on_frame(Scene<3>& s) override { probe_.write(s.solver->time()); }
  std::optional<nlohmann::json> summary() const override { return probe_.summary(); }
  std::string files() const override { return "suspension.csv, "; }

 private:
  SuspensionProbe probe_;
};

// The validation monitor (its rows are the run's outcome, not a part of the summary of its own).
template <int D>
class Validation final : public Observer<D> {
 public:
  explicit Validation(Monitor<D>& m) : monitor_(m) {}
  std::string name() const override { return "validation"; }
  void on_sample(Scene<D>& s, const StepInfo&) override { monitor_.sample(s.solver->time(), s); }
  std::vector<double> sample_times() const override { return monitor_.sample_times(); }

 private:
  Monitor<D>& monitor_;
};

template <int D>
class Snapshots final : public Observer<D> {
 public:
  Snapshots(const std::string& dir, const Resume& r, const Scene<D>& s) : writer_(dir, r.last_frame, communicator(s)) {
    writer_.annotate(provenance_text(s.record));
  }
  std::string name() const override { return "snapshots"; }
  void on_frame(Scene<D>& s) override {
    writer_.write(s.solver->particles(), s.solver->time(), s.solver->step_count());
  }
  std::string files() const override { return fmt::format("snapshots.xdmf/.h5 ({} frames), ", writer_.frames()); }

 private:
  // Across ranks the ranks' communicator: every rank writes its particles into the one file.
  static MPI_Comm communicator(const Scene<D>& s) {
    const auto* x = dynamic_cast<const fluid::MpiSlabs<D>*>(s.solver->exchange());
    return x ? x->communicator() : MPI_COMM_NULL;
  }
  SnapshotWriter writer_;
};

}  // namespace

template <int D>
Observers<D> make_observers(Scene<D>& s, const std::string& dir, const Resume& r, ObserverRole role) {
  Observers<D> all;
  const auto has = [role](ObserverRole of) { return role == ObserverRole::all || role == of; };
  if (has(ObserverRole::checks)) {
    if constexpr (D == 3)
      if (s.cells && s.cells->inflow) all.push_back(make_cell_inflow(s, dir, r.last_probe));  // cells in and out first
    if (s.coupling.has_dynamic_bodies()) all.push_back(make_ledger_check<D>());
    if (s.run.target_flow_rate) all.push_back(std::make_unique<FlowRateController<D>>());
    all.push_back(make_density_band_check<D>());
    if (s.layout.vessel) all.push_back(make_vessel_wall_check<D>());
    all.push_back(make_growth_check<D>());
  }
  if (has(ObserverRole::collective)) {
    if (s.run.snapshots) all.push_back(std::make_unique<Snapshots<D>>(dir, r, s));
    all.push_back(std::make_unique<Probes<D>>(dir, s, r));
    if (s.layout.vessel) all.push_back(std::make_unique<Vessel<D>>(dir, s, r));
    if (s.solute && s.solute->depth_plane) all.push_back(std::make_unique<DrugCrossing<D>>(dir, s, r));
  }
  if constexpr (D == 3)
    if (has(ObserverRole::bodies)) {
      if (s.cells) all.push_back(std::make_unique<Cells>(dir, s, r));
      if (s.cells && s.layout.vessel) all.push_back(std::make_unique<Suspension>(dir, s, r));
    }
  if (has(ObserverRole::view)) {
    if (s.monitor) all.push_back(std::make_unique<Validation<D>>(*s.monitor));
  }
  return all;
}

template Observers<2> make_observers<2>(Scene<2>&, const std::string&, const Resume&, ObserverRole);
template Observers<3> make_observers<3>(Scene<3>&, const std::string&, const Resume&, ObserverRole);

}  // namespace hemosph::app

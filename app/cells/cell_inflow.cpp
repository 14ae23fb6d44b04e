// SPDX-License-Identifier: MIT
#include "app/cells/cell_inflow.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "app/errors.hpp"
#include "app/observers/observer.hpp"
#include "app/output/csv_resume.hpp"
#include "app/scene.hpp"
#include "coupling/cell_markers.hpp"
#include "fluid/simulation_error.hpp"

namespace hemosph::app {
namespace {

constexpr double kUm = 1e-6;

// A smooth weight of the fluid around a point within radius R (the interpolation of a new cell's
// node velocities and marker densities; any positive weight falling to zero at R serves).
double weight(double r2, double R2) {
  const double q = 1.0 - r2 / R2;
  return q > 0.0 ? q * q : 0.0;
}

class CellInflow final : public Observer<3> {
 public:
  CellInflow(Scene<3>& s, const std::string& dir, std::optional<double> resume)
      : plan_(*s.cells->inflow), ob_(*s.solver->model().open_boundary), vessel_(*s.layout.vessel) {
    markers_ = dynamic_cast<coupling::CellMarkers*>(&s.coupling.body(static_cast<std::size_t>(s.cells->body)));
    body_ = s.cells->body;
    const auto& m = s.solver->model();
    support_ = m.support_radius();
    clearance_ = 0.75 * m.dp;
    rho0_ = m.rho0;
    const std::string path = (std::filesystem::path(dir) / "cell_inflow.csv").string();
    if (resume) {
      reopen_csv_after(out_, path, *resume);
    } else {
      out_.open(path);
      out_ << fmt::format(
                  "# red cells through the inlet at a discharge haematocrit of {:g} (reservoir {:.4g} um long, "
                  "{} cells, haematocrit {:.4f}); discharge haematocrit delivered at the inlet and measured at "
                  "the outlet, cumulative (empty before the first cell)\n",
                  plan_.discharge_haematocrit, plan_.reservoir_length, plan_.reservoir.size(),
                  plan_.reservoir_haematocrit)
           << "time_s,cells_in_vessel,entered,left,waiting,waited_s,discharge_haematocrit_in,"
              "discharge_haematocrit_out\n";
    }
    if (!out_) throw OutputError("cannot write " + path);
  }

  std::string name() const override { return "cell_inflow"; }

  void on_step(Scene<3>& s, const StepInfo& step) override {
    const double t = s.solver->time();
    conveyor_ += ob_.mean_speed_at(t - 0.5 * step.dt) * step.dt / kUm;  // um
    bool changed = leave(s);
    std::vector<std::size_t> placed;
    changed = enter(s, t, placed) || changed;
    if (waiting() > 0) waited_ += step.dt;
    if (changed) {
      s.coupling.publish(s.solver->particles());
      fill_marker_densities(s, placed);
      s.solver->particles_changed();
    }
  }

  void on_sample(Scene<3>& s, const StepInfo&) override {
    const double t = s.solver->time();
    // The fluid's mass balance: its change against inflow - outflow - displaced + refilled.
    const auto& p = s.solver->particles();
    double mass = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) mass += p.mass[i];
    const auto& L = s.solver->open_boundary_ledger();
    if (std::isnan(mass_start_)) mass_start_ = mass - (L.mass_in - L.mass_out - displaced_mass_ + refilled_mass_);
    balance_ = (mass - mass_start_) - (L.mass_in - L.mass_out - displaced_mass_ + refilled_mass_);
    mass_now_ = mass;
    const std::string in = entered_ > 1 ? fmt::format("{:.6f}", hd_in()) : "";
    const std::string out = left_ > 1 ? fmt::format("{:.6f}", hd_out()) : "";
    out_ << fmt::format("{:.9g},{},{},{},{},{:.6g},{},{}\n", t, in_vessel(), entered_, left_, waiting(), waited_, in,
                        out);
    out_.flush();
    if (!out_) throw OutputError("cannot write cell_inflow.csv (disk full?)");
  }

  std::vector<double> state() const override {
    return {conveyor_,
            static_cast<double>(next_),
            static_cast<double>(entered_),
            static_cast<double>(left_),
            refilled_mass_,
            waited_,
            displaced_mass_,
            in_mass_[0],
            in_mass_[1],
            out_mass_[0],
            out_mass_[1],
            mass_start_};
  }
  void restore(const std::vector<double>& v) override {
    if (v.size() != 12) throw CheckpointError("the checkpoint's cell inflow state has the wrong size");
    conveyor_ = v[0];
    next_ = static_cast<std::size_t>(v[1]);
    entered_ = static_cast<std::size_t>(v[2]);
    left_ = static_cast<std::size_t>(v[3]);
    refilled_mass_ = v[4];
    waited_ = v[5];
    displaced_mass_ = v[6];
    in_mass_ = {v[7], v[8]};
    out_mass_ = {v[9], v[10]};
    mass_start_ = v[11];
  }

  std::optional<nlohmann::json> summary() const override {
    nlohmann::json j = {{"discharge_haematocrit_asked", plan_.discharge_haematocrit},
                        {"reservoir_cells", plan_.reservoir.size()},
                        {"reservoir_haematocrit", plan_.reservoir_haematocrit},
                        {"pool", plan_.pool},
                        {"entered", entered_},
                        {"left", left_},
                        {"in_vessel_at_end", in_vessel()},
                        {"waited_s", waited_},
                        {"fluid_mass_displaced_kg", displaced_mass_},
                        {"fluid_mass_refilled_kg", refilled_mass_},
                        {"fluid_mass_balance_residual", mass_now_ > 0.0 ? balance_ / mass_now_ : 0.0}};
    if (entered_ > 1) j["discharge_haematocrit_in"] = hd_in();
    if (left_ > 1) j["discharge_haematocrit_out"] = hd_out();
    return j;
  }
  void report(std::ostream& log) const override {
    log << fmt::format("  cells through the inlet: {} entered, {} left, {} in the vessel at the end{}\n", entered_,
                       left_, in_vessel(),
                       left_ > 1 ? fmt::format("; discharge haematocrit in {:.4f}, out {:.4f} (asked {:g})", hd_in(),
                                               hd_out(), plan_.discharge_haematocrit)
                                 : "");
  }
  std::string files() const override { return "cell_inflow.csv, "; }

 private:
  // Reservoir cell order: entry k is cell k % n of pass k / n; it reaches the inlet at this travel (um).
  // The conveyor starts with the column's first cell at the inlet (it enters at the first step).
  double due(std::size_t k) const {
    const std::size_t n = plan_.reservoir.size();
    const double pass = static_cast<double>(k / n);
    return pass * plan_.reservoir_length + plan_.trailing.front() - plan_.trailing[k % n];
  }
  std::size_t waiting() const {
    std::size_t w = 0;
    for (std::size_t k = next_; due(k) <= conveyor_; ++k) ++w;
    return w;
  }
  std::size_t in_vessel() const {
    std::size_t n = 0;
    for (std::size_t c = 0; c < markers_->count(); ++c) n += markers_->cells().mode(c) != bodies::CellMode::parked;
    return n;
  }
  // Between the first and the last cell through a plane, n - 1 cell volumes passed it with the volume
  // the ledger counts crossing it, all fluid at both ends (the cells' place was fluid when it crossed
  // the inlet, and is fluid again when it crosses the outlet).
  double hd_in() const {
    const double cells = static_cast<double>(entered_ - 1) * plan_.cell_volume * 1e-18;
    const double crossed = (in_mass_[1] - in_mass_[0]) / rho0_;
    return crossed > 0.0 ? cells / crossed : 0.0;
  }
  double hd_out() const {
    const double cells = static_cast<double>(left_ - 1) * plan_.cell_volume * 1e-18;
    const double crossed = (out_mass_[1] - out_mass_[0]) / rho0_;
    return crossed > 0.0 ? cells / crossed : 0.0;
  }

  // The nodes of reservoir entry k, turned about the axis by its pass's angle and moved so that the
  // trailing node is one clearance past the inlet plane (um).
  bodies::Positions conveyed(std::size_t k, double inlet_um) const {
    const std::size_t n = plan_.reservoir.size();
    std::mt19937_64 rng(plan_.seed * 0x9e3779b97f4a7c15ull + k / n);
    const double angle = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
    bodies::Positions x = plan_.reservoir[k % n];
    const double shift = inlet_um + clearance_ / kUm - plan_.trailing[k % n];
    for (auto& q : x) q = turn * q + Eigen::Vector3d(shift, 0.0, 0.0);
    return x;
  }

  // Whether nodes x (um) keep cells.gap from every cell in the vessel.
  bool fits(const bodies::Positions& x) const {
    Eigen::Vector3d lo = x.front(), hi = x.front();
    for (const auto& q : x) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    const double g2 = plan_.gap * plan_.gap;
    for (std::size_t c = 0; c < markers_->count(); ++c) {
      if (markers_->cells().mode(c) == bodies::CellMode::parked) continue;
      const auto y = markers_->cell(c).positions();
      Eigen::Vector3d a = y.front(), b = y.front();
      for (const auto& q : y) a = a.cwiseMin(q), b = b.cwiseMax(q);
      if (((a.array() - plan_.gap) > hi.array()).any() || ((b.array() + plan_.gap) < lo.array()).any()) continue;
      for (const auto& p : x)
        for (const auto& q : y)
          if ((p - q).squaredNorm() < g2) return false;
    }
    return true;
  }

  // Cells leaving: a cell whose leading node reaches the outlet plane leaves the vessel there; the
  // place it held (inside the membrane and within the clearance of its nodes, as it took at the
  // inlet) is refilled with fluid, which leaves through the outlet after it.
  bool leave(Scene<3>& s) {
    bool changed = false;
    const double outlet = ob_.outlet / kUm;
    for (std::size_t c = 0; c < markers_->count(); ++c) {
      if (markers_->cells().mode(c) != bodies::CellMode::active) continue;
      const auto x = markers_->cell(c).positions();
      double hi = x.front().x();
      for (const auto& q : x) hi = std::max(hi, q.x());
      if (hi < outlet) continue;
      out_mass_[left_ == 0 ? 0 : 1] = s.solver->open_boundary_ledger().mass_out;
      if (left_ == 0) out_mass_[1] = out_mass_[0];
      refill(s, c, x);
      park(c);
      ++left_;
      changed = true;
    }
    return changed;
  }

  // Fluid particles on the lattice of spacing dp in the place cell c (nodes x, um) held: at lattice
  // points inside its membrane or within the clearance of a node, inside the vessel and the domain,
  // and at least 0.75 dp from every particle but the cell's own markers. Each is a copy of the
  // nearest fluid particle (mass, viscosity, solute) with the fluid's velocity and density
  // interpolated there, and a new id.
  void refill(Scene<3>& s, std::size_t c, const bodies::Positions& x) {
    auto& p = s.solver->particles();
    const double dp = clearance_ / 0.75, keep = 0.75 * dp, R2 = support_ * support_;
    const auto& rest = markers_->cell(c).rest();
    Eigen::Vector3d lo = x.front() * kUm, hi = lo;
    for (const auto& q : x) lo = lo.cwiseMin(q * kUm), hi = hi.cwiseMax(q * kUm);
    lo.array() -= support_;
    hi.array() += support_;
    std::vector<std::size_t> around, fluid;  // particles near the place; the fluid among them
    const auto first = markers_->first_marker(c), last = markers_->first_marker(c + 1);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if ((p.position[i].array() < lo.array()).any() || (p.position[i].array() > hi.array()).any()) continue;
      if (p.body[i] == body_) {
        const auto k = s.coupling.marker_of(p.id[i]);
        if (k >= first && k < last) continue;
      }
      around.push_back(i);
      if (p.is_fluid(i)) fluid.push_back(i);
    }
    if (fluid.empty()) return;
    const double c2 = (clearance_ / kUm) * (clearance_ / kUm);
    auto L = s.solver->open_boundary_ledger();
    for (double gx = std::floor(lo.x() / dp) * dp; gx <= hi.x(); gx += dp)
      for (double gy = std::floor(lo.y() / dp) * dp; gy <= hi.y(); gy += dp)
        for (double gz = std::floor(lo.z() / dp) * dp; gz <= hi.z(); gz += dp) {
          const Eigen::Vector3d g(gx, gy, gz), gu = g / kUm;
          if (ob_.along(g) >= ob_.outlet || ob_.along(g) <= ob_.inlet) continue;
          if (std::hypot(g.y(), g.z()) > vessel_.R(g.x()) - 0.5 * dp) continue;
          bool held = false;
          for (std::size_t k = 0; k < x.size() && !held; ++k) held = (x[k] - gu).squaredNorm() < c2;
          if (!held && bodies::winding_number(x, rest, gu) <= 0.5) continue;
          bool free = true;
          for (const std::size_t i : around)
            if ((p.position[i] - g).squaredNorm() < keep * keep) {
              free = false;
              break;
            }
          if (!free) continue;
          std::size_t nearest = fluid.front();
          double rho = 0.0, w = 0.0;
          Eigen::Vector3d v = Eigen::Vector3d::Zero();
          for (const std::size_t i : fluid) {
            const double d2 = (p.position[i] - g).squaredNorm();
            if (d2 < (p.position[nearest] - g).squaredNorm()) nearest = i;
            if (const double wi = weight(d2, R2); wi > 0.0) rho += wi * p.density[i], v += wi * p.velocity[i], w += wi;
          }
          const std::size_t j = p.append_copy(nearest);
          p.id[j] = L.next_id++;
          if (p.twin.active()) p.twin[j] = fluid::kNoTwin;
          p.position[j] = g;
          if (w > 0.0) p.density[j] = rho / w, p.velocity[j] = v / w;
          if (p.position0.active()) p.position0[j] = g;
          if (p.position_rate.active()) p.position_rate[j] = p.velocity[j];
          p.velocity0[j] = p.velocity[j];
          p.density0[j] = p.density[j];
          p.acceleration[j].setZero();
          refilled_mass_ += p.mass[j];
          around.push_back(j);
        }
    s.solver->restore_open_boundary_ledger(L);
  }

  void park(std::size_t c) {
    bodies::Positions x = markers_->cell(c).rest().vertices;
    const Eigen::Matrix3d R =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (auto& q : x) q = R * q + plan_.park_centre;
    markers_->place(c, x, bodies::Positions(x.size(), Eigen::Vector3d::Zero()), bodies::CellMode::parked);
  }

  // Cells due at the inlet enter in their order while they fit.
  bool enter(Scene<3>& s, double t, std::vector<std::size_t>& placed) {
    bool changed = false;
    const double inlet = ob_.inlet / kUm;
    while (due(next_) <= conveyor_) {
      const bodies::Positions x = conveyed(next_, inlet);
      if (!fits(x)) break;
      std::size_t c = 0;
      while (c < markers_->count() && markers_->cells().mode(c) != bodies::CellMode::parked) ++c;
      if (c == markers_->count())
        throw fluid::SimulationError(
            fmt::format("cells.inflow.pool: all {} cells of the pool are in the vessel and another is due at the "
                        "inlet; raise cells.inflow.pool",
                        markers_->count()),
            t, s.solver->step_count());
      insert(s, c, x);
      placed.push_back(c);
      const double in = s.solver->open_boundary_ledger().mass_in;
      in_mass_[1] = in;
      if (entered_ == 0) in_mass_[0] = in;
      ++next_;
      ++entered_;
      changed = true;
    }
    return changed;
  }

  // Cell c at nodes x (um): the fluid it takes goes, its nodes take the fluid's velocity.
  void insert(Scene<3>& s, std::size_t c, const bodies::Positions& x) {
    auto& p = s.solver->particles();
    const auto& rest = markers_->cell(c).rest();
    Eigen::Vector3d lo = x.front(), hi = x.front();
    for (const auto& q : x) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    lo = lo * kUm - Eigen::Vector3d::Constant(support_);
    hi = hi * kUm + Eigen::Vector3d::Constant(support_);
    const double c2 = (clearance_ / kUm) * (clearance_ / kUm), R2 = support_ * support_;
    std::vector<std::uint32_t> kept;
    kept.reserve(p.n_real);
    bodies::Positions v(x.size(), Eigen::Vector3d::Zero());
    std::vector<double> wsum(x.size(), 0.0);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      bool take = false;
      if (p.is_fluid(i) && (p.position[i].array() >= lo.array()).all() && (p.position[i].array() <= hi.array()).all()) {
        const Eigen::Vector3d y = p.position[i] / kUm;
        for (std::size_t k = 0; k < x.size() && !take; ++k) take = (x[k] - y).squaredNorm() < c2;
        take = take || bodies::winding_number(x, rest, y) > 0.5;
        if (!take)
          for (std::size_t k = 0; k < x.size(); ++k)
            if (const double w = weight((x[k] * kUm - p.position[i]).squaredNorm(), R2); w > 0.0)
              v[k] += w * p.velocity[i], wsum[k] += w;
      }
      if (take)
        displaced_mass_ += p.mass[i];
      else
        kept.push_back(static_cast<std::uint32_t>(i));
    }
    if (kept.size() < p.n_real) p.keep(kept);
    for (std::size_t k = 0; k < x.size(); ++k)
      if (wsum[k] > 0.0) v[k] /= wsum[k];
    markers_->place(c, x, v, bodies::CellMode::active);  // m/s = um/us
  }

  // The markers of the cells just placed take the fluid's density around them.
  void fill_marker_densities(Scene<3>& s, const std::vector<std::size_t>& placed) {
    if (placed.empty()) return;
    auto& p = s.solver->particles();
    const double R2 = support_ * support_;
    std::vector<char> fresh(markers_->first_marker(markers_->count()), 0);
    for (const std::size_t c : placed)
      std::fill(fresh.begin() + static_cast<long>(markers_->first_marker(c)),
                fresh.begin() + static_cast<long>(markers_->first_marker(c + 1)), 1);
    const double reach = ob_.inlet + 4.0 * plan_.reservoir_radius * kUm;  // new cells are within it
    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i) && ob_.along(p.position[i]) < reach) fluid.push_back(i);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.body[i] != body_ || !fresh[s.coupling.marker_of(p.id[i])]) continue;
      double rho = 0.0, w = 0.0;
      for (const std::size_t j : fluid)
        if (const double wj = weight((p.position[i] - p.position[j]).squaredNorm(), R2); wj > 0.0)
          rho += wj * p.density[j], w += wj;
      p.density[i] = w > 0.0 ? rho / w : rho0_;
      p.density0[i] = p.density[i];
    }
  }

  const CellInflowPlan& plan_;
  const fluid::OpenBoundary<3>& ob_;
  bodies::VesselProfile vessel_;
  coupling::CellMarkers* markers_ = nullptr;
  int body_ = -1;
  double support_ = 0.0, clearance_ = 0.0, rho0_ = 0.0;
  std::ofstream out_;
  double conveyor_ = 0.0;  // um
  std::size_t next_ = 0, entered_ = 0, left_ = 0;
  double waited_ = 0.0;  // s with a cell due but not placed
  // The fluid's mass at the start, now, and the balance's residual at the last probe (kg).
  double mass_start_ = std::numeric_limits<double>::quiet_NaN(), mass_now_ = 0.0, balance_ = 0.0;
  double displaced_mass_ = 0.0, refilled_mass_ = 0.0;  // kg: taken by cells entering, given back leaving
  // The ledger's mass in (out) when the first and the last cell entered (started to leave), kg.
  std::array<double, 2> in_mass_{0.0, 0.0}, out_mass_{0.0, 0.0};
};

}  // namespace

std::unique_ptr<Observer<3>> make_cell_inflow(Scene<3>& s, const std::string& dir, std::optional<double> resume) {
  return std::make_unique<CellInflow>(s, dir, resume);
}

}  // namespace hemosph::app

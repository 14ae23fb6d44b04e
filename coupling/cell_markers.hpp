// SPDX-License-Identifier: MIT
// Red blood cells (bodies/cells: Bullet soft bodies, a CellPopulation with its cell-cell and
// cell-wall contact) as one body of the layer, 3D only. Its markers are the membrane vertices of
// every cell, cell after cell, one boundary particle each, with the outward vertex normal and depth
// 0 (fluid may lie on both sides: the no-slip factor is 1, the plain dynamic-boundary pair). The
// interior is either left empty (the node masses carry the cytoplasm, MembraneModel::mass, and
// volume conservation holds the shape) or filled with cytoplasm particles that interact with the
// membrane only (fluid::Model::compartments; docs/coupling.md says which scenes need which).
//
// Time: the fluid's force on each vertex (N) is a node load held over the fluid step, and the
// membranes advance in n equal Bullet sub-steps, n = ceil(dt / stable membrane step) (the smallest
// limit of the cells and the contact springs, re-evaluated each fluid step as the shapes change).
// The markers then take the vertex positions, and as velocity the sub-step average
// (x_end - x_start)/dt, so over the next fluid step they move as the membranes did. Momentum: the
// membranes' internal forces and the cell-cell contact sum to zero, so the cells gain exactly dt
// times the summed load (what the fluid lost) plus the wall contact and the drive.
// Drive: a body force that drives the fluid stands for a pressure gradient G = rho f, which acts on
// a cell's volume as on the fluid it displaces; an empty interior does not feel it through the
// particles, so each such cell takes G(t) V_cell, shared over its nodes by mass (as for rigid
// bodies); a cytoplasm-filled one takes no drive (an empty `drive`).
// Units: the cells work in um, us, pg, nN (membrane_units.hpp); this class converts at the border.
//
// Immersed (immerse(), `cells.coupling: immersed_boundary`, for creeping flow under the
// incompressible scheme): no markers. The membranes' forces (Bullet terms and contact) are spread
// onto the fluid that fills both sides of them, and the nodes move with the fluid velocity
// interpolated at them (immersed_boundary_peskin_2002.hpp): inertia-free nodes, so the step is
// bounded by the membrane's stiffness against the fluid's viscosity, not by node mass (max_step).
// The nodes' velocities are set to the interpolated ones (the probes' cell velocity); the drive
// acts on the fluid inside the cells through its particles.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "bodies/cells/cell_population.hpp"
#include "coupling/body.hpp"
#include "coupling/immersed_boundary_peskin_2002.hpp"
#include "coupling/implicit_node_drag.hpp"
#include "coupling/membrane_barrier.hpp"
#include "fluid/model.hpp"

namespace hemosph::coupling {

class CellMarkers final : public Body<3> {
 public:
  // drive(t): the pressure gradient a driving body force stands for (N/m^3), or empty.
  CellMarkers(std::string name, std::unique_ptr<bodies::CellPopulation> cells, double time_step_safety = 1.0,
              std::function<fluid::Vec<3>(double)> drive = {})
      : Body<3>(std::move(name)), cells_(std::move(cells)), safety_(time_step_safety), drive_(std::move(drive)) {
    offsets_.assign(1, 0);
    for (std::size_t c = 0; c < cells_->size(); ++c) offsets_.push_back(offsets_.back() + cells_->cell(c).nodes());
    positions_ = cells_->positions();
    average_velocity_.assign(positions_.size(), Eigen::Vector3d::Zero());
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      const auto v = cells_->cell(c).velocities();
      std::copy(v.begin(), v.end(), average_velocity_.begin() + static_cast<long>(offsets_[c]));
    }
    normals_.resize(positions_.size());
    update_normals();
    stable_us_ = cells_->stable_time_step();
    refresh_stiffness();
  }

  // Switches to the immersed-boundary coupling (before the layer takes the body): the fluid's model
  // (kernel, h, viscosity) and domain, which the spreading and the step limit use.
  void immerse(const fluid::Model<3>& model, const fluid::Domain<3>& domain, double viscosity) {
    model_ = &model;
    domain_ = domain;
    viscosity_ = viscosity;
    drive_ = {};
  }
  bool immersed() const override { return model_ != nullptr; }

  // Markers with an empty interior: a barrier that holds the fluid off the membranes' surfaces
  // (membrane_barrier.hpp), range (m), strength, the fluid's sound speed and domain.
  void set_barrier(double range, double strength, double sound_speed, const fluid::Domain<3>& domain) {
    if (immersed()) throw std::invalid_argument("a membrane barrier needs the marker coupling");
    barrier_.configure(range, strength, sound_speed, domain);
  }
  const MembraneBarrier& barrier() const { return barrier_; }
  bool spreads() const override { return immersed() || barrier_.on(); }

  const char* kind() const override { return "cell"; }
  bool rewrites_positions() const override { return true; }
  bool dynamic() const override { return true; }

  // Initial markers, SI.
  std::vector<MarkerSeed<3>> seeds() const {
    std::vector<MarkerSeed<3>> s;
    if (immersed()) return s;
    for (std::size_t k = 0; k < positions_.size(); ++k) s.push_back({kMetre * positions_[k], normals_[k], 0.0});
    return s;
  }

  void kinematics(std::size_t k, MarkerKinematics<3>& out) const override {
    out.position = kMetre * positions_[k];
    out.normal = normals_[k];
    out.velocity = average_velocity_[k];  // um/us = m/s
    out.position_rate = out.velocity;
  }

  void advance(double t, double dt) override {
    const fluid::Vec<3> G = drive_ ? drive_(t) : fluid::Vec<3>::Zero();
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      auto& cell = cells_->cell(c);
      auto& load = cells_->external_load(c);
      double mass = 0.0;
      for (std::size_t i = 0; i < load.size(); ++i) mass += cell.node_mass(i);
      // G V_cell (N) in nN, V from the rest volume (um^3 -> m^3): volume is conserved to < 1 %.
      const fluid::Vec<3> drive = G * (cell.rest().volume() * 1e-18) / kNanonewton;
      for (std::size_t i = 0; i < load.size(); ++i) {
        const std::size_t k = offsets_[c] + i;
        load[i] = (k < this->marker_forces_.size() ? fluid::Vec<3>(this->marker_forces_[k] / kNanonewton)
                                                   : fluid::Vec<3>::Zero()) +
                  drive * (cell.node_mass(i) / mass);
      }
    }
    const double dt_us = dt / kMicrosecond;
    const double stable = safety_ * stable_us_;
    substeps_ = std::max(1, static_cast<int>(std::ceil(dt_us / stable - 1e-12)));
    const auto start = positions_;
    cells_->step(dt_us, substeps_);
    positions_ = cells_->positions();
    for (std::size_t k = 0; k < positions_.size(); ++k) average_velocity_[k] = (positions_[k] - start[k]) / dt_us;
    update_normals();
    stable_us_ = cells_->stable_time_step();
  }

  // Immersed: the membranes' forces at the current shapes (N), spread onto the fluid. Markers with a
  // barrier: the barrier's push on the fluid near the membranes (its reactions join the markers'
  // forces in receive()).
  void spread(fluid::ParticleSet<3>& p, const fluid::CellList<3>& cells) override {
    std::vector<fluid::Vec<3>> x(positions_.size());
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = kMetre * positions_[k];
    if (!immersed()) {
      barrier_.apply(p, cells, x, normals_, offsets_, cells_->cell(0).rest().triangles);
      return;
    }
    if (const long bad = ib_.weigh(p, cells, domain_, *model_, x, ranks_coupling_.sum ? &ranks_coupling_ : nullptr);
        bad >= 0) {
      const auto k = static_cast<std::size_t>(bad);
      const auto c = static_cast<std::size_t>(cells_->cell_of_node()[k]);
      throw std::runtime_error(
          "membrane node " + std::to_string(k - offsets_[c]) + " of cell " + std::to_string(c) +
          " has no fluid particle within the kernel support (immersed boundary): it left the fluid");
    }
    const bodies::Positions& contact = cells_->contact_forces();
    std::vector<fluid::Vec<3>> F(x.size());
    const auto n = static_cast<long>(cells_->size());
#pragma omp parallel for schedule(dynamic, 1)
    for (long c = 0; c < n; ++c) {
      const auto f = cells_->cell(static_cast<std::size_t>(c)).membrane_forces();
      const std::size_t o = offsets_[static_cast<std::size_t>(c)];
      for (std::size_t i = 0; i < f.size(); ++i) F[o + i] = kNanonewton * (f[i] + contact[o + i]);
    }
    immersed_forces_.resize(F.size());
    for (std::size_t k = 0; k < F.size(); ++k) immersed_forces_[k] = -F[k];  // the fluid's force on the node
    ib_.mark_normals(p, normals_);
    ib_.spread(p, F);
  }
  fluid::Vec<3> force_on_fluid() const override { return ib_.on_fluid(); }
  void receive(std::vector<fluid::Vec<3>>&& marker_forces) override {
    // Immersed: every rank holds the nodes' forces whole; across ranks rank 0 reports them and the
    // others zeros, so that the sums over the ranks (the ledger, CouplingLayer::collect) count them once.
    if (immersed())
      marker_forces =
          rank_ == 0 ? immersed_forces_ : decltype(immersed_forces_)(immersed_forces_.size(), fluid::Vec<3>::Zero());
    if (barrier_.on() && barrier_.reactions().size() == marker_forces.size())
      for (std::size_t k = 0; k < marker_forces.size(); ++k) marker_forces[k] += barrier_.reactions()[k];
    Body<3>::receive(std::move(marker_forces));
  }

  // Immersed: every node moves with the fluid velocity interpolated at it over the step just taken,
  // plus the local drag's response to the membrane's force change over the step, linearly implicit
  // (implicit_node_drag.hpp): (I + (dt / zeta) K) (X - X0) = dt U, each cell on its own.
  void follow(const fluid::ParticleSet<3>& p, double dt) override {
    const auto U = ib_.interpolate(p, ranks_coupling_.sum);  // m/s = um/us
    const double dt_us = dt / kMicrosecond;
    const double zeta = kNodeDragFactor * viscosity_ * model_->h / 1e-9;  // N s/m -> nN us/um
    const auto n = static_cast<long>(cells_->size());
    long broken = -1;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : broken)
    for (long cc = 0; cc < n; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      auto& cell = cells_->cell(c);
      const std::size_t o = offsets_[c], m = cell.nodes();
      bodies::Positions X0(positions_.begin() + static_cast<long>(o), positions_.begin() + static_cast<long>(o + m));
      bodies::Positions Uc(U.begin() + static_cast<long>(o), U.begin() + static_cast<long>(o + m)), X;
      auto force = [&cell](const bodies::Positions& x, bodies::Positions& f) {
        cell.set_positions(x);
        f = cell.membrane_forces();
      };
      implicit_node_drag(X, X0, Uc, dt_us, zeta, force);
      bodies::Positions v(m);
      for (std::size_t i = 0; i < m; ++i) {
        if (!X[i].allFinite()) broken = std::max(broken, cc);
        v[i] = (X[i] - X0[i]) / dt_us;
        positions_[o + i] = X[i];
        average_velocity_[o + i] = v[i];
      }
      cell.set_positions(X);
      cell.set_velocities(v);
    }
    if (broken >= 0)
      throw std::runtime_error("the membrane of cell " + std::to_string(broken) +
                               " has non-finite node positions after its implicit drag step (a tangled membrane "
                               "or a step far too large for it; lower cells.time_step_safety)");
    update_normals();
    refresh_stiffness();
  }
  // zeta = kNodeDragFactor mu h: the local drag of a node, kept below twice the true drag of every
  // mode (the stable side, implicit_node_drag.hpp); measured (docs/isph.md).
  static constexpr double kNodeDragFactor = 0.3;

  // The partitioned coupling holds the fluid's force on a vertex over the fluid step while the
  // membrane moves under it; a membrane whose fastest mode is shorter than that step is driven out
  // of phase and gains energy. Measured (rbc_shear at 1 um, 252 vertices, every modulus x 100,
  // membrane stable step 2.96e-8 s): stable over 3000 steps at 1.0 and 1.5 times the membrane's
  // stable step, blown up at 2.0 (step 2371) and 2.9 (step 221) times it, whatever the sub-steps.
  // The fluid step is therefore held to the membrane's stable step (sub-steps then only absorb the
  // shapes' change within a step). Normal cells (stable step ~3e-7 s) never reach it.
  double max_step() const override {
    if (immersed()) return safety_ * immersed_limit();
    return kCouplingStepFactor * stable_us_ * kMicrosecond;
  }
  static constexpr double kCouplingStepFactor = 1.0;
  // Immersed: a node displaced by d feels k d and the fluid carries it back at about k d / (c mu h)
  // (a force spread over the kernel's support, Stokes drag of a blob of size h): explicit in the
  // node's position, the step is stable below dt = C mu h / k, k the largest node stiffness
  // (Gershgorin, RedBloodCell::max_local_stiffness). Measured with the explicit node update
  // (rbc_capillary at 0.8 um, 252 vertices): stable at C = 1 over 2 ms, blown up at C = 2 (0.9 ms)
  // and 4 (0.2 ms). The linearly implicit node drag removes that bound (C = 64 kept as a cap), but
  // its local drag zeta = 0.3 mu h overestimates the drag of the cell-scale shape modes that the
  // global area modulus ka holds (about mu l^2 / R per node), which then stay explicit at a rate of
  // about ka / (mu R): the same cell ran 16 ms at dt = 3 us (3.8 mu R / ka) and blew up at 13.6 ms
  // at 10 us (12.8 mu R / ka; R = sqrt(A0 / 4 pi)). The second bound, C_R mu R / ka with C_R = 3,
  // is that measurement. Re-measured with today's defaults (docs/isph.md): the capillary runs 30 ms
  // at 12.8 and 25.6 and fails at 51; stenosis_75_cells_quick under this coupling sends a fluid
  // particle through the vessel wall at 6.4 and 12.8 and runs its 4 ms at 3, so C_R stays 3.
  double immersed_limit() const {
    const double k = stiffness_ * 1e-3;  // nN/um -> N/m
    double dt = k > 0.0 ? kImmersedStepFactor * viscosity_ * model_->h / k : std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      const auto& cell = cells_->cell(c);
      const double ka = cell.global_area_modulus() * 1e-3;                               // N/m
      const double R = std::sqrt(cell.rest().area() / (4.0 * std::numbers::pi)) * 1e-6;  // m
      if (ka > 0.0) dt = std::min(dt, kCellModeStepFactor * viscosity_ * R / ka);
    }
    return dt;
  }
  static constexpr double kImmersedStepFactor = 64.0;
  static constexpr double kCellModeStepFactor = 3.0;
  double node_stiffness() const { return stiffness_ * 1e-3; }  // N/m
  double safety() const { return safety_; }

  fluid::Vec<3> momentum() const override {
    fluid::Vec<3> p = fluid::Vec<3>::Zero();
    if (immersed()) return p;  // inertia-free nodes
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      const auto& cell = cells_->cell(c);
      const auto v = cell.velocities();
      for (std::size_t k = 0; k < v.size(); ++k) p += (cell.node_mass(k) * kPicogram) * v[k];  // um/us = m/s
    }
    return p;
  }

  // Checkpoint: every node's position (um), velocity and the markers' velocity over the last step
  // (um/us), cell after cell, then each cell's mode: a restart continues bit for bit.
  std::vector<double> state() const override {
    std::vector<double> s;
    s.reserve(9 * positions_.size() + cells_->size());
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      const auto x = cells_->cell(c).positions(), v = cells_->cell(c).velocities();
      for (std::size_t k = 0; k < x.size(); ++k)
        for (const auto* q : {&x[k], &v[k], &average_velocity_[offsets_[c] + k]})
          s.insert(s.end(), q->data(), q->data() + 3);
    }
    for (std::size_t c = 0; c < cells_->size(); ++c) s.push_back(static_cast<double>(cells_->mode(c)));
    return s;
  }
  void restore(const std::vector<double>& s) override {
    if (s.size() != 9 * positions_.size() + cells_->size())
      throw std::runtime_error("checkpoint holds " + std::to_string(s.size() / 9) + " cell nodes, the case " +
                               std::to_string(positions_.size()));
    for (std::size_t c = 0; c < cells_->size(); ++c)
      cells_->set_mode(c, static_cast<bodies::CellMode>(static_cast<int>(s[9 * positions_.size() + c])));
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      bodies::Positions x(cells_->cell(c).nodes()), v(x.size());
      for (std::size_t k = 0; k < x.size(); ++k) {
        const double* q = s.data() + 9 * (offsets_[c] + k);
        x[k] = Eigen::Vector3d(q[0], q[1], q[2]);
        v[k] = Eigen::Vector3d(q[3], q[4], q[5]);
        average_velocity_[offsets_[c] + k] = Eigen::Vector3d(q[6], q[7], q[8]);
      }
      cells_->cell(c).set_positions(x);
      cells_->cell(c).set_velocities(v);
      std::copy(x.begin(), x.end(), positions_.begin() + static_cast<long>(offsets_[c]));
    }
    update_normals();
    stable_us_ = cells_->stable_time_step();
    refresh_stiffness();
  }

  // Across ranks cell c is stepped by rank c mod ranks (the population's steps are independent once
  // the contact forces of the step's start are known, which every rank computes alike: each cell's
  // step is then the one-process step, bit for bit). Immersed cells: each rank weighs, spreads onto
  // and interpolates from its own fluid, the weights' normalisations and the interpolated velocities
  // summed over the ranks (immersed_boundary_peskin_2002.hpp); every rank moves every node alike
  // and the states are then aligned as for the marker cells.
  bool share(int rank, int ranks) override {
    std::vector<char> mine(cells_->size());
    for (std::size_t c = 0; c < mine.size(); ++c)
      mine[c] = static_cast<int>(c % static_cast<std::size_t>(ranks)) == rank;
    cells_->step_only(mine);
    rank_ = rank, ranks_ = ranks;
    return true;
  }
  void across_ranks(const RankCoupling& ranks) override { ranks_coupling_ = ranks; }
  void zero_others(std::vector<double>& s) const override {
    for (std::size_t c = 0; c < cells_->size(); ++c) {
      if (static_cast<int>(c % static_cast<std::size_t>(ranks_)) == rank_) continue;
      std::fill_n(s.begin() + static_cast<long>(9 * offsets_[c]), 9 * cells_->cell(c).nodes(), 0.0);
      s[9 * positions_.size() + c] = 0.0;  // its mode
    }
  }

  // Cell c moved to x with node velocities v (um, um/us) and mode m, between steps (an inflow puts
  // it at the inlet or parks it): the markers follow at the next publish.
  void place(std::size_t c, const bodies::Positions& x, const bodies::Positions& v, bodies::CellMode m) {
    auto& cell = cells_->cell(c);
    cell.set_positions(x);
    cell.set_velocities(v);
    cells_->set_mode(c, m);  // a parked cell's velocities are zeroed
    const auto u = cell.velocities();
    std::copy(x.begin(), x.end(), positions_.begin() + static_cast<long>(offsets_[c]));
    std::copy(u.begin(), u.end(), average_velocity_.begin() + static_cast<long>(offsets_[c]));
    update_normals();
    stable_us_ = cells_->stable_time_step();
  }
  std::size_t first_marker(std::size_t c) const { return offsets_[c]; }  // c = count(): the number of markers

  int last_substeps() const { return substeps_; }
  std::size_t count() const { return cells_->size(); }
  const bodies::RedBloodCell& cell(std::size_t c = 0) const { return cells_->cell(c); }
  bodies::RedBloodCell& cell(std::size_t c = 0) { return cells_->cell(c); }
  const bodies::CellPopulation& cells() const { return *cells_; }
  // Velocity of cell c (m/s): the mass-weighted mean of its nodes' velocities.
  fluid::Vec<3> cell_velocity(std::size_t c) const {
    const auto& cell = cells_->cell(c);
    const auto v = cell.velocities();
    fluid::Vec<3> mv = fluid::Vec<3>::Zero();
    double mass = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) mv += cell.node_mass(k) * v[k], mass += cell.node_mass(k);
    return mv / mass;  // um/us = m/s
  }
  // The fluid's force on cell c (N): its markers' forces summed in marker order.
  fluid::Vec<3> cell_force(std::size_t c) const {
    fluid::Vec<3> f = fluid::Vec<3>::Zero();
    for (std::size_t k = offsets_[c]; k < offsets_[c + 1] && k < this->marker_forces_.size(); ++k)
      f += this->marker_forces_[k];
    return f;
  }

 private:
  static constexpr double kMetre = 1e-6, kMicrosecond = 1e-6, kNanonewton = 1e-9, kPicogram = 1e-15;

  void refresh_stiffness() {
    stiffness_ = 0.0;
    for (std::size_t c = 0; c < cells_->size(); ++c)
      stiffness_ = std::max(stiffness_, cells_->cell(c).max_local_stiffness());
  }

  // Area-weighted vertex normals of the current shapes (outward triangles).
  void update_normals() {
    std::fill(normals_.begin(), normals_.end(), Eigen::Vector3d::Zero());
    for (std::size_t c = 0; c < cells_->size(); ++c)
      for (const auto& t : cells_->cell(c).rest().triangles) {
        const std::size_t o = offsets_[c];
        const Eigen::Vector3d n =
            (positions_[o + t[1]] - positions_[o + t[0]]).cross(positions_[o + t[2]] - positions_[o + t[0]]);
        for (int v : t) normals_[o + static_cast<std::size_t>(v)] += n;
      }
    for (auto& n : normals_) n.normalize();
  }

  std::unique_ptr<bodies::CellPopulation> cells_;
  double safety_;
  std::function<fluid::Vec<3>(double)> drive_;
  std::vector<std::size_t> offsets_;
  bodies::Positions positions_, average_velocity_;
  std::vector<Eigen::Vector3d> normals_;
  int substeps_ = 0;
  int rank_ = 0, ranks_ = 1;  // across ranks: this rank steps the cells c with c mod ranks_ == rank_
  // The membranes' stable explicit step (us) for the current shapes: evaluated once per step (after
  // the step, at construction and on restore), read by the sub-step count and by max_step().
  double stable_us_ = 0.0;
  // Immersed boundary: the fluid's model and domain, its viscosity (Pa s), the weights, the fluid's
  // force on each node in the last spread (N), the largest node stiffness (nN/um).
  const fluid::Model<3>* model_ = nullptr;
  fluid::Domain<3> domain_;
  double viscosity_ = 0.0;
  ImmersedBoundary<3> ib_;
  std::vector<fluid::Vec<3>> immersed_forces_;
  RankCoupling ranks_coupling_;  // across ranks: the immersed boundary's sums and this rank's slab
  double stiffness_ = 0.0;
  MembraneBarrier barrier_;
};

}  // namespace hemosph::coupling

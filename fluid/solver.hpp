// SPDX-License-Identifier: MIT
// The fluid time step as a recipe (DESIGN.md section 3, steps 2-4 and 6): neighbours, rates,
// predictor, rates, corrector (symplectic) or one Verlet update; then the next step's limits.
// Bodies are outside: the coupling layer writes wall kinematics into the boundary particles
// before a step and reads the forces on them after it.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fluid/decomposition/rank_exchange.hpp"
#include "fluid/domain.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/particles.hpp"
#include "fluid/pressure/ppe_cummins_rudman_1999.hpp"
#include "fluid/rates.hpp"
#include "fluid/time_step.hpp"
#include "fluid/viscosity/implicit_morris_1997.hpp"

namespace hemosph::fluid {

struct StageSeconds {
  double neighbours = 0.0;  // wrap, checks, sort, periodic images, cell list
  double rates = 0.0;       // density/forces
  double integrate = 0.0;   // predictor/corrector updates
  double implicit = 0.0;    // implicit viscosity: assembly and Krylov solves
  double pressure = 0.0;    // incompressible SPH: the pressure equation's assembly, solve and projection
};

template <int D>
class Solver {
 public:
  Solver(const Model<D>& model, const Domain<D>& domain);

  ParticleSet<D>& particles() { return p_; }
  const ParticleSet<D>& particles() const { return p_; }
  const Model<D>& model() const { return m_; }
  const Domain<D>& domain() const { return d_; }
  double time() const { return t_; }
  // The neighbour lists' skin (m): methods.neighbour_skin of the support, capped where a periodic
  // length is short. The lists and the periodic images reach the support plus this.
  double skin() const { return skin_; }
  // Time of the state the last rates were evaluated at: after a symplectic step the midpoint
  // t - dt/2, so the forces on walls and bodies (from those rates) belong to it.
  double rates_time() const { return rates_t_; }
  std::uint64_t step_count() const { return step_; }

  // Call once after the particles are placed: sizes the cell grid (over the particles, or as given
  // by a checkpoint), sets pressures, first rates.
  struct Grid {
    Vec<D> lo, hi;
  };
  void initialize(const std::optional<Grid>& grid = std::nullopt);
  const Grid& grid() const { return grid_; }
  // The grid of another solver of the same scene (rank 0's view of a run across ranks, whose
  // checkpoint records the grid of the run).
  void adopt_grid(const Grid& g) { grid_ = g; }
  // The neighbour grid of the last evaluation (its positions are the particles' then; without
  // periodic images the grid reads the particles' own positions, the present ones).
  const CellList<D>& cell_list() const { return cells_; }
  // Continue from a checkpoint: the clock and counters of the run that wrote it (call before
  // initialize, after the particle fields are restored).
  void restore_clock(double time, std::uint64_t step, std::uint64_t particle_steps, std::uint64_t pairs,
                     std::uint64_t krylov_iterations) {
    t_ = time;
    step_ = step;
    particle_steps_ = particle_steps;
    pairs_total_ = pairs;
    total_iterations_ = krylov_iterations;
  }
  // Several ranks (issue 22): call before initialize, with every rank holding the whole scene. Keeps
  // this rank's slab and from then on migrates, exchanges the halo and takes every decision (the
  // step, the rebuilds, a stop) over all ranks. Refuses what does not run across ranks yet: the
  // pressure solve (isph), the implicit viscosity with Adami walls, open boundaries and immersed
  // membranes (the implicit viscosity with dynamic walls solves across the ranks).
  void set_exchange(std::shared_ptr<RankExchange<D>> x);
  RankExchange<D>* exchange() const { return x_.get(); }  // none: one rank

  // Limits of the next step, from the rates of the current state.
  TimeStepLimits limits();
  // Advances one step of min(limits().min(), dt_max) and returns it. Throws SimulationError on blow-up.
  double advance(double dt_max);
  // Rates of the current state (recomputed if the state changed since the last evaluation).
  const RatesStats& current_rates();

  // Forces of bodies immersed in the fluid (coupling/immersed_boundary_peskin_2002.hpp), added to the
  // rates at every evaluation, after the neighbour search: f adds to the particles' acceleration
  // (the force limit leaves it out: see limits()).
  using ImmersedForcing = std::function<void(ParticleSet<D>&, const CellList<D>&)>;
  void set_immersed_forcing(ImmersedForcing f) {
    if (x_) throw std::invalid_argument("immersed membranes do not run across ranks yet");
    immersed_ = std::move(f);
    p_.membrane_normal.set_active(true);
    p_.membrane_normal.data().assign(p_.position.size(), Vec<D>::Zero());
    fresh_ = false;
  }

  // The flow-rate controller's handle on the driving force (1: as the case gives it).
  void set_forcing_scale(double s) {
    m_.body_force.scale = s;
    fresh_ = false;
  }

  // Implicit viscosity: Krylov iterations of the last step's solve (the velocity component that
  // needed most) and of all steps so far.
  int last_step_iterations() const { return last_iterations_; }
  std::uint64_t total_iterations() const { return total_iterations_; }
  const viscosity::ImplicitMorris<D>& implicit_viscosity() const { return implicit_; }
  // Incompressible SPH: the last pressure solve (iterations, residual, density and divergence
  // errors of the state it was assembled on) and the iterations of all steps so far.
  const pressure::PressureSolveStats& last_pressure_solve() const { return last_pressure_; }
  const pressure::PressurePoisson<D>& pressure_equation() const { return ppe_; }
  std::uint64_t total_pressure_iterations() const { return total_pressure_iterations_; }
  void restore_pressure_iterations(std::uint64_t n) { total_pressure_iterations_ = n; }

  // Open boundaries: what crossed the inlet and the outlet so far (restored from a checkpoint).
  const OpenBoundaryLedger& open_boundary_ledger() const { return ledger_; }
  void restore_open_boundary_ledger(const OpenBoundaryLedger& L) { ledger_ = L; }

  // Neighbour lists: how often they were rebuilt, and how often an evaluation reused them.
  std::uint64_t neighbour_rebuilds() const { return rebuilds_; }
  std::uint64_t neighbour_reuses() const { return reuses_; }
  const VerletList<D>& neighbour_list() const { return list_; }

  // The pair loop of the evaluations from now on (Model::pair_loop): the tests compare the loops on
  // one state, the benchmark times them.
  void set_pair_loop(PairLoop loop) {
    m_.pair_loop = loop;
    fresh_ = false;
  }
  // How pairs are visited (Model::pairs); the next evaluation builds lists for it (which re-sorts
  // the particles: compare states by id).
  void set_pairs(PairEvaluation pairs) {
    m_.pairs = pairs;
    listed_ = false;
    fresh_ = false;
  }
  // Particles were added, removed or moved far between steps (cells entering through an inlet): the
  // next evaluation builds new lists, and a checkpoint written before it does not restore the old.
  void particles_changed() {
    listed_ = false;
    fresh_ = false;
    if (p_.n_real > 0) p_.listed_position[0] = Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  // Whether the lists are half lists (each pair evaluated once).
  bool pairs_once() const { return list_.once(); }

  // Bytes the solver holds between steps, by what holds them (capacities, not sizes; the implicit
  // solvers' matrices, built only by the cases that use them, are not counted).
  struct MemoryUse {
    std::size_t fields = 0;     // the particles' fields (images included)
    std::size_t images = 0;     // the images' sources and shifts
    std::size_t cells = 0;      // the cell list: its order, cell starts and sorted positions
    std::size_t workspace = 0;  // the pair loop's per-particle values (1/rho, p/rho^2, ...)
    std::size_t lists = 0;      // the neighbour lists
    std::size_t without_lists() const { return fields + images + cells + workspace; }
  };
  MemoryUse memory() const;

  std::uint64_t pair_interactions() const { return pairs_total_; }
  std::uint64_t particle_updates() const { return particle_steps_; }
  const StageSeconds& stage_seconds() const { return seconds_; }

 private:
  void evaluate(double t);
  void update_neighbours();
  void rebuild_neighbours();
  bool restore_neighbours();
  int trouble(std::size_t i) const;          // 0, or what is wrong with particle i (see solver.cpp)
  void report_trouble(std::size_t i) const;  // throws the SimulationError that says it
  bool verlet_euler_step() const;            // is the next Verlet step one of the periodic Euler steps
  int implicit_solve(double dt);             // with the operator assembled on the last evaluation
  void isph_step(double dt);
  void check_state(std::int64_t first_bad);   // every rank: throws where some particle is in trouble
  std::vector<FieldBase*> evolving_fields();  // the imaged fields a step can change (the halo's refresh)

  Model<D> m_;
  Domain<D> d_;
  ParticleSet<D> p_;
  CellList<D> cells_;
  VerletList<D> list_;
  bool listed_ = false;  // list_ holds for the particles (else the next evaluation builds it)
  double skin_ = 0.0;    // the lists' skin, m
  std::uint64_t rebuilds_ = 0, reuses_ = 0;
  RatesStats stats_;
  RatesWorkspace workspace_;
  bool fresh_ = false;
  double t_ = 0.0, rates_t_ = 0.0;
  std::uint64_t step_ = 0;
  std::uint64_t pairs_total_ = 0, particle_steps_ = 0;
  StageSeconds seconds_;
  viscosity::ImplicitMorris<D> implicit_;
  pressure::PressurePoisson<D> ppe_;
  pressure::PressureSolveStats last_pressure_;
  std::uint64_t total_pressure_iterations_ = 0;
  Grid grid_;
  ImmersedForcing immersed_;
  std::shared_ptr<RankExchange<D>> x_;  // other ranks (none: the whole scene is this process's)
  OpenBoundaryLedger ledger_;
  int last_iterations_ = 0;
  std::uint64_t total_iterations_ = 0;
};

}  // namespace hemosph::fluid

// SPDX-License-Identifier: MIT
#include "fluid/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fluid/boundary/buffer_zones_tafuni_2018.hpp"
#include "fluid/integrators/membrane_following.hpp"
#include "fluid/integrators/projection.hpp"
#include "fluid/integrators/symplectic.hpp"
#include "fluid/integrators/verlet.hpp"
#include "fluid/neighbours/periodic_images.hpp"
#include "fluid/pair_terms/term_set.hpp"
#include "fluid/parallel.hpp"
#include "fluid/simulation_error.hpp"

namespace hemosph::fluid {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <int D>
std::string describe(const ParticleSet<D>& p, std::size_t i) {
  std::ostringstream s;
  s << (p.is_fluid(i) ? "fluid" : "boundary") << " particle id " << p.id[i] << " at (";
  for (int a = 0; a < D; ++a) s << (a ? ", " : "") << p.position[i][a];
  s << ") m";
  if (p.body[i] == kInletBuffer)
    s << " of the inlet buffer";
  else if (p.body[i] == kOutletBuffer)
    s << " of the outlet buffer";
  else if (!p.is_fluid(i))
    s << " of body " << p.body[i];
  return s.str();
}

}  // namespace

template <int D>
Solver<D>::Solver(const Model<D>& model, const Domain<D>& domain) : m_(model), d_(domain) {
  // The skin, at most what the shortest periodic length leaves beyond the support (images reach
  // the support plus the skin past a side and must come from within the domain).
  skin_ = std::max(0.0, m_.neighbour_skin) * m_.support_radius();
  for (int a = 0; a < D; ++a)
    if (d_.periodic[a]) skin_ = std::max(0.0, std::min(skin_, d_.hi[a] - d_.lo[a] - m_.support_radius()));
  // The dynamic viscosity only where the momentum equation or the Darcy drag takes it (an artificial
  // viscosity does not).
  p_.viscosity.set_active(m_.viscosity != ViscosityModel::artificial || m_.inverse_permeability > 0.0);
  p_.wall_normal.set_active(false);
  p_.wall_distance.set_active(false);
  if (m_.wall_geometry) p_.hold_wall_geometry();
  pair_terms::activate_fields(m_, p_);  // the optional fields the model's pair terms use
  p_.viscous_acceleration.set_active(m_.implicit_viscosity);
  // position_rate only where a particle moves otherwise than by its velocity (XSPH here; a body that
  // moves its markers asks for it: CouplingLayer::add_body). The symplectic corrector needs the
  // start position only with it (x^{n+1} = x' + dt/2 v^{n+1} otherwise), the Verlet scheme never,
  // the projection always: 24 bytes per particle each in 3D.
  p_.position_rate.set_active(m_.xsph_epsilon != 0.0);
  p_.start_position_with_rate = m_.integrator == IntegratorKind::symplectic;
  p_.position0.set_active(m_.integrator == IntegratorKind::isph ||
                          (p_.start_position_with_rate && p_.position_rate.active()));
  if (m_.compartments &&
      (m_.implicit_viscosity || m_.viscosity == ViscosityModel::laminar_sps || m_.wall_model == WallModel::adami_2012))
    throw std::invalid_argument(
        "compartments (cytoplasm) work with the explicit pair terms and dynamic or repulsive walls only");
  if (m_.implicit_viscosity && m_.integrator == IntegratorKind::verlet)
    throw std::invalid_argument("implicit viscosity needs the symplectic or the isph integrator");
  if (m_.integrator == IntegratorKind::isph) {
    if (m_.wall_model != WallModel::dynamic)
      throw std::invalid_argument("isph takes dynamic boundary particles (it imposes the Adami pressure itself)");
    if (m_.density != DensityModel::continuity || m_.diffusion != DensityDiffusion::none)
      throw std::invalid_argument("isph holds the density at rho0: no density model or density diffusion applies");
    if (m_.compartments) throw std::invalid_argument("isph does not take compartments (cytoplasm) yet");
    if (m_.track_boundary_force && m_.implicit_viscosity)
      throw std::invalid_argument(
          "isph couples free bodies with the explicit viscosity only (the implicit solve's wall terms are not in "
          "the coupling ledger, and a body coupled explicitly to it is bounded by its viscous relaxation)");
    p_.pressure.add_flag(kCheckpoint);  // the incremental projection's state
  }
  if (m_.open_boundary) {
    // The buffers act on the fluid as dynamic boundary particles do; they move with their velocity.
    if (m_.wall_model != WallModel::dynamic)
      throw std::invalid_argument("open boundaries take dynamic boundary particles (methods.wall_model: dynamic)");
    if (m_.integrator != IntegratorKind::symplectic)
      throw std::invalid_argument("open boundaries take the symplectic integrator so far");
    if (m_.compartments) throw std::invalid_argument("open boundaries do not take compartments (cytoplasm) yet");
    if (d_.periodic[m_.open_boundary->axis]) throw std::invalid_argument("the open axis cannot be periodic");
    p_.hold_position_rate();
    p_.twin.set_active(true);
    p_.twin.resize(p_.n_total);
  }
  if (m_.implicit_viscosity && m_.viscosity == ViscosityModel::monaghan_2005)
    throw std::invalid_argument("implicit viscosity takes the Morris operator, not the central form of monaghan_2005");
  if (m_.implicit_viscosity && m_.viscosity == ViscosityModel::artificial)
    throw std::invalid_argument("implicit viscosity needs a laminar viscosity model");
}

template <int D>
void Solver<D>::initialize(const std::optional<Grid>& grid) {
  // Cell grid over the domain and every particle (walls sit outside the domain), one support
  // radius (and the lists' skin) wider for periodic images and for motion on open sides. A restart takes the grid of
  // the run it continues: the cell order, and with it every sum, is then the same. The cells hold the lists' reach,
  // support plus skin, and so does the margin for images.
  const double reach = m_.support_radius() + skin_;
  if (grid) {
    grid_ = *grid;
    for (int a = 0; a < D; ++a) {  // a checkpoint of a run with a smaller skin
      if (!d_.periodic[a]) continue;
      grid_.lo[a] = std::min(grid_.lo[a], d_.lo[a] - reach);
      grid_.hi[a] = std::max(grid_.hi[a], d_.hi[a] + reach);
    }
  } else {
    Vec<D> lo = d_.lo, hi = d_.hi;
    for (std::size_t i = 0; i < p_.n_real; ++i) {
      lo = lo.cwiseMin(p_.position[i]);
      hi = hi.cwiseMax(p_.position[i]);
    }
    for (int a = 0; a < D; ++a) {
      if (d_.periodic[a]) {
        lo[a] = d_.lo[a];
        hi[a] = d_.hi[a];
      }
    }
    if (x_) {  // one grid over every rank's particles: a halo or a migrant lies inside it
      x_->min(lo.data(), D);
      x_->max(hi.data(), D);
    }
    grid_ = {lo - Vec<D>::Constant(reach), hi + Vec<D>::Constant(reach)};
  }
  cells_.configure(grid_.lo, grid_.hi, reach);
  p_.registry.shrink_to_fit();
  // A restart builds the lists of the stopped run from where its particles were then (else the
  // first evaluation builds them): the run continues as if never stopped, bit for bit.
  listed_ = grid && restore_neighbours();
  if (m_.implicit_viscosity && !grid)
    for (std::size_t i = 0; i < p_.n_real; ++i) p_.viscous_acceleration[i] = Vec<D>::Zero();
  if (m_.integrator == IntegratorKind::isph && !grid) {
    // Incompressible: the density is rho0; the pressure starts from what the placement's density
    // says (hydrostatic where the scene set it), which the first projection corrects.
    for (std::size_t i = 0; i < p_.n_real; ++i) {
      p_.pressure[i] = eos_pressure(m_.eos, p_.density[i]);
      p_.density[i] = m_.rho0;
    }
  }
  if (m_.open_boundary && !grid) {  // ids are unique: the next new particle's is past every one
    if (m_.open_boundary->non_reflecting) {
      ledger_.outlet_level = m_.open_boundary->outlet_pressure;
      ledger_.outlet_speed = buffer_zones::outlet_mean_speed(p_, *m_.open_boundary, m_, 0.0);
    }
    ledger_.next_id = 0;
    for (std::size_t i = 0; i < p_.n_real; ++i) ledger_.next_id = std::max(ledger_.next_id, p_.id[i] + 1);
  }
  fresh_ = false;
  evaluate(t_);
}

// What is wrong with particle i: 0 nothing, -1 a non-finite state, a + 1 a fluid particle past the
// domain's closed sides along axis a (by more than half a spacing).
template <int D>
int Solver<D>::trouble(std::size_t i) const {
  const double tol = 0.5 * m_.dp;
  if (!(p_.position[i].allFinite() && p_.velocity[i].allFinite() && std::isfinite(p_.density[i]))) return -1;
  if (!p_.is_fluid(i)) return 0;
  for (int a = 0; a < D; ++a)
    if (!d_.periodic[a] && (p_.position[i][a] < d_.lo[a] - tol || p_.position[i][a] > d_.hi[a] + tol)) return a + 1;
  return 0;
}

template <int D>
void Solver<D>::report_trouble(std::size_t i) const {
  const int what = trouble(i);
  if (what < 0)
    throw SimulationError("non-finite position, velocity or density of " + describe(p_, i) +
                              " (likely cause: a time step above the stability limit, or an unstable parameter set)",
                          t_, step_, p_.id[i]);
  const int a = what - 1;
  throw SimulationError(describe(p_, i) + " left the domain through the " + std::string(1, "xyz"[a]) +
                            (p_.position[i][a] < d_.lo[a] ? "_min" : "_max") +
                            " side (a wall was penetrated or an open side crossed; likely cause: time step or "
                            "sound speed too small for the flow)",
                        t_, step_, p_.id[i]);
}

// Before every evaluation: the state check and, while no particle has moved half the lists' skin
// since they were built, the same lists with the particles' new positions (images refreshed from
// their sources); otherwise new lists (rebuild_neighbours). Positions stay unwrapped between
// rebuilds: a particle then lies up to half the skin past a periodic side, which its images match.
template <int D>
void Solver<D>::update_neighbours() {
  const auto t0 = Clock::now();
  const auto n = static_cast<std::int64_t>(p_.n_real);
  // One pass: the state check (the first particle in trouble, the smallest index whatever the
  // thread count), the pressure of the continuity density and the largest move since the lists.
  // Few parallel regions: each one waits for the slowest thread, which is long when another
  // process holds a core.
  const bool eos = m_.density == DensityModel::continuity && m_.integrator != IntegratorKind::isph;
  const bool listed = listed_ && list_.rows() == p_.n_real;
  const Field<Vec<D>>& at = p_.listed_position;
  std::int64_t first = n;
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(min : first) reduction(max : moved2) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (trouble(i) != 0) first = std::min(first, ii);
    if (eos) p_.pressure[i] = eos_pressure(m_.eos, p_.density[i]);
    if (listed) moved2 = std::max(moved2, (p_.position[i] - at[i]).squaredNorm());
  }
  bool reuse = listed && 4.0 * moved2 <= skin_ * skin_;
  if (x_) {  // every rank stops, and rebuilds, when one must
    double m[2] = {first < n ? 1.0 : 0.0, reuse ? 0.0 : 1.0};
    x_->max(m, 2);
    if (m[0] > 0.0) check_state(first < n ? first : -1);
    reuse = m[1] == 0.0;
  } else if (first < n) {
    report_trouble(static_cast<std::size_t>(first));
  }
  if (reuse) {
    if (x_) x_->refresh_halo(p_, evolving_fields());
    p_.refresh_all_images();
    cells_.refresh_positions(p_.position.data().data());
    ++reuses_;
  } else {
    rebuild_neighbours();
    ++rebuilds_;
  }
  seconds_.neighbours += seconds_since(t0);
}

// Periodic wrap, the particles of the run re-sorted by cell key for memory locality, images
// within the support plus the skin, the cells over all, and the lists.
template <int D>
void Solver<D>::rebuild_neighbours() {
  const auto n = static_cast<std::int64_t>(p_.n_real);
  const double reach = m_.support_radius() + skin_;
  p_.resize_images(0);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) d_.wrap(p_.position[static_cast<std::size_t>(ii)]);
  if (x_) x_->migrate(p_);  // the particles past this rank's slab to their owners
  if (auto bad = cells_.build(p_.position.data().data(), p_.n_real))
    throw SimulationError(describe(p_, *bad) + " is outside the neighbour grid", t_, step_, p_.id[*bad]);
  p_.registry.permute_sorted(cells_.order());
  int slab_axis = -1;  // several ranks: the halo brings the images along the slabs' axis
  if (x_) {
    x_->build_halo(p_, reach);
    if (x_->ranks() > 1) slab_axis = x_->axis();
  }
  build_periodic_images(p_, d_, reach, slab_axis);
  if (p_.n_total == p_.n_real) {
    cells_.adopt_permuted(p_.position.data().data());  // no images: the sorted particles are the list's
  } else if (auto bad = cells_.build(p_.position.data().data(), p_.n_total)) {
    throw SimulationError("periodic image of particle index " + std::to_string(*bad) + " is outside the neighbour grid",
                          t_, step_);
  }
  std::copy_n(p_.position.data().begin(), p_.n_real, p_.listed_position.data().begin());
  list_.build(p_, cells_, reach, pair_terms::pairs_once_slabs(m_));
  listed_ = true;
}

// The lists, images and cells of the last rebuild of a checkpointed run, from where its particles
// were then (listed_position; already in cell order, which a check confirms), then brought to the
// particles' present positions. False, with nothing built, for a checkpoint without them.
template <int D>
bool Solver<D>::restore_neighbours() {
  if (x_) return false;  // the slabs are cut afresh: the first evaluation builds the lists
  const Field<Vec<D>>& at = p_.listed_position;
  for (std::size_t i = 0; i < p_.n_real; ++i)
    if (!at[i].allFinite()) return false;
  const double reach = m_.support_radius() + skin_;
  p_.resize_images(0);
  std::swap(p_.position.data(), p_.listed_position.data());  // build on the listed positions
  bool sorted = !cells_.build(p_.position.data().data(), p_.n_real).has_value();
  for (std::size_t k = 0; sorted && k < p_.n_real; ++k) sorted = cells_.order()[k] == k;
  if (sorted) {
    build_periodic_images(p_, d_, reach);
    if (p_.n_total == p_.n_real) {
      cells_.adopt_permuted(p_.position.data().data());
    } else {
      sorted = !cells_.build(p_.position.data().data(), p_.n_total).has_value();
    }
  }
  if (sorted) list_.build(p_, cells_, reach, pair_terms::pairs_once_slabs(m_));
  std::swap(p_.position.data(), p_.listed_position.data());
  if (!sorted) {
    p_.resize_images(0);
    return false;
  }
  p_.refresh_all_images();
  cells_.refresh_positions(p_.position.data().data());
  return true;
}

template <int D>
void Solver<D>::evaluate(double t) {
  update_neighbours();
  const auto t0 = Clock::now();
  if (m_.open_boundary) {
    const auto& ob = *m_.open_boundary;
    buffer_zones::extrapolate(
        p_, cells_, ob, m_, t,
        ob.non_reflecting && std::isfinite(ledger_.outlet_level) ? ledger_.outlet_level : ob.outlet_pressure);
    if (p_.n_total > p_.n_real) p_.refresh_all_images();
  }
  // Verlet's leapfrog steps take the viscous terms at the previous step's velocity (not at the
  // Euler steps, nor at the first step, which is one).
  const bool lagged = m_.integrator == IntegratorKind::verlet && !verlet_euler_step();
  // Implicit viscosity: the laminar term is the solve's (see advance()).
  stats_ = compute_rates(p_, cells_, list_, m_, t, workspace_, lagged, !m_.implicit_viscosity);
  if (immersed_) {
    try {
      // Not in the force limit: in creeping flow viscosity and pressure balance a spread force
      // within the step, and its steps are bounded by the body's own limit (Body::max_step).
      immersed_(p_, cells_);
    } catch (const SimulationError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw SimulationError(std::string("immersed body: ") + e.what(), t_, step_);
    }
  }
  rates_t_ = t;
  pairs_total_ += stats_.pairs;
  seconds_.rates += seconds_since(t0);
  fresh_ = true;
}

template <int D>
int Solver<D>::implicit_solve(double dt) {
  const auto t0 = Clock::now();
  const auto s = implicit_.solve(p_, m_.implicit_tolerance, m_.implicit_max_iterations, x_.get());
  if (x_) p_.refresh_images(p_.velocity);  // the halo's solved velocities, which the walls' reaction reads
  seconds_.implicit += seconds_since(t0);
  if (!s.converged) {
    std::ostringstream msg;
    msg << "implicit viscosity solve (step of " << dt << " s) did not converge in " << m_.implicit_max_iterations
        << " iterations: residual " << s.residual << " > tolerance " << m_.implicit_tolerance
        << " (likely cause: a state already blowing up, or a tolerance below round-off)";
    throw SimulationError(msg.str(), t_, step_);
  }
  return s.iterations;
}

// One incompressible step (integrators/projection.hpp): v* from the rates at x^n (the pressure p^n
// included), the implicit viscosity by Crank-Nicolson, the pressure increment's projection on the
// same neighbours, then the positions. One neighbour search and one pair loop per step.
template <int D>
void Solver<D>::isph_step(double dt) {
  auto t0 = Clock::now();
  std::vector<Vec<D>> visc_old;  // implicit viscosity: L v^n per fluid row
  std::vector<Vec<D>> wall_old;  // and the walls' viscous reaction at v^n
  if (m_.implicit_viscosity) {
    implicit_.assemble(p_, list_, m_, 0.5 * dt);
    visc_old = implicit_.acceleration(p_);
    implicit_.wall_reaction(p_);
    wall_old.resize(p_.n_real);
    for (std::size_t i = 0; i < p_.n_real; ++i)
      if (!p_.is_fluid(i)) wall_old[i] = p_.viscous_acceleration[i];
    seconds_.implicit += seconds_since(t0);
  }
  t0 = Clock::now();
  integrators::projection_predict(p_, m_, t_, dt);
  seconds_.integrate += seconds_since(t0);
  if (m_.implicit_viscosity) {
    // Crank-Nicolson: (M + dt/2 L) v** = M (v* + dt/2 L v^n) + walls; fluid and walls then report the
    // mean of the old and the new viscous acceleration, the one the step applied.
    const auto& rows = implicit_.rows();
    for (std::size_t q = 0; q < rows.size(); ++q) p_.velocity[rows[q]] += (0.5 * dt) * visc_old[q];
    last_iterations_ = implicit_solve(0.5 * dt);
    total_iterations_ += static_cast<std::uint64_t>(last_iterations_);
    t0 = Clock::now();
    implicit_.wall_reaction(p_);
    for (std::size_t q = 0; q < rows.size(); ++q)
      p_.viscous_acceleration[rows[q]] = 0.5 * (p_.viscous_acceleration[rows[q]] + visc_old[q]);
    for (std::size_t i = 0; i < p_.n_real; ++i)
      if (!p_.is_fluid(i)) p_.viscous_acceleration[i] = 0.5 * (p_.viscous_acceleration[i] + wall_old[i]);
    seconds_.implicit += seconds_since(t0);
  }
  t0 = Clock::now();
  // Across ranks the divergence reads the halo's v* (the implicit solve has brought it already).
  if (x_ && !m_.implicit_viscosity) p_.refresh_images(p_.velocity);
  ppe_.assemble(p_, list_, m_, dt, t_, x_.get());
  last_pressure_ = ppe_.solve(p_, m_.pressure_tolerance, m_.pressure_max_iterations, x_.get());
  if (!last_pressure_.converged) {
    seconds_.pressure += seconds_since(t0);
    std::ostringstream msg;
    msg << "pressure Poisson solve (step of " << dt << " s) did not converge in " << m_.pressure_max_iterations
        << " iterations: residual " << last_pressure_.residual << " > tolerance " << m_.pressure_tolerance
        << " (likely cause: a state already blowing up, particles clumped, or a tolerance below round-off)";
    throw SimulationError(msg.str(), t_, step_);
  }
  total_pressure_iterations_ += static_cast<std::uint64_t>(last_pressure_.iterations);
  ppe_.project(p_, list_, m_, dt, x_.get());
  seconds_.pressure += seconds_since(t0);
  t0 = Clock::now();
  std::vector<Vec<D>> follow;  // next to immersed membranes: the positions follow the nodes' field
  if (p_.membrane_normal.active()) {
    p_.refresh_images(p_.velocity);
    p_.refresh_images(p_.velocity0);
    std::visit([&](auto shape) { follow = integrators::membrane_following<decltype(shape)>(p_, list_, m_.h, dt); },
               m_.kernel);
  }
  integrators::projection_correct(p_, m_, dt, m_.implicit_viscosity);
  for (std::size_t i = 0; i < follow.size(); ++i) p_.position[i] += follow[i];
  seconds_.integrate += seconds_since(t0);
}

// Several ranks: the lowest rank with a particle in trouble says what is wrong, and every rank
// throws it (each would otherwise wait for the others in the next exchange).
template <int D>
void Solver<D>::check_state(std::int64_t first_bad) {
  const int r = x_->first_rank_with(first_bad >= 0);
  if (r < 0) return;
  std::string what, id = "-1";
  if (x_->rank() == r) {
    try {
      report_trouble(static_cast<std::size_t>(first_bad));
    } catch (const SimulationError& e) {
      what = e.what();
      id = std::to_string(e.particle_id);
    }
  }
  what = x_->broadcast(what, r);
  id = x_->broadcast(id, r);
  throw SimulationError(what + " (on rank " + std::to_string(r) + ")", t_, step_, std::stoll(id));
}

// What a step can change in an imaged field between two neighbour rebuilds (a rebuild sends every
// imaged field with the halo; a pass between the rates refreshes its own field: the Adami wall
// state, the SPS stress, the summation density): the state, a moving particle's rate, the Verlet
// scheme's lagged velocity, the solute; the wall geometry where bodies move their markers, and the
// cells' compartments and viscosity. Mass, kind, id and body change only with the particle set,
// which rebuilds. 64 of the 169 bytes a halo particle of the 3D vessel carries at a rebuild.
template <int D>
std::vector<FieldBase*> Solver<D>::evolving_fields() {
  std::vector<FieldBase*> f = {&p_.position, &p_.velocity, &p_.density, &p_.pressure, &p_.solute};
  if (p_.position_rate.active()) f.insert(f.end(), {&p_.position_rate, &p_.wall_normal, &p_.wall_distance});
  if (m_.integrator == IntegratorKind::verlet) f.push_back(&p_.velocity0);
  if (m_.compartments) f.insert(f.end(), {&p_.compartment, &p_.viscosity});
  return f;
}

template <int D>
void Solver<D>::set_exchange(std::shared_ptr<RankExchange<D>> x) {
  if (m_.open_boundary) throw std::invalid_argument("open boundaries do not run across ranks yet");
  x_ = std::move(x);
  x_->distribute(p_, d_, m_.support_radius() + skin_);
  p_.halo_refresh = [this](FieldBase& f) { x_->refresh_halo(p_, f); };
  particles_changed();
}

template <int D>
bool Solver<D>::verlet_euler_step() const {
  return m_.verlet_reset_steps <= 1 || step_ % static_cast<std::uint64_t>(m_.verlet_reset_steps) == 0;
}

template <int D>
const RatesStats& Solver<D>::current_rates() {
  if (!fresh_) evaluate(t_);
  return stats_;
}

template <int D>
TimeStepLimits Solver<D>::limits() {
  const RatesStats& s = current_rates();
  // Incompressible, with immersed membranes: their spread forces and the pressure that balances them
  // within the step act as constraints in creeping flow (a particle is not accelerated freely by
  // them over the step, which the force limit assumes); the driving force alone bounds the step,
  // with the advection limit and the membranes' own (Body::max_step).
  double v[5] = {
      s.max_sound_speed, s.max_mu,
      m_.integrator == IntegratorKind::isph && immersed_ ? m_.body_acceleration(t_).norm() : s.max_fluid_acceleration,
      s.max_kinematic_viscosity, s.max_fluid_speed};
  if (x_) x_->max(v, 5);  // one step for every rank
  return time_step_limits(m_, std::max(v[0], m_.c0), v[1], v[2], v[3], v[4]);
}

template <int D>
double Solver<D>::advance(double dt_max) {
  const double dt = std::min(limits().min(), dt_max);
  if (!(dt > 0.0)) throw SimulationError("time step collapsed to " + std::to_string(dt) + " s", t_, step_);
  if (m_.integrator == IntegratorKind::isph) {
    isph_step(dt);
  } else if (m_.integrator == IntegratorKind::symplectic && m_.implicit_viscosity) {
    // Implicit midpoint (Crank-Nicolson) for the viscous term, with one operator L assembled on
    // the state at x^n: the predictor solves v' = v^n + dt/2 (a^n + L v') backward-Euler, and the
    // corrector takes v^{n+1} = v^n + dt (a' + L v') with that same L v' (viscous_acceleration).
    // Second order and A-stable: |amplification| <= 1 for every mode. (Re-evaluating L at x'
    // instead breaks that for the stiffest modes, which then grow by the operator's change.)
    auto t0 = Clock::now();
    implicit_.assemble(p_, list_, m_, 0.5 * dt);
    seconds_.implicit += seconds_since(t0);
    t0 = Clock::now();
    integrators::symplectic_predict(p_, m_, dt);
    seconds_.integrate += seconds_since(t0);
    last_iterations_ = implicit_solve(0.5 * dt);
    total_iterations_ += static_cast<std::uint64_t>(last_iterations_);
    implicit_.wall_reaction(p_);
    evaluate(t_ + 0.5 * dt);
    t0 = Clock::now();
    integrators::symplectic_correct(p_, m_, dt, /*implicit_viscosity=*/true);
    seconds_.integrate += seconds_since(t0);
  } else if (m_.integrator == IntegratorKind::symplectic) {
    auto t0 = Clock::now();
    integrators::symplectic_predict(p_, m_, dt);
    seconds_.integrate += seconds_since(t0);
    evaluate(t_ + 0.5 * dt);
    t0 = Clock::now();
    integrators::symplectic_correct(p_, m_, dt);
    seconds_.integrate += seconds_since(t0);
  } else {
    const auto t0 = Clock::now();
    integrators::verlet_step(p_, m_, dt, verlet_euler_step());
    seconds_.integrate += seconds_since(t0);
  }
  t_ += dt;
  ++step_;
  particle_steps_ += p_.n_real;
  // Open boundaries: particles past the inlet or the outlet plane change sides between steps; the
  // next evaluation then builds new lists.
  if (m_.open_boundary && m_.open_boundary->non_reflecting) {
    ledger_.outlet_level =
        buffer_zones::outlet_level(p_, *m_.open_boundary, m_, dt, ledger_.outlet_level, ledger_.outlet_speed);
  }
  if (m_.open_boundary && buffer_zones::transfer(p_, *m_.open_boundary, ledger_)) {
    listed_ = false;
    // The listed positions no longer describe lists of these particles: a checkpoint written now
    // must not restore them (restore_neighbours refuses non-finite ones), as this run rebuilds.
    if (p_.n_real > 0) p_.listed_position[0] = Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  fresh_ = false;
  return dt;
}

template <int D>
typename Solver<D>::MemoryUse Solver<D>::memory() const {
  MemoryUse m;
  m.fields = p_.registry.bytes();
  m.images = p_.image_bytes();
  m.cells = cells_.bytes();
  m.workspace = workspace_.bytes();
  m.lists = list_.bytes();
  return m;
}

template class Solver<2>;
template class Solver<3>;

}  // namespace hemosph::fluid

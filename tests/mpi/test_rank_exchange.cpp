// SPDX-License-Identifier: MIT
// The fluid across ranks (fluid/decomposition/mpi_slabs.hpp; issue 22): a shipped case run on this
// process's communicator (2 and 3 ranks in ctest, label mpi) against the same case run whole on
// every rank. The slabs change the order of each particle's neighbour sums only (the halo's
// particles come after the rank's own in the cell lists), so the states agree to round-off; the
// bound below is what round-off grows to over the steps run (measured and justified per case).
// Also: no particle is lost or doubled by migration, the counts balance, the re-cut moves the slabs
// when they drift, and a rank in trouble stops every rank with its message.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "app/case/reader.hpp"
#include "app/ranks/split_scene.hpp"
#include "app/scene.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/coupled_step.hpp"
#include "fluid/decomposition/mpi_slabs.hpp"
#include "fluid/simulation_error.hpp"

using namespace hemosph;

namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

template <int D>
struct Difference {
  std::size_t particles = 0;  // of the distributed run, gathered
  std::size_t matched = 0;    // found by id in the whole run
  double position = 0.0;      // largest |x - x_whole| (m)
  double velocity = 0.0;      // largest |v - v_whole| over the whole run's largest |v|
  double density = 0.0;       // largest |rho - rho_whole| / rho0
  double pressure = 0.0;      // largest |p - p_whole| (Pa)
  double speed = 0.0;         // the whole run's largest |v|
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  fluid::ExchangeCounters counters;
  // Free bodies (coupled runs): the largest difference of a body's state (position, orientation,
  // velocities: Bullet's state vector) from the whole run's, over that vector's largest magnitude;
  // and the split run's largest ledger residual over the steps.
  double body_state = 0.0;
  double ledger = 0.0, ledger_whole = 0.0;
  std::size_t free_bodies = 0;
  std::size_t straddling = 0;  // red cells with nodes on both sides of a cut between slabs (at the end)
};

// Runs `steps` steps of the case whole (every rank) and split over MPI_COMM_WORLD; compares on rank 0.
// coupled: through the coupling layer (coupling::coupled_step, as the run loop steps), the bodies
// moving under the fluid's forces.
// step_tolerance: how far the split run's steps may differ (relative), where the state does by more than round-off.
template <int D>
Difference<D> compare(const app::CaseReader& reader, int steps, double rebalance = 0.1, bool coupled = false,
                      double step_tolerance = 1e-9) {
  auto whole = app::build_scene<D>(reader);
  auto split = app::build_scene<D>(reader);
  auto exchange = std::make_shared<fluid::MpiSlabs<D>>(MPI_COMM_WORLD, 0, rebalance);
  split->solver->set_exchange(exchange);
  if (coupled)  // as the run splits the cells' steps and sums the immersed cells' weights
    split->coupling.share(exchange->rank(), exchange->ranks(), app::rank_coupling<D>(exchange));
  for (auto* s : {whole.get(), split.get()}) {
    if (coupled) s->coupling.publish(s->solver->particles());
    s->solver->initialize();
    if (coupled) s->coupling.collect(s->solver->particles(), true, s->solver->exchange());
  }
  const double inf = std::numeric_limits<double>::infinity();
  Difference<D> d;
  for (int s = 0; s < steps; ++s) {
    const double dt = coupled ? coupling::coupled_step(*whole->solver, whole->coupling) : whole->solver->advance(inf);
    const double dt_split =
        coupled ? coupling::coupled_step(*split->solver, split->coupling) : split->solver->advance(inf);
    EXPECT_NEAR(dt_split, dt, step_tolerance * dt) << "step " << s;  // the limits are reduced over the ranks
    d.ledger = std::max(d.ledger, split->coupling.ledger().residual());
    d.ledger_whole = std::max(d.ledger_whole, whole->coupling.ledger().residual());
  }
  for (std::size_t b = 0; b < whole->coupling.bodies().size(); ++b) {
    const auto a = whole->coupling.bodies()[b]->state(), c = split->coupling.bodies()[b]->state();
    if (a.empty()) continue;
    ++d.free_bodies;
    double top = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
      top = std::max(top, std::abs(a[k])), diff = std::max(diff, std::abs(a[k] - c[k]));
    d.body_state = std::max(d.body_state, diff / top);
    if constexpr (D == 3)
      if (const auto* cells = dynamic_cast<const coupling::CellMarkers*>(split->coupling.bodies()[b].get()))
        for (std::size_t c = 0; c < cells->count(); ++c) {
          double lo = 1e300, hi = -1e300;
          for (const auto& x : cells->cell(c).positions())
            lo = std::min(lo, x[0] * 1e-6), hi = std::max(hi, x[0] * 1e-6);
          // The slabs' edges, the domain's ends among them: a cell past an end of the periodic
          // axis lies across the wrap, between the last rank and the first.
          const auto& cuts = exchange->bounds();
          for (const double cut : cuts)
            if (lo < cut && cut < hi) ++d.straddling;
        }
  }
  fluid::ParticleSet<D> gathered;
  fluid::gather_particles(MPI_COMM_WORLD, split->solver->particles(), gathered);
  d.steps = split->solver->step_count();
  d.rebuilds = split->solver->neighbour_rebuilds();
  d.counters = exchange->counters();
  if (world_rank() != 0) return d;
  const auto& w = whole->solver->particles();
  std::map<std::uint32_t, std::size_t> by_id;
  for (std::size_t i = 0; i < w.n_real; ++i) {
    by_id[w.id[i]] = i;
    d.speed = std::max(d.speed, w.velocity[i].norm());
  }
  d.particles = gathered.n_real;
  const double rho0 = whole->solver->model().rho0;
  for (std::size_t k = 0; k < gathered.n_real; ++k) {
    const auto it = by_id.find(gathered.id[k]);
    if (it == by_id.end()) continue;
    ++d.matched;
    const std::size_t i = it->second;
    std::printf("worst id %u at %g %g %g kind fluid %d dx %g\n", gathered.id[k], w.position[i][0], w.position[i][1],
                D == 3 ? w.position[i][D - 1] : 0.0, (int)w.is_fluid(i), (gathered.position[k] - w.position[i]).norm());
    d.position = std::max(d.position, (gathered.position[k] - w.position[i]).norm());
    d.velocity = std::max(d.velocity, (gathered.velocity[k] - w.velocity[i]).norm());
    d.density = std::max(d.density, std::abs(gathered.density[k] - w.density[i]) / rho0);
    d.pressure = std::max(d.pressure, std::abs(gathered.pressure[k] - w.pressure[i]));
  }
  d.velocity /= d.speed;
  EXPECT_EQ(d.particles, w.n_real) << "migration lost or doubled particles";
  EXPECT_EQ(d.matched, w.n_real) << "some particles of the whole run are missing";
  return d;
}

app::CaseReader shipped(const std::string& file, const std::vector<std::string>& sets = {}) {
  return app::CaseReader(std::string(HEMOSPH_SOURCE_DIR) + "/" + file, sets);
}

// Round-off: each rate differs in its last bits (1e-16 relative) at each evaluation; in a viscous,
// stable flow the differences add and do not grow, so over the tests' 120-600 evaluations they stay
// below 1e-13, and 1e-12 (of the largest speed, of rho0, of the spacing) holds with room to spare.
template <int D>
void expect_round_off(const Difference<D>& d, double spacing) {
  EXPECT_LT(d.velocity, 1e-12);
  EXPECT_LT(d.density, 1e-12);
  EXPECT_LT(d.position, 1e-12 * spacing);
  EXPECT_GT(d.speed, 0.0);
}

template <int D>
void print(const char* name, const Difference<D>& d) {
  std::printf(
      "%s on %d ranks: %zu particles, %llu steps, %llu rebuilds; |dx| %.3g m, |dv|/vmax %.3g, "
      "|drho|/rho0 %.3g, |dp| %.3g Pa; rank 0: halo %llu bytes in %llu messages over %llu refreshes, %llu migrated, "
      "%llu re-cuts\n",
      name, world_size(), d.particles, static_cast<unsigned long long>(d.steps),
      static_cast<unsigned long long>(d.rebuilds), d.position, d.velocity, d.density, d.pressure,
      static_cast<unsigned long long>(d.counters.halo_bytes), static_cast<unsigned long long>(d.counters.halo_messages),
      static_cast<unsigned long long>(d.counters.halo_refreshes), static_cast<unsigned long long>(d.counters.migrated),
      static_cast<unsigned long long>(d.counters.rebalances));
}

// The cells' side of a coupled comparison.
template <int D>
void print_cells(const Difference<D>& d) {
  std::printf("  cells across a cut: %zu; state %.3g of its scale apart; ledger residual %.3g (whole run %.3g)\n",
              d.straddling, d.body_state, d.ledger, d.ledger_whole);
}

}  // namespace

// The Morris et al. (1997) start-up Poiseuille channel (periodic along the slabs' axis, dynamic
// walls) at L/40, 300 steps: the flow develops from rest. On two ranks the
// periodic axis gives each rank both of its halos from the other one.
TEST(RankExchange, PoiseuilleChannelMatchesTheWholeRunToRoundOff) {
  const auto d = compare<2>(shipped("cases/validation/poiseuille_2d.yaml"), 300);
  if (world_rank() != 0) return;
  print("poiseuille_2d", d);
  expect_round_off(d, 25e-6);
}

// The Taylor-Green vortex of cases/examples/taylor_green_2d.yaml carried across the slabs by a
// uniform drift of twice its amplitude (0.6 mm in 300 steps, more than half the box): particles
// migrate at every rebuild and wrap through the periodic ends; a rebalance fraction of 0 re-cuts the
// slabs whenever their counts differ at all. Fully periodic (images along y, of the halo too).
TEST(RankExchange, DriftingVortexMigratesAndRecutsAndMatchesTheWholeRun) {
  const auto reader = shipped("cases/examples/taylor_green_2d.yaml",
                              {"initial_conditions.velocity=[2*U - U*cos(2*pi*x/L)*sin(2*pi*y/L), "
                               "U*sin(2*pi*x/L)*cos(2*pi*y/L)]",
                               "particles.spacing=40 um"});
  const auto d = compare<2>(reader, 300, 0.0);
  if (world_rank() != 0) return;
  print("drifting taylor_green_2d", d);
  EXPECT_GT(d.counters.migrated, 100u);
  EXPECT_GT(d.counters.rebalances, 0u);
  EXPECT_GT(d.rebuilds, 10u);
  expect_round_off(d, 40e-6);  // a vortex at Re 1 is as stable as the channel
}

// The quick 75 % stenosis (3D tube, Adami walls, whose wall state is a pass between the rates
// that refreshes the halo's pressure, density and no-slip velocity), 60 steps.
TEST(RankExchange, StenosisWithAdamiWallsMatchesTheWholeRun) {
  const auto d = compare<3>(shipped("cases/vessels/stenosis_75_quick.yaml"), 60);
  if (world_rank() != 0) return;
  print("stenosis_75_quick", d);
  expect_round_off(d, 4e-6);
}

// A particle in trouble on one rank (a non-finite velocity) stops every rank with that rank's
// message: none waits for the others in the next exchange.
TEST(RankExchange, ARankInTroubleStopsEveryRankWithItsMessage) {
  auto scene = app::build_scene<2>(shipped("cases/validation/poiseuille_2d.yaml"));
  auto exchange = std::make_shared<fluid::MpiSlabs<2>>(MPI_COMM_WORLD, 0);
  scene->solver->set_exchange(exchange);
  scene->solver->initialize();
  auto& p = scene->solver->particles();
  const int last = world_size() - 1;
  if (world_rank() == last) {
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.is_fluid(i)) {
        p.velocity[i][0] = std::numeric_limits<double>::quiet_NaN();
        break;
      }
  }
  std::string message;
  try {
    for (int s = 0; s < 5; ++s) scene->solver->advance(std::numeric_limits<double>::infinity());
  } catch (const fluid::SimulationError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("non-finite position, velocity or density"), std::string::npos) << message;
  EXPECT_NE(message.find("(on rank " + std::to_string(last) + ")"), std::string::npos) << message;
}

// Fixed bodies split with the domain: the cylinder array (one cylinder of boundary particles per
// periodic cell, Sangani & Acrivos) at L/40 and the jittered porous matrix of darcy_matrix_2d on its
// quick 4 x 4 cell: the slabs cut through the obstacles, whose particles go with their slab.
TEST(RankExchange, ObstaclesAndAPorousMatrixSplitWithTheDomain) {
  const auto cylinders = compare<2>(shipped("cases/validation/cylinder_array_phi030_2d.yaml"), 100);
  const auto matrix = compare<2>(shipped("cases/porous/darcy_matrix_2d.yaml", {"domain.max=[0.8 mm, 0.8 mm]"}), 60);
  if (world_rank() != 0) return;
  print("cylinder_array_phi030_2d", cylinders);
  print("darcy_matrix_2d (4 x 4 grains)", matrix);
  expect_round_off(cylinders, 25e-6);
  expect_round_off(matrix, 10e-6);
}

// The implicit viscosity across ranks (a conjugate gradient over the ranks' rows, the halo's fluid
// as ghost columns): the start-up channel at 10x the explicit viscous step, solved to 1e-12 on both
// sides. The whole run solves with Eigen's CG, the split one with its own: the two stop at different
// iterates within the tolerance, so the states agree to the tolerance, not to round-off: 1e-12 of
// |b| per solve over 100 steps (200 solves), held at 1e-9 of the top speed and of rho0.
TEST(RankExchange, ImplicitViscosityChannelSolvesAcrossRanks) {
  const auto d = compare<2>(
      shipped("cases/validation/poiseuille_2d_implicit_10x.yaml", {"methods.implicit_tolerance=1e-12"}), 100);
  if (world_rank() != 0) return;
  print("poiseuille_2d_implicit_10x", d);
  EXPECT_LT(d.velocity, 1e-9);
  EXPECT_LT(d.density, 1e-9);
  EXPECT_LT(d.position, 1e-9 * 25e-6);
  EXPECT_GT(d.speed, 0.0);
}

// The incompressible step across ranks (methods.integrator: isph): the pressure Poisson equation
// with the halo's fluid as ghost columns and the halo's walls as their owners' unknowns
// (pressure/ppe_cummins_rudman_1999.hpp), solved by a BiCGSTAB over the ranks, with the implicit
// viscosity's conjugate gradient across ranks and Lind's shifting: the start-up channel (walls on
// both sides, periodic along the slabs) and the 75 % stenosis at R0/16 (the walls' pressure
// extrapolated through the throat, where the slabs cut it), 60 steps of each, both solves to 1e-12.
// On one rank the split run repeats the whole run bit for bit (the BiCGSTAB across ranks takes
// Eigen's steps in Eigen's order). Across ranks the dot products are summed in another order, and
// what that changes of the pressure solution is the round-off times the pressure equation's
// condition number (about 1e4 at R0/16): measured on the stenosis at 2 ranks, |dv|/vmax 3e-14 after
// the first step, 2e-9..5e-9 from the second to the 60th (flat, and the same with both tolerances at
// 1e-10 or 1e-14; without the implicit viscosity, whose 100x larger step makes each pressure
// increment 100x larger, 5e-14), 1e-8 at 3 ranks. Held at 5e-8 of the top speed, and the pressure at
// 5e-8 of the drive's pressure over the period, rho |g| L (1.2e-4 Pa and 1.44 Pa); the step (the
// force limit of the state) to 5e-8 alike, the positions to 1e-8 of the spacing.
TEST(RankExchange, IncompressibleStepsSolveThePressureAcrossRanks) {
  const std::vector<std::string> tight = {"methods.pressure_tolerance=1e-12", "methods.implicit_tolerance=1e-12"};
  auto longer = tight;  // 12 spacings along the slabs: 4 per slab of three ranks, more than the reach (3.3)
  longer.push_back("domain.max=[0.6 mm, 1 mm]");
  const auto channel = compare<2>(shipped("cases/validation/poiseuille_2d_isph.yaml", longer), 60, 0.1, false, 5e-8);
  auto narrowed = tight;
  narrowed.push_back("particles.spacing=1.25 um");
  const auto stenosis =
      compare<2>(shipped("cases/validation/stenosis_lubrication_75_2d_isph.yaml", narrowed), 60, 0.1, false, 5e-8);
  if (world_rank() != 0) return;
  print("poiseuille_2d_isph", channel);
  print("stenosis_lubrication_75_2d_isph (R0/16)", stenosis);
  for (const auto* d : {&channel, &stenosis}) {
    EXPECT_LT(d->velocity, 5e-8);
    EXPECT_GT(d->speed, 0.0);
  }
  EXPECT_LT(channel.pressure, 5e-8 * 1000 * 2.0e-4 * 0.6e-3);
  EXPECT_LT(stenosis.pressure, 5e-8 * 1025 * 8.8 * 160e-6);
  EXPECT_LT(channel.position, 1e-8 * 50e-6);
  EXPECT_LT(stenosis.position, 1e-8 * 1.25e-6);
}

// The implicit viscosity with Adami walls across ranks: a halo wall's no-slip velocity
// 2 v_w - sum_f c_wf v_f averages fluid beyond the halo, so it is its owner's, exchanged in each
// product (fluid/halo_walls.hpp), and each velocity component is solved by a BiCGSTAB over the
// ranks. The start-up channel of the test above with Adami walls, and the quick 75 % stenosis in
// 3D (its walls cut by the slabs through the throat) with the implicit viscosity. Both solves to
// 1e-12; as above the states agree to that, not to round-off: held at 1e-9.
TEST(RankExchange, ImplicitViscosityWithAdamiWallsSolvesAcrossRanks) {
  const auto channel = compare<2>(shipped("cases/validation/poiseuille_2d_implicit_10x.yaml",
                                          {"methods.implicit_tolerance=1e-12", "methods.wall_model=adami_2012"}),
                                  100);
  const auto stenosis = compare<3>(shipped("cases/vessels/stenosis_75_quick.yaml",
                                           {"methods.implicit_tolerance=1e-12", "methods.implicit_viscosity=true"}),
                                   40);
  if (world_rank() != 0) return;
  print("poiseuille_2d_implicit_10x, Adami walls", channel);
  print("stenosis_75_quick, implicit viscosity", stenosis);
  EXPECT_LT(channel.velocity, 1e-9);
  EXPECT_LT(channel.density, 1e-9);
  EXPECT_LT(channel.position, 1e-9 * 25e-6);
  EXPECT_GT(channel.speed, 0.0);
  EXPECT_LT(stenosis.velocity, 1e-9);
  EXPECT_LT(stenosis.density, 1e-9);
  EXPECT_LT(stenosis.position, 1e-9 * 4e-6);
  EXPECT_GT(stenosis.speed, 0.0);
}

// Immersed-boundary cells across ranks (cases/cells/rbc_capillary_isph.yaml at 0.8 um, 252
// vertices): every rank holds every node, weighs, spreads onto and interpolates from its own fluid
// only (a node taken at its periodic copy nearest to the rank's slab), and the weights'
// normalisations and the interpolated velocities are summed over the ranks; the cell placed across
// the periodic end (a cut at every rank count). 30 steps with the solves to 1e-12. Measured at 2
// ranks: the fluid velocity 3e-7 of the top speed after the first step, 1e-6 after 10 and 9e-7
// after 30, the nodes 8.6e-12 / 1.2e-10 / 3.7e-10 of the state's scale, the ledger at round-off;
// since the fluid next to a membrane follows the nodes' field (membrane_following.hpp: which
// particles follow is the weighed set, another choice round-off can flip), 2.1e-6 and 1.4e-9 after
// 30 steps at 2 ranks, 2.1e-6 and 1.5e-9 at 3.
// Two terms of the case amplify the summation order's round-off, each measured by switching it off
// for the first step: the pressure equation's density relaxation (gamma = 0.05: the fluid then
// agrees to 9e-16; in the cell-free Womersley pipe too, 1.3e-15 without it and 1.6e-9 with it: its
// right-hand side, gamma (rho_sum/rho0 - 1)/dt, is large against the start-up flow's, and the
// solve's error is the tolerance of that times the conditioning) and the shift kept tangential to the membrane (the
// normal of the node that weighs a particle most, a choice round-off can flip between two nearly equal weights:
// positions 2.3e-12 m apart, 3.5e-16 m without shifting). Held at 1e-5 (fluid) and 1e-8 (nodes).
TEST(RankExchange, ImmersedCellsAcrossRanksMoveAsInTheWholeRun) {
  const auto d =
      compare<3>(shipped("cases/cells/rbc_capillary_isph.yaml",
                         {"particles.spacing=0.8 um", "cell.vertices=252", "cells.at[0].center=[15.6 um, 0, 0]",
                          "methods.pressure_tolerance=1e-12", "methods.implicit_tolerance=1e-12"}),
                 30, 0.1, true, 5e-8);
  if (world_rank() != 0) return;
  print("rbc_capillary_isph (0.8 um)", d);
  print_cells(d);
  EXPECT_GE(d.straddling, 1u);
  EXPECT_LT(d.body_state, 1e-8);
  EXPECT_LT(d.ledger, 1e-12);
  EXPECT_LT(d.velocity, 1e-5);
  EXPECT_GT(d.speed, 0.0);
}

// Free bodies across ranks (issue 22): every rank advances each free rigid body from the marker
// forces of all ranks (coupling::CouplingLayer::collect) and moves the markers in its slab; the
// ledger adds every rank's sums. Jeffery's disc in Couette flow (2D, its markers cut by the slabs)
// and the freely moving sphere of the Hasimoto array (3D), 150 and 40 steps: the fluid and each
// body's state (position, orientation, velocities) agree with the whole run to round-off (the body
// integrates forces summed in another order: 1e-12 of the state's largest magnitude, as the fluid),
// and the ledger across ranks balances as the whole run's does (pair forces equal and opposite:
// residual at round-off, below 1e-12 in both).
TEST(RankExchange, FreeBodiesMoveAcrossRanksAsInTheWholeRun) {
  const auto disc = compare<2>(shipped("cases/validation/jeffery_disc_couette_2d.yaml"), 150, 0.1, true);
  const auto sphere = compare<3>(shipped("cases/validation/sphere_settling_hasimoto_3d.yaml"), 40, 0.1, true);
  if (world_rank() != 0) return;
  print("jeffery_disc_couette_2d", disc);
  print("sphere_settling_hasimoto_3d", sphere);
  const auto bodies = [](const auto& d) {
    std::printf("  free bodies %zu: state %.3g of its scale apart; ledger residual %.3g (whole run %.3g)\n",
                d.free_bodies, d.body_state, d.ledger, d.ledger_whole);
    EXPECT_EQ(d.free_bodies, 1u);
    EXPECT_LT(d.body_state, 1e-12);
    EXPECT_LT(d.ledger, 1e-12);
    EXPECT_LT(d.ledger_whole, 1e-12);
  };
  bodies(disc);
  bodies(sphere);
  expect_round_off(disc, 12.5e-6);
  expect_round_off(sphere, 41.6667e-6);
}

// Red cells across ranks (issue 22): every rank holds every cell (its Bullet membrane) and advances
// it from the marker forces of all ranks, the markers going with the slab they lie in; contact
// between cells is then every rank's own. The quick 75 % stenosis with 3 cells of 252 vertices
// (the explicit marker coupling), 150 steps: a cell lies across a slab edge (the one at x = 19.6 um
// reaches past the periodic end, across the wrap from the last rank to the first), its markers on
// two ranks; every node's position and velocity (the membranes' shapes and momentum) agree with the
// whole run to 1e-12 of the state's scale, and the ledger across ranks balances as the whole run's.
// The fluid's velocity differs by 1.8e-14 of the top speed at 25 steps, then by 4.4-4.6e-12 from
// step 50 to 300 (measured at 2 ranks: one jump, a pair at the edge of a range switching on the
// round-off of the markers' positions, and no growth after it): held at 1e-10.
TEST(RankExchange, RedCellsAcrossTheSlabsMoveAsInTheWholeRun) {
  const auto d = compare<3>(shipped("cases/vessels/stenosis_75_cells_quick.yaml"), 150, 0.1, true);
  if (world_rank() != 0) return;
  print("stenosis_75_cells_quick", d);
  print_cells(d);
  EXPECT_EQ(d.free_bodies, 1u);  // the cells are one body of the layer
  EXPECT_GE(d.straddling, 1u);
  EXPECT_LT(d.body_state, 1e-12);
  EXPECT_LT(d.ledger, 1e-12);
  EXPECT_LT(d.ledger_whole, 1e-12);
  EXPECT_LT(d.velocity, 1e-10);
  EXPECT_LT(d.density, 1e-12);
  EXPECT_LT(d.position, 1e-12 * 0.8e-6);
  EXPECT_GT(d.speed, 0.0);
}

// SPDX-License-Identifier: MIT
// The immersed-boundary coupling (coupling/immersed_boundary_peskin_2002.hpp,
// coupling/implicit_node_drag.hpp, cells.coupling: immersed_boundary): the interpolation carries a
// node exactly with a uniform flow, spreading and interpolation exchange momentum and power without
// loss, the implicit node drag keeps a stiff membrane stable far past the explicit limit, and in a
// capillary the inertia-free cell balances its ledger and moves with the flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "bodies/cells/evans_fung_1972.hpp"
#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/red_blood_cell.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/immersed_boundary_peskin_2002.hpp"
#include "coupling/implicit_node_drag.hpp"
#include "fluid/solver.hpp"

using namespace hemosph;

namespace {

// A periodic 6 um cube of fluid on a jittered lattice (dp = 0.5 um) with random velocities.
std::unique_ptr<fluid::Solver<3>> fluid_box(unsigned seed, const fluid::Vec<3>& uniform, double noise) {
  fluid::Model<3> m;
  m.dp = 0.5e-6;
  m.h = 1.3 * m.dp;
  m.rho0 = 1000.0;
  m.c0 = 0.05;
  m.eos = fluid::eos::Tait{m.rho0, m.c0, 7.0, 0.0};
  fluid::Domain<3> d;
  d.hi = fluid::Vec<3>::Constant(6e-6);
  d.periodic.fill(true);
  auto s = std::make_unique<fluid::Solver<3>>(m, d);
  auto& p = s->particles();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 12; ++k) {
        const fluid::Vec<3> x =
            m.dp * (fluid::Vec<3>(i + 0.5, j + 0.5, k + 0.5) + 0.2 * fluid::Vec<3>(u(rng), u(rng), u(rng)));
        // Masses and densities vary by 10 %: the weights V_i = m_i / rho_i are not all equal.
        const auto n = s->particles().add(fluid::Kind::fluid, x, m.rho0 * 1.25e-19 * (1.0 + 0.2 * u(rng)),
                                          m.rho0 * (1.0 + 0.2 * u(rng)), 1e-3);
        p.velocity[n] = uniform + noise * fluid::Vec<3>(u(rng), u(rng), u(rng));
      }
  s->initialize();
  for (std::size_t i = 0; i < p.n_real; ++i) p.velocity0[i] = p.velocity[i];
  return s;
}

std::vector<fluid::Vec<3>> random_nodes(unsigned seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-3e-6, 9e-6);  // unwrapped: across the periodic sides too
  std::vector<fluid::Vec<3>> x(n);
  for (auto& q : x) q = fluid::Vec<3>(u(rng), u(rng), u(rng));
  return x;
}

}  // namespace

TEST(ImmersedBoundary, UniformFlowCarriesEveryNodeExactly) {
  // Shepard-normalised weights sum to one, so a uniform velocity is interpolated exactly, at any
  // node position (also outside the box, through the periodic wrap) and for unequal particle
  // volumes: round-off only (1e-15 of |u|; 1e-13 allows ~70 terms of rounding).
  const fluid::Vec<3> u0(1.3e-3, -0.4e-3, 0.7e-3);
  auto s = fluid_box(3, u0, 0.0);
  coupling::ImmersedBoundary<3> ib;
  const auto x = random_nodes(5, 200);
  ASSERT_EQ(ib.weigh(s->particles(), s->cell_list(), s->domain(), s->model(), x), -1);
  const auto U = ib.interpolate(s->particles());
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_GT(ib.support(k), 20u);
    EXPECT_LT((U[k] - u0).norm(), 1e-13 * u0.norm()) << "node " << k;
  }
}

TEST(ImmersedBoundary, SpreadingConservesMomentumAndPower) {
  // sum_i m_i a_i = sum_k F_k and sum_k F_k . U_k = sum_i m_i a_i . u_i: the two operators are each
  // other's transpose (round-off: 1e-12 relative over a few thousand terms).
  auto s = fluid_box(4, fluid::Vec<3>(1e-3, 0, 0), 2e-3);
  auto& p = s->particles();
  coupling::ImmersedBoundary<3> ib;
  const auto x = random_nodes(6, 150);
  ASSERT_EQ(ib.weigh(p, s->cell_list(), s->domain(), s->model(), x), -1);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0.0, 1e-12);
  std::vector<fluid::Vec<3>> F(x.size());
  fluid::Vec<3> total = fluid::Vec<3>::Zero();
  double magnitude = 0.0;
  for (auto& f : F) {
    f = fluid::Vec<3>(g(rng), g(rng), g(rng));
    total += f;
    magnitude += f.norm();
  }
  std::vector<fluid::Vec<3>> a0(p.n_real);
  for (std::size_t i = 0; i < p.n_real; ++i) a0[i] = p.acceleration[i];
  ib.spread(p, F);
  fluid::Vec<3> gained = fluid::Vec<3>::Zero();
  double power_fluid = 0.0, power_nodes = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const fluid::Vec<3> ma = p.mass[i] * (p.acceleration[i] - a0[i]);
    gained += ma;
    power_fluid += ma.dot(p.velocity[i]);
  }
  const auto U = ib.interpolate(p);
  double power_scale = 0.0;
  for (std::size_t k = 0; k < F.size(); ++k) {
    power_nodes += F[k].dot(U[k]);
    power_scale += F[k].norm() * U[k].norm();
  }
  EXPECT_LT((gained - total).norm(), 1e-12 * magnitude);
  EXPECT_LT((ib.on_fluid() - total).norm(), 1e-12 * magnitude);
  EXPECT_LT(std::abs(power_fluid - power_nodes), 1e-12 * power_scale);
}

namespace {

// A resting cell (252 vertices) whose nodes are displaced at random by 0.02 um: the fastest modes
// of its membrane are excited. The "fluid" is a local drag zeta_t per node, U = F(X0) / zeta_t, the
// explicit response the interpolated velocity stands for.
struct PerturbedCell {
  bodies::MembraneMesh mesh = bodies::make_evans_fung_mesh(5);
  bodies::MembraneModel model;
  std::unique_ptr<bodies::RedBloodCell> cell;
  PerturbedCell() {
    model.membrane_viscosity = 0.0;
    cell = std::make_unique<bodies::RedBloodCell>(mesh, model);
    auto x = cell->positions();
    std::mt19937_64 rng(2);
    std::normal_distribution<double> g(0.0, 0.02);
    for (auto& q : x) q += Eigen::Vector3d(g(rng), g(rng), g(rng));
    cell->set_positions(x);
  }
  double energy() {
    double e = 0.0;
    cell->membrane_forces(&e);
    return e;
  }
  // n steps of dt (us) with the node drag zeta_t; zeta: the implicit drag (0: explicit).
  double relax(double dt, double zeta_t, double zeta, int n) {
    auto force = [this](const bodies::Positions& x, bodies::Positions& f) {
      cell->set_positions(x);
      f = cell->membrane_forces();
    };
    for (int s = 0; s < n; ++s) {
      const bodies::Positions X0 = cell->positions();
      const bodies::Positions F0 = cell->membrane_forces();
      bodies::Positions U(X0.size()), X;
      for (std::size_t i = 0; i < X0.size(); ++i) U[i] = F0[i] / zeta_t;
      if (zeta > 0.0) {
        coupling::implicit_node_drag(X, X0, U, dt, zeta, force);
      } else {
        X = X0;
        for (std::size_t i = 0; i < X0.size(); ++i) X[i] += dt * U[i];
      }
      cell->set_positions(X);
      if (!std::isfinite(energy()) || energy() > 1e3) return energy();
    }
    return energy();
  }
};

}  // namespace

TEST(ImplicitNodeDrag, UniformMotionIsExactInOneIteration) {
  // F is invariant under translation: X0 + dt U with a uniform U solves the equation exactly, and
  // K U = 0 makes the linear solve's first iterate land on it (to the differencing's accuracy).
  PerturbedCell c;
  const bodies::Positions X0 = c.cell->positions();
  const bodies::Positions U(X0.size(), Eigen::Vector3d(1e-3, 2e-3, -5e-4));  // um/us
  bodies::Positions X;
  auto force = [&c](const bodies::Positions& x, bodies::Positions& f) {
    c.cell->set_positions(x);
    f = c.cell->membrane_forces();
  };
  const auto r = coupling::implicit_node_drag(X, X0, U, 10.0, 1e-3, force);  // linear tolerance 1e-6
  EXPECT_FALSE(r.truncated);
  EXPECT_LE(r.cg, 10);  // (I + c K) U = U: one iteration; a few more on the differencing noise (measured 5)
  for (std::size_t i = 0; i < X.size(); ++i)
    EXPECT_LT((X[i] - X0[i] - 10.0 * U[i]).norm(), 1e-6 * 0.023);  // of the 0.023 um move
}

TEST(ImplicitNodeDrag, StiffMembraneStaysStableFarPastTheExplicitLimit) {
  // Node drag zeta_t = 1e-3 nN us/um (mu h of plasma at h = 1 um). The explicit update is stable
  // below dt = 2 zeta_t / lambda_max; k_full (the membrane's Gershgorin bound with the global area
  // and volume terms, from its stable explicit step and node masses) bounds lambda_max, so
  // dt_e = 2 zeta_t / k_full is on the stable side. At 4 dt_e the explicit update blows up (the
  // failure this scheme removes); the implicit drag with zeta = 0.3 zeta_t (<= 2 zeta_t: the
  // stable side) at 30 dt_e keeps the energy bounded by its start (1 % for the Newton tolerance).
  const double zeta_t = 1e-3;
  PerturbedCell probe;
  double m_max = 0.0;
  for (std::size_t i = 0; i < probe.cell->nodes(); ++i) m_max = std::max(m_max, probe.cell->node_mass(i));
  const double omega = 1.0 / probe.cell->stable_time_step();  // RedBloodCell: dt_s = 1 / omega_max
  const double dt_e = 2.0 * zeta_t / (m_max * omega * omega);
  const double e0 = probe.energy();
  ASSERT_GT(e0, 0.0);
  PerturbedCell explicit_run, implicit_run, slow;
  EXPECT_LT(slow.relax(0.5 * dt_e, zeta_t, 0.0, 60), e0);                 // explicit below its limit
  EXPECT_GT(explicit_run.relax(4.0 * dt_e, zeta_t, 0.0, 60), 10.0 * e0);  // explicit past it
  const double e_implicit = implicit_run.relax(30.0 * dt_e, zeta_t, 0.3 * zeta_t, 60);
  EXPECT_TRUE(std::isfinite(e_implicit));
  EXPECT_LT(e_implicit, 1.01 * e0);
}

TEST(ImmersedBoundaryCell, CapillaryBalancesTheLedgerAndFollowsTheFlow) {
  // cases/cells/rbc_capillary_isph.yaml at 0.8 um / 252 vertices, 1.5 ms (650 steps of 2.3 us): the
  // cell moves downstream with the flow (~1.2 mm/s: 1-2.5 um), the spread balances the fluid's reaction
  // on the nodes to round-off (the ledger; 1e-12 leaves room for the sums' order), and the volume,
  // held by the incompressible interior, stays within 1 %. Fluid particles 0.25 um or more from the
  // membrane that change side (winding number) are counted and printed, not held at zero: this
  // coupling leaks (measured 16 of 166 interior particles in 3 ms at these steps, 2 in 300 steps of
  // 10 us; docs/isph.md).
  const app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/cells/rbc_capillary_isph.yaml",
                          {"particles.spacing=0.8um", "cell.vertices=252", "time.end=1.5ms"});
  auto scene = app::build_scene<3>(r);
  auto& solver = *scene->solver;
  auto& p = solver.particles();
  solver.initialize();
  scene->coupling.collect(p);
  const auto& cells = *scene->cells->markers;
  ASSERT_TRUE(cells.immersed());
  auto sides = [&](std::vector<int>& side) {
    const auto v = cells.cell(0).positions();
    const Eigen::Vector3d c = cells.cell(0).measure().centroid;
    side.assign(p.n_real, -1);
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      Eigen::Vector3d x = p.position[i] / 1e-6;
      x.x() -= 16.0 * std::round((x.x() - c.x()) / 16.0);  // periodic x (16 um)
      double nearest = 1e300;
      for (const auto& q : v) nearest = std::min(nearest, (q - x).norm());
      if (nearest < 0.25) continue;  // touching the membrane: either side of a triangle's chord
      side[p.id[i]] = bodies::winding_number(v, cells.cell(0).rest(), x) > 0.5 ? 1 : 0;
    }
  };
  std::vector<int> before, after;
  sides(before);
  EXPECT_GT(std::count(before.begin(), before.end(), 1), 80);  // the interior is fluid (~180 points)
  const double x0 = cells.cell(0).measure().centroid.x();
  double worst = 0.0;
  while (solver.time() < 1.5e-3) {
    coupling::coupled_step(solver, scene->coupling, 1e9);
    worst = std::max(worst, scene->coupling.ledger().residual());
  }
  sides(after);
  long crossed = 0;
  for (std::size_t id = 0; id < before.size(); ++id)
    if (before[id] >= 0 && after[id] >= 0 && before[id] != after[id]) ++crossed;
  std::printf("fluid particles that changed side of the membrane: %ld of %ld inside\n", crossed,
              static_cast<long>(std::count(before.begin(), before.end(), 1)));
  EXPECT_LT(worst, 1e-12);
  // Fluid next to the membrane moves with the nodes' field (fluid/integrators/membrane_following.hpp):
  // measured 0 crossings of 166, 8 with each particle on its own velocity.
  EXPECT_LE(crossed, 2);
  const double moved = cells.cell(0).measure().centroid.x() - x0;  // um
  EXPECT_GT(moved, 1.0);
  EXPECT_LT(moved, 2.5);
  EXPECT_LT(std::abs(cells.cell(0).measure().volume_ratio - 1.0), 0.01);
}

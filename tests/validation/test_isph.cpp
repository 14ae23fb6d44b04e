// SPDX-License-Identifier: MIT
// Incompressible SPH by projection (fluid/pressure/ppe_cummins_rudman_1999, integrators/projection):
// the Poisson operator over fluid pairs is symmetric with zero row sums (it sees differences of
// pressure only), positive semi-definite; one projection removes the divergence of a compressive
// field and leaves a solenoidal one alone; results do not depend on the thread count; the walls
// carry the driving force at steady state (the force ledger); the validation cases pass within
// 1.5x of the explicit runs' errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <numbers>
#include <random>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "fluid/solver.hpp"
#include "tests/fluid/jittered_lattice.hpp"
#include "tests/validation/quick_case.hpp"

using namespace hemosph;
using namespace hemosph::fluid;

namespace {

// A fully periodic 2D box of n x n fluid particles (1 um apart, plasma-like), at rest, on a lattice
// jittered by 0.1 dp (jitter = true) or on the lattice itself.
std::unique_ptr<Solver<2>> periodic_box(int n, unsigned seed, bool jitter = true) {
  Model<2> m;
  m.dp = 1e-6;
  m.h = 1.3 * m.dp;
  m.kernel = kernels::WendlandC2{};
  m.rho0 = 1000.0;
  m.c0 = 0.1;
  m.eos = eos::Tait{m.rho0, m.c0, 7.0, 0.0};
  m.viscosity = ViscosityModel::morris_1997;
  m.implicit_viscosity = true;
  m.integrator = IntegratorKind::isph;
  m.diffusion = DensityDiffusion::none;
  m.pressure_tolerance = 1e-8;
  Domain<2> d;
  d.lo = Vec<2>::Zero();
  d.hi = Vec<2>::Constant(n * m.dp);
  d.periodic.fill(true);
  auto s = std::make_unique<Solver<2>>(m, d);
  std::mt19937_64 rng(seed);
  if (jitter) {
    add_jittered_lattice(*s, n, 0.0, rng, [](std::mt19937_64&) { return 1.2e-3; });
    return s;
  }
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      s->particles().add(Kind::fluid, Vec<2>((a + 0.5) * m.dp, (b + 0.5) * m.dp), m.rho0 * m.dp * m.dp, m.rho0, 1.2e-3);
  return s;
}

// The kernel-sum divergence -1/rho_i sum_j m_j (v_i - v_j) . grad W_ij of every particle: its RMS,
// and its amplitude in the mode cos kx (2/N sum_i div_i cos k x_i).
struct Divergence {
  double rms, mode;
};
Divergence divergence(const Solver<2>& s, double k) {
  const auto& p = s.particles();
  const double L = s.domain().hi[0];
  const auto W = Kernel<kernels::WendlandC2, 2>(s.model().h);
  double sum = 0.0, mode = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    double div = 0.0;
    for (std::size_t j = 0; j < p.n_real; ++j) {
      if (j == i) continue;
      Vec<2> r = p.position[i] - p.position[j];
      for (int a = 0; a < 2; ++a) r[a] -= L * std::round(r[a] / L);  // nearest periodic image
      const double rr = r.norm();
      if (rr >= W.radius()) continue;
      div -= p.mass[j] / p.density[i] * (p.velocity[i] - p.velocity[j]).dot(W.gradient_factor(rr) * r);
    }
    sum += div * div;
    mode += div * std::cos(k * p.position[i][0]);
  }
  const auto n = static_cast<double>(p.n_real);
  return {std::sqrt(sum / n), 2.0 * mode / n};
}

}  // namespace

TEST(Isph, PoissonOperatorOverFluidIsSymmetricWithZeroRowSums) {
  auto s = periodic_box(12, 3);
  s->initialize();
  // A compressive field, so that the step assembles and solves.
  for (std::size_t i = 0; i < s->particles().n_real; ++i)
    s->particles().velocity[i] = {1e-4 * std::sin(2.0 * std::numbers::pi * s->particles().position[i][0] / 12e-6), 0.0};
  s->advance(1e-6);
  const Eigen::MatrixXd A = Eigen::MatrixXd(s->pressure_equation().matrix());
  ASSERT_EQ(A.rows(), 144);
  const double scale = A.cwiseAbs().maxCoeff();
  // m_i k_ij = 8 m_i m_j / (rho_i + rho_j)^2 (...) is symmetric in i and j: to round-off of one product.
  EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-13 * scale);
  // Differences of pressure only: each row sums to the null-space shift, 1e-10 of its diagonal.
  for (Eigen::Index i = 0; i < A.rows(); ++i) EXPECT_NEAR(A.row(i).sum(), 1e-10 * A(i, i), 1e-12 * A(i, i)) << i;
  // Positive semi-definite: the smallest eigenvalue is the shifted constant mode, ~1e-10 of the diagonal.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (A + A.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  EXPECT_LT(eig.eigenvalues().minCoeff(), 1e-8 * A.diagonal().mean());
  EXPECT_GT(eig.eigenvalues()(1), 1e-3 * A.diagonal().mean());  // the next mode is a real one
}

TEST(Isph, ProjectionRemovesDivergenceAndKeepsSolenoidalFlow) {
  const double L = 16e-6, U = 1e-4, k = 2.0 * std::numbers::pi / L;
  for (bool jitter : {false, true}) {
    // Compressive: v = U (sin kx, 0), divergence U k cos kx. Measured: its amplitude in the
    // cos kx mode and the RMS of the whole discrete divergence, before and after one step short
    // enough (1e-9 s) that viscosity and motion leave the field as it is.
    auto s = periodic_box(16, 5, jitter);
    s->initialize();
    for (std::size_t i = 0; i < s->particles().n_real; ++i)
      s->particles().velocity[i] = {U * std::sin(k * s->particles().position[i][0]), 0.0};
    const auto before = divergence(*s, k);
    EXPECT_NEAR(before.mode, U * k, 0.1 * U * k) << jitter;  // the kernel sum resolves the mode to a few per cent
    s->advance(1e-9);
    const auto after = divergence(*s, k);
    for (int q = 0; q < 5; ++q) s->advance(1e-9);  // each step projects what the last one left
    const auto later = divergence(*s, k);
    std::printf("jitter %d: mode %.4g -> %.4g -> %.4g, RMS %.4g -> %.4g -> %.4g (U k = %.4g)\n", int(jitter),
                before.mode, after.mode, later.mode, before.rms, after.rms, later.rms, U * k);
    // The projection is approximate: the divergence of the pressure gradient is not the Laplacian
    // of the equation. Measured in one step: on the lattice the mode falls 13x and the RMS 13x (16
    // particles per wavelength); on the jittered lattice the mode 17x and the RMS 5.8x (the
    // jitter's grid-scale divergence is what no smooth pressure removes). Repeated projections
    // converge: five more steps take the jittered RMS down 16x and the mode 1400x. Bounds: a
    // margin of 1.5 to 3 on each measurement.
    EXPECT_LT(std::abs(after.mode), std::abs(before.mode) / (jitter ? 10.0 : 8.0)) << jitter;
    EXPECT_LT(after.rms, before.rms / (jitter ? 4.0 : 8.0)) << jitter;
    EXPECT_LT(later.rms, before.rms / 10.0) << jitter;
    EXPECT_LT(std::abs(later.mode), std::abs(before.mode) / 500.0) << jitter;
  }
  // Solenoidal shear: v = U (0, sin kx) has no divergence on the lattice; the projection must not touch it.
  {
    auto s = periodic_box(16, 5, false);
    s->initialize();
    for (std::size_t i = 0; i < s->particles().n_real; ++i)
      s->particles().velocity[i] = {0.0, U * std::sin(k * s->particles().position[i][0])};
    std::vector<Vec<2>> v0(s->particles().velocity.data().begin(),
                           s->particles().velocity.data().begin() + static_cast<long>(s->particles().n_real));
    s->advance(1e-9);
    double change = 0.0;
    for (std::size_t i = 0; i < s->particles().n_real; ++i)
      change = std::max(change, (s->particles().velocity[i] - v0[i]).norm());
    // Viscous decay over 1e-9 s is nu k^2 dt = 2e-4 of U; the pressure correction adds nothing
    // (a divergence of round-off). 1e-3 U bounds both.
    EXPECT_LT(change, 1e-3 * U);
  }
}

TEST(Isph, SameResultForOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = periodic_box(48, 7);  // 2304 rows: the assembly and Eigen's product run in parallel
    s->initialize();
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1e-4);
    for (std::size_t i = 0; i < s->particles().n_real; ++i) s->particles().velocity[i] = {g(rng), g(rng)};
    for (int k = 0; k < 5; ++k) s->advance(1e-7);
    EXPECT_GT(s->total_pressure_iterations(), 5u);
    std::vector<double> v;
    for (std::size_t i = 0; i < s->particles().n_real; ++i)
      for (int a = 0; a < 2; ++a) v.push_back(s->particles().velocity[i][a]), v.push_back(s->particles().pressure[i]);
    return v;
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << k;
}

// Creeping flow in a periodic box of particles jittered by 0.1 dp (19 % summation-density error:
// far rougher than any run's), with random velocities of 0.1 mm/s (Re ~ 1e-4): the fluid's
// internal pressure forces cancel (the difference form's sum is removed uniformly), so momentum
// is kept to round-off, and the motion the jitter's pressure noise drives decays instead of
// growing (measured: max speed 1.7e-4 m/s after 40 steps, 4.0e-5 after 200).
TEST(Isph, MomentumAndSpuriousCurrentsInACreepingFlowBox) {
  auto s = periodic_box(24, 13);
  s->initialize();
  std::mt19937_64 rng(13);
  std::normal_distribution<double> g(0.0, 1e-4);
  for (std::size_t i = 0; i < s->particles().n_real; ++i) s->particles().velocity[i] = {g(rng), g(rng)};
  const Vec<2> P0 = total_momentum(s->particles());
  double scale = 0.0;  // sum |m v|: the size of the terms that cancel
  for (std::size_t i = 0; i < s->particles().n_real; ++i)
    scale += s->particles().mass[i] * s->particles().velocity[i].norm();
  auto max_speed = [&] {
    double v = 0.0;
    for (std::size_t i = 0; i < s->particles().n_real; ++i) v = std::max(v, s->particles().velocity[i].norm());
    return v;
  };
  for (int k = 0; k < 40; ++k) s->advance(1e9);
  const double v40 = max_speed();
  for (int k = 40; k < 200; ++k) s->advance(1e9);
  const double v200 = max_speed();
  std::printf("max speed %.3g m/s after 40 steps, %.3g after 200; momentum change / sum |m v| = %.3g\n", v40, v200,
              (total_momentum(s->particles()) - P0).norm() / scale);
  // Round-off of the pressure forces, which are far larger than the momentum here (the noise of a
  // 19 % density error): measured 1.2e-9 of sum |m v| over 200 steps; without the momentum
  // correction the change was 1.35 (the box drifted as a whole).
  EXPECT_LT((total_momentum(s->particles()) - P0).norm(), 1e-7 * scale);
  EXPECT_LT(v200, 0.5 * v40);  // measured 0.24
}

// At steady state the walls carry the whole driving force (the pressure and viscous reactions of
// the projection and the implicit solve, as the coupling layer reads them), and the fluid's
// momentum is steady: the ledger of the incompressible step balances. In the straight channel by
// shear alone; in the 75 % stenosis mostly by the pressure on the stenosis's slopes (form drag),
// which the walls' symmetric-form reaction carries (with the difference form's reaction alone they
// carried 43 % of it).
TEST(Isph, WallsCarryTheDrivingForceAtSteadyState) {
  struct Case {
    const char* file;
    std::vector<std::string> sets;
    double end, max_step;
  };
  // Steady to 4e-7 (Poiseuille, 1.5 viscous times) and to e^-10 (the stenosis, 1.5 ms against its
  // e-folding time 0.14 ms): what the last step still adds is far below 1e-3 of the force.
  for (const Case& c : {Case{"poiseuille_2d_isph", {}, 1.5, 7.5e-3},
                        Case{"stenosis_lubrication_75_2d_isph", {"particles.spacing=2 um"}, 1.5e-3, 1e-5}}) {
    const app::CaseReader r(std::string(HEMOSPH_SOURCE_DIR "/cases/validation/") + c.file + ".yaml", c.sets);
    auto scene = app::build_scene<2>(r);
    auto& s = *scene->solver;
    s.initialize();
    while (s.time() < c.end) s.advance(c.max_step);
    const auto& p = s.particles();
    double drive = 0.0, wall = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.is_fluid(i))
        drive += p.mass[i] * s.model().body_force.at(s.time())[0];
      else
        wall += p.mass[i] * p.acceleration[i][0];
    }
    std::printf("%s: wall force / driving force = %.6f\n", c.file, wall / drive);
    EXPECT_NEAR(wall, drive, 1e-3 * drive) << c.file;
  }
}

// Every row within its tolerance and within 1.5x of the explicit run's error at the same
// resolution (the "/ baseline" rows); values printed.
TEST(Isph, PoiseuilleQuickCasePasses) { expect_quick_case_passes("poiseuille_2d_isph", 16); }
TEST(Isph, CouetteQuickCasePasses) { expect_quick_case_passes("couette_2d_isph", 16); }
TEST(Isph, WomersleyAlpha3QuickCasePasses) { expect_quick_case_passes("womersley_channel_2d_isph", 16); }
TEST(Isph, Poiseuille3DQuickCasePasses) { expect_quick_case_passes("poiseuille_3d_isph", 8); }
TEST(Isph, CylinderArrayQuickCasePasses) { expect_quick_case_passes("cylinder_array_phi020_2d_isph", 5); }
TEST(Isph, Stenosis75QuickCasePasses) { expect_quick_case_passes("stenosis_lubrication_75_2d_isph", 8); }
TEST(Isph, CylinderArraysAtEverySolidFractionQuickCasesPass) {
  for (const char* phi : {"010", "030", "040", "050", "060"})
    expect_quick_case_passes(std::string("cylinder_array_phi") + phi + "_2d_isph", 5);
}
TEST(Isph, WomersleyLowAlphaQuickCasePasses) { expect_quick_case_passes("womersley_channel_lowalpha_2d_isph", 16); }
TEST(Isph, WomersleyPipeQuickCasePasses) { expect_quick_case_passes("womersley_pipe_3d_isph", 16); }
TEST(Isph, SphereArrayQuickCasePasses) { expect_quick_case_passes("sphere_array_hasimoto_3d_isph", 4); }
// A free rigid body under the projection: the disc's torque (and the ledger, which stops the run if
// it does not balance). The free sphere's row (sphere_settling_hasimoto_3d_isph, 2 min on 2 threads
// and its baseline as long) runs in `hemosph validate`, not in this suite.
TEST(Isph, JefferyDiscQuickCasePasses) { expect_quick_case_passes("jeffery_disc_couette_2d_isph", 4); }

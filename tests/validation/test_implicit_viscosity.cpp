// SPDX-License-Identifier: MIT
// The implicit viscosity operator (fluid/viscosity/implicit_morris_1997): over fluid pairs and
// dynamic-boundary walls A = M + dt L is symmetric positive definite (A >= M); its columns sum to
// the masses over fluid pairs (1^T L = 0: momentum conserved); with Adami walls it is strictly
// diagonally dominant. The solver keeps momentum in a periodic box with per-particle viscosities,
// gives the same result on 1 and 2 threads, and the implicit validation cases pass within 1.5x of
// the explicit runs' errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <random>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "fluid/solver.hpp"
#include "tests/fluid/jittered_lattice.hpp"
#include "tests/validation/quick_case.hpp"

using namespace hemosph;
using namespace hemosph::fluid;

namespace {

// A fully periodic box of jittered fluid with per-particle viscosities spread over a factor ~5
// (plasma next to cytoplasm), moving randomly.
template <int D>
std::unique_ptr<Solver<D>> periodic_box(int n, unsigned seed, double tolerance) {
  Model<D> m;
  m.dp = 1e-6;
  m.h = 1.3 * m.dp;
  m.kernel = kernels::WendlandC2{};
  m.rho0 = 1000.0;
  m.c0 = 0.1;
  m.eos = eos::Tait{m.rho0, m.c0, 7.0, 0.0};
  m.viscosity = ViscosityModel::morris_1997;
  m.implicit_viscosity = true;
  m.implicit_tolerance = tolerance;
  m.max_step = 3.5e-6;  // 100x the explicit viscous limit 0.125 h^2 / nu = 3.5e-8 s (nu up to 6e-6 m^2/s)
  Domain<D> d;
  d.lo = Vec<D>::Zero();
  d.hi = Vec<D>::Constant(n * m.dp);
  d.periodic.fill(true);
  auto s = std::make_unique<Solver<D>>(m, d);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(1.2e-3, 6e-3);
  add_jittered_lattice(*s, n, 1e-3, rng, [&](std::mt19937_64& r) { return u(r); });
  s->initialize();
  return s;
}

template <int D>
double min_fluid_mass(const Solver<D>& s) {
  double m = std::numeric_limits<double>::infinity();
  for (auto i : s.implicit_viscosity().rows()) m = std::min(m, s.particles().mass[i]);
  return m;
}

// The matrix of a scene's first step, after one step of a case file (with overrides).
template <int D>
std::unique_ptr<app::Scene<D>> stepped_case(const std::string& name, const std::vector<std::string>& sets) {
  const app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/validation/" + name + ".yaml", sets);
  auto scene = app::build_scene<D>(r);
  scene->solver->initialize();
  scene->solver->advance(1e9);
  return scene;
}

}  // namespace

TEST(ImplicitViscosity, FluidOperatorIsSymmetricPositiveDefiniteAndConservative) {
  auto s = periodic_box<2>(12, 3, 1e-12);
  s->advance(1e9);  // assembles the operator of the step
  const auto& op = s->implicit_viscosity();
  ASSERT_TRUE(op.symmetric());
  const Eigen::MatrixXd A = Eigen::MatrixXd(op.matrix());
  ASSERT_EQ(A.rows(), 144);
  // Symmetric to round-off of the entries (each is one product of the pair's terms).
  EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-13 * A.cwiseAbs().maxCoeff());
  // A = M + dt L with L positive semi-definite: the smallest eigenvalue is at least the smallest mass.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
  EXPECT_GT(eig.eigenvalues().minCoeff(), (1.0 - 1e-9) * min_fluid_mass(*s));
  // The operator is stiff here (else the test proves little): dt L reaches well beyond M.
  EXPECT_GT(eig.eigenvalues().maxCoeff(), 20.0 * min_fluid_mass(*s));
  // Column sums equal the masses: the viscous forces of all pairs cancel (momentum).
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const double m_j = s->particles().mass[op.rows()[static_cast<std::size_t>(j)]];
    EXPECT_NEAR(A.col(j).sum(), m_j, 1e-12 * A.col(j).cwiseAbs().sum()) << "column " << j;
  }
}

TEST(ImplicitViscosity, ConservesMomentumWithPerParticleViscosity) {
  for (int dim : {2, 3}) {
    auto run = [&]<int D>() {
      auto s = periodic_box<D>(D == 2 ? 12 : 7, 5, 1e-13);
      const Vec<D> P0 = total_momentum(s->particles());
      double scale = 0.0;
      for (std::size_t i = 0; i < s->particles().n_real; ++i)
        scale += s->particles().mass[i] * s->particles().velocity[i].norm();
      for (int k = 0; k < 30; ++k) s->advance(1e9);
      EXPECT_GT(s->total_iterations(), 30u);  // the solves did work
      // The Krylov residual (1e-13 of the right-hand side) bounds what a solve can leak: far below 1e-9.
      EXPECT_LT((total_momentum(s->particles()) - P0).norm(), 1e-9 * scale) << D << "D";
      // The random motion has decayed: the implicit operator dissipates (kinetic energy falls).
      double e = 0.0;
      for (std::size_t i = 0; i < s->particles().n_real; ++i) e += s->particles().velocity[i].squaredNorm();
      EXPECT_LT(std::sqrt(e / static_cast<double>(s->particles().n_real)), 0.3e-3 * std::sqrt(double(D))) << D << "D";
    };
    if (dim == 2)
      run.template operator()<2>();
    else
      run.template operator()<3>();
  }
}

TEST(ImplicitViscosity, SameResultForOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = periodic_box<3>(12, 7, 1e-10);  // 1728 rows, ~1e5 entries: Eigen's product runs in parallel
    for (int k = 0; k < 5; ++k) s->advance(1e9);
    std::vector<double> v;
    for (std::size_t i = 0; i < s->particles().n_real; ++i)
      for (int a = 0; a < 3; ++a) v.push_back(s->particles().velocity[i][a]);
    return v;
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(1);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << k;
}

TEST(ImplicitViscosity, WallOperators) {
  // Dynamic boundary walls: prescribed wall velocities only add to the diagonal, A stays SPD.
  {
    auto scene = stepped_case<2>("poiseuille_2d_implicit_10x", {"particles.spacing=50 um"});
    const auto& op = scene->solver->implicit_viscosity();
    ASSERT_TRUE(op.symmetric());
    const Eigen::MatrixXd A = Eigen::MatrixXd(op.matrix());
    EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-13 * A.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
    EXPECT_GT(eig.eigenvalues().minCoeff(), (1.0 - 1e-9) * min_fluid_mass(*scene->solver));
  }
  // Adami walls: the extrapolated no-slip velocity couples fluid particles through the wall; the
  // matrix is not symmetric but strictly diagonally dominant row by row.
  {
    auto scene =
        stepped_case<2>("poiseuille_2d_implicit_10x", {"particles.spacing=50 um", "methods.wall_model=adami_2012"});
    const auto& op = scene->solver->implicit_viscosity();
    ASSERT_FALSE(op.symmetric());
    const Eigen::MatrixXd A = Eigen::MatrixXd(op.matrix());
    EXPECT_GT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-6 * A.cwiseAbs().maxCoeff());
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const double off = A.row(i).cwiseAbs().sum() - std::abs(A(i, i));
      EXPECT_GT(A(i, i), off) << "row " << i;
    }
  }
}

// Every row within its tolerance and within 1.5x of the explicit run's error at the same
// resolution (the "/ baseline" rows); values printed.
TEST(ImplicitViscosity, Poiseuille10xQuickCasePasses) { expect_quick_case_passes("poiseuille_2d_implicit_10x", 16); }
// No-slip with the improved wall model: Adami walls (BiCGSTAB) against the explicit run with
// dynamic boundary walls, the project's reference.
TEST(ImplicitViscosity, PoiseuilleAdamiWalls10xQuickCasePasses) {
  expect_quick_case_passes("poiseuille_2d_implicit_10x", 16, {"methods.wall_model=adami_2012"});
}
TEST(ImplicitViscosity, Poiseuille100xQuickCasePasses) { expect_quick_case_passes("poiseuille_2d_implicit_100x", 16); }
TEST(ImplicitViscosity, WomersleyAlpha3At10xQuickCasePasses) {
  expect_quick_case_passes("womersley_channel_implicit_10x", 16);
}
TEST(ImplicitViscosity, WomersleyAlpha05At100xQuickCasePasses) {
  expect_quick_case_passes("womersley_channel_lowalpha_implicit_100x", 16);
}
TEST(ImplicitViscosity, WomersleyAlpha05At10xQuickCasePasses) {
  expect_quick_case_passes("womersley_channel_lowalpha_implicit_100x", 16, {"time.max_step=0.3979 ms"});
}

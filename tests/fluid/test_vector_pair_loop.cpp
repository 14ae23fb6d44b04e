// SPDX-License-Identifier: MIT
// The fast pair loops against the scalar reference loop (methods.pair_loop: scalar, pairs: both):
// the vector loop (fluid/vector_pair_loop.hpp: AVX2 and AVX-512 lanes) and the loop that evaluates
// each pair once (fluid/pairs_once_loop.hpp, scalar and vector), where each applies, on one state of each method
// combination of the plain term set the shipped cases run: both kernels the cases use and the other four, 2D and 3D,
// artificial and Morris viscosity, the three density diffusions, continuity and summation density, still and moving
// dynamic walls (Couette), obstacles, gravity, a vessel's void diagnostics, red cells' markers with the coupling
// ledger, and the shifting sums of incompressible SPH. Each loop evaluates the rates of the same state (after a few
// steps of the scalar loop, so that velocities, densities and pressures vary); the pairs counted must be equal and the
// accelerations, density rates, kernel sums and their gradients agree to round-off. Where pairs once does not apply
// (the coupling ledger, incompressible SPH) its lists must not be half lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "fluid/vector_pair_loop.hpp"

using namespace hemosph;
using fluid::PairEvaluation;
using fluid::PairLoop;

namespace {

struct Rates {
  std::vector<double> acc, drho;
  std::vector<double> conc, grad_c, divergence;  // the void and shifting sums, where the case has them
  std::vector<double> acc_boundary;              // the coupling ledger's share of the walls (cells' markers)
  std::uint64_t pairs = 0;
  double max_mu = 0.0;
};

// The rates of the present state, particle by particle in id order (a change of the pair
// evaluation rebuilds the lists, which re-sorts the particles).
template <int D>
Rates rates_with(fluid::Solver<D>& s, PairLoop loop, PairEvaluation pairs = PairEvaluation::both) {
  s.set_pair_loop(loop);
  if (pairs != s.model().pairs) s.set_pairs(pairs);
  Rates r;
  const auto& st = s.current_rates();
  r.pairs = st.pairs;
  r.max_mu = st.max_mu;
  const auto& p = s.particles();
  std::vector<std::size_t> by_id(p.n_real);
  for (std::size_t i = 0; i < p.n_real; ++i) by_id[p.id[i]] = i;
  for (const std::size_t i : by_id) {
    for (int a = 0; a < D; ++a) r.acc.push_back(p.acceleration[i][a]);
    r.drho.push_back(p.density_rate[i]);
    if (p.concentration.active()) r.conc.push_back(p.concentration[i]);
    if (p.concentration_gradient.active())
      for (int a = 0; a < D; ++a) r.grad_c.push_back(p.concentration_gradient[i][a]);
    if (p.position_divergence.active()) r.divergence.push_back(p.position_divergence[i]);
    if (p.boundary_acceleration.active())
      for (int a = 0; a < D; ++a) r.acc_boundary.push_back(p.boundary_acceleration[i][a]);
  }
  return r;
}

// The size of one pair's term in each sum: what the sum of n of them may lose to round-off is
// about n eps times it. Momentum: the pressure term p / (rho h), the viscous term nu |v| / h^2 and
// the largest acceleration itself; density: rho0 |v| / h, the density diffusion's delta c0 |rho_j -
// rho_i| / h and the largest rate itself. (The sums themselves cancel: at rest the pressure terms
// balance gravity to 1e-3 of their size, and in a parallel flow the continuity terms cancel
// altogether, so a bound relative to the sums would measure the cancellation, not the loops.)
struct TermScale {
  double acc = 0.0, drho = 0.0;
};
template <int D>
TermScale term_scale(const fluid::Solver<D>& s, const Rates& ref) {
  const auto& m = s.model();
  const auto& p = s.particles();
  double p_max = 0.0, v_max = 0.0, nu_max = 0.0, rho_lo = m.rho0, rho_hi = m.rho0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    p_max = std::max(p_max, std::abs(p.pressure[i]) / p.density[i]);
    v_max = std::max(v_max, p.velocity[i].norm());
    if (p.viscosity.active()) nu_max = std::max(nu_max, p.viscosity[i] / p.density[i]);  // not with artificial
    rho_lo = std::min(rho_lo, p.density[i]);
    rho_hi = std::max(rho_hi, p.density[i]);
  }
  TermScale t;
  t.acc = std::max({p_max / m.h, nu_max * v_max / (m.h * m.h)});
  t.drho = std::max(m.rho0 * v_max / m.h, m.delta * m.c0 * (rho_hi - rho_lo) / m.h);
  for (double a : ref.acc) t.acc = std::max(t.acc, std::abs(a));
  for (double d : ref.drho) t.drho = std::max(t.drho, std::abs(d));
  return t;
}

double largest_difference(const std::vector<double>& x, const std::vector<double>& ref) {
  double diff = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) diff = std::max(diff, std::abs(x[k] - ref[k]));
  return diff;
}

// The loops sum each particle's 20-150 pair terms in different orders (the vector loop per lane,
// then the lanes pairwise; pairs once: i's half row, then the shares of the rows that list i) with
// the same operations otherwise (no fused multiply-adds, the same kernel and term code; pairs once
// multiplies a term's mass last): at most about 150 x 1.1e-16 = 1.7e-14 of a term's size; 1e-13
// leaves room for terms larger than the scale (measured: at most 1e-15). A wrong lane, mask,
// gather or share (a pair counted twice or not at all, a sign) gives differences of order 1.
constexpr double kRoundOff = 1e-13;

template <int D>
void expect_loops_agree(const std::string& file, std::vector<std::string> sets, int steps) {
  sets.push_back("methods.pair_loop=scalar");
  sets.push_back("methods.pairs=both");
  const app::CaseReader reader(std::string(HEMOSPH_SOURCE_DIR) + "/" + file, sets);
  auto scene = app::build_scene<D>(reader);
  fluid::Solver<D>& s = *scene->solver;
  ASSERT_TRUE(fluid::pair_terms::plain_terms_suffice(s.model())) << file << ": not the plain term set";
  scene->coupling.publish(s.particles());  // the walls' motion, as the run loop starts
  s.initialize();
  for (int k = 0; k < steps; ++k) s.advance(1e30);
  const Rates scalar = rates_with(s, PairLoop::scalar);
  const TermScale scale = term_scale(s, scalar);
  const auto best = fluid::best_vector_isa();
  struct Loop {
    PairLoop loop;
    PairEvaluation pairs;
    std::string name;
  };
  std::vector<Loop> loops;
  if (best) loops.push_back({PairLoop::avx2, PairEvaluation::both, "avx2"});
  if (best == fluid::VectorIsa::avx512) loops.push_back({PairLoop::avx512, PairEvaluation::both, "avx512"});
  const bool once = fluid::pair_terms::pairs_once_applies(s.model());
  if (once) {
    loops.push_back({PairLoop::scalar, PairEvaluation::once, "scalar, pairs once"});
    if (best) loops.push_back({PairLoop::avx2, PairEvaluation::once, "avx2, pairs once"});
    if (best == fluid::VectorIsa::avx512)
      loops.push_back({PairLoop::avx512, PairEvaluation::once, "avx512, pairs once"});
  } else {
    (void)rates_with(s, PairLoop::scalar, PairEvaluation::automatic);
    EXPECT_FALSE(s.pairs_once()) << file << ": half lists where pairs once does not apply";
  }
  for (const Loop& l : loops) {
    const Rates vector = rates_with(s, l.loop, l.pairs);
    EXPECT_EQ(s.pairs_once(), l.pairs == PairEvaluation::once);
    const std::string what = file + " " + l.name;
    EXPECT_EQ(vector.pairs, scalar.pairs) << what;
    const double acc = largest_difference(vector.acc, scalar.acc) / scale.acc;
    const double drho = largest_difference(vector.drho, scalar.drho) / scale.drho;
    EXPECT_LE(acc, kRoundOff) << what << ": acceleration";
    EXPECT_LE(largest_difference(vector.acc_boundary, scalar.acc_boundary) / scale.acc, kRoundOff)
        << what << ": the walls' share";
    EXPECT_LE(drho, kRoundOff) << what << ": density rate";
    EXPECT_NEAR(vector.max_mu, scalar.max_mu, kRoundOff * scalar.max_mu) << what;
    // Kernel sums: a term is V_j W_ij, below 1; their gradients: V_j |grad W| < 1 / h.
    EXPECT_LE(largest_difference(vector.conc, scalar.conc), kRoundOff) << what << ": kernel sum";
    EXPECT_LE(largest_difference(vector.grad_c, scalar.grad_c) * s.model().h, kRoundOff) << what << ": its gradient";
    // The divergence of position: terms V_j r . grad W, below D.
    EXPECT_LE(largest_difference(vector.divergence, scalar.divergence), kRoundOff) << what << ": divergence";
    if (!scalar.conc.empty())
      std::printf("  %s: kernel sum %.2e\n", what.c_str(), largest_difference(vector.conc, scalar.conc));
    ::testing::Test::RecordProperty(what, std::to_string(std::max(acc, drho)));
    std::printf("  %s: acceleration %.2e, density rate %.2e of a term\n", what.c_str(), acc, drho);
  }
  if (loops.empty()) GTEST_SKIP() << "this CPU runs no vector loop (no AVX2) and pairs once does not apply";
}

const std::string kDamBreak = "cases/examples/dam_break_3d.yaml";
const std::string kPoiseuille = "cases/validation/poiseuille_2d.yaml";

}  // namespace

TEST(VectorPairLoop, DamBreak3dArtificialViscosityFourtakasWendland) {
  expect_loops_agree<3>(kDamBreak, {"particles.spacing=50 mm"}, 20);
  expect_loops_agree<3>(kDamBreak, {"particles.spacing=50 mm", "methods.shifting=lind_2012"}, 10);
}

TEST(VectorPairLoop, DamBreak3dMolteniColagrossiAndEveryOtherKernel) {
  for (const std::string kernel : {"cubic_spline", "quartic", "quintic", "lucy", "gaussian"}) {
    std::vector<std::string> sets{"particles.spacing=50 mm", "methods.density_diffusion=molteni_colagrossi_2009",
                                  "particles.kernel=" + kernel};
    if (kernel == "lucy") sets.push_back("particles.smoothing_ratio=2.5");  // its support is 1 h
    expect_loops_agree<3>(kDamBreak, sets, 10);
  }
}

TEST(VectorPairLoop, Poiseuille2dMorrisWallsQuintic) {
  expect_loops_agree<2>(kPoiseuille, {"particles.spacing=50 um"}, 20);
  expect_loops_agree<2>(kPoiseuille, {"particles.spacing=50 um", "methods.density=summation"}, 20);
  expect_loops_agree<2>(kPoiseuille, {"particles.spacing=50 um", "methods.integrator=verlet"}, 20);
}

TEST(VectorPairLoop, MovingWallCylinderArrayAndTube) {
  expect_loops_agree<2>("cases/validation/couette_2d.yaml", {"particles.spacing=50 um"}, 20);
  expect_loops_agree<2>("cases/validation/cylinder_array_phi020_2d.yaml", {}, 10);
  expect_loops_agree<3>("cases/validation/poiseuille_3d.yaml", {}, 5);
}

TEST(VectorPairLoop, CellsMarkersAndTheCouplingLedger) {
  expect_loops_agree<3>("cases/vessels/stenosis_75_cells_quick.yaml", {}, 3);
}

TEST(VectorPairLoop, VesselVoidDiagnosticsAndIsphShifting) {
  expect_loops_agree<3>("cases/validation/stenosis_lubrication_75_tube.yaml", {"particles.spacing=5 um"}, 5);
  expect_loops_agree<2>("cases/validation/poiseuille_2d_isph.yaml", {"particles.spacing=50 um"}, 5);
}

// SPDX-License-Identifier: MIT
// fluid.inertia_scale: the density (and the cells' masses) times s, the driving accelerations over s.
// The bookkeeping (what the scene hands the solver), and the physics: fully developed channel flow
// has no inertia at all, so the steady Poiseuille profile and the wall shear stress must be the
// same, to the SPH error, at s = 1 and s = 4, and match the exact solution.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;

namespace {

// Water in a channel H = 0.2 mm wide (20 spacings), f = 0.02 m/s^2: u_max = f H^2 / (8 nu) = 0.1 mm/s,
// Re = u_max H / nu = 0.02. The slowest mode decays on H^2 / (pi^2 nu) = 4.05 ms (x s): the run
// lasts 7 of those, leaving e^-7 = 1e-3 of the start-up.
std::string channel(double s) {
  std::ostringstream c;
  c << "dimension: 2\n"
       "domain: {min: [0, 0], max: [0.1 mm, 0.2 mm], periodic: [x]}\n"
       "walls: [{side: y_min}, {side: y_max}]\n"
       "particles: {spacing: 10 um}\n"
       "fluid: {density: 1000 kg/m^3, kinematic_viscosity: 1.0e-6 m^2/s, inertia_scale: "
    << s
    << "}\n"
       "body_force: {mean: [0.02 m/s^2, 0]}\n"
       "time: {end: "
    << 7 * 4.053e-3 * s
    << " s}\n"
       "output: {snapshots: false}\n";
  return c.str();
}

struct Steady {
  double u_max = 0.0, wall_stress = 0.0;
};

Steady run_channel(double s) {
  const CaseReader r = CaseReader::from_string(channel(s), "inertia_scale.yaml");
  auto scene = build_scene<2>(r);
  RunOptions opt;
  opt.out_dir = (std::filesystem::temp_directory_path() / "hemosph_inertia_scale").string();
  std::ostringstream log;
  opt.log = &log;
  const auto out = run_scene<2>(*scene, opt);
  EXPECT_TRUE(out.completed) << out.error;
  const auto& p = scene->solver->particles();
  Steady st;
  double n = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i) && std::abs(p.position[i][1] - 0.1e-3) < 0.6e-5) st.u_max += p.velocity[i][0], n += 1.0;
  st.u_max /= n;
  // Both walls' x force per unit length (N/m per m of depth): the wall shear stress, one per wall.
  double fx = 0.0;
  for (const auto& b : scene->coupling.bodies()) fx += b->force()[0];
  st.wall_stress = std::abs(fx) / (2.0 * 0.1e-3);
  return st;
}

}  // namespace

TEST(InertiaScale, SceneScalesDensityAndDrivingButNotStresses) {
  auto one = build_scene<2>(CaseReader::from_string(channel(1.0), "a.yaml"));
  auto four = build_scene<2>(CaseReader::from_string(channel(4.0), "b.yaml"));
  one->solver->initialize();
  four->solver->initialize();
  const auto &m1 = one->solver->model(), &m4 = four->solver->model();
  EXPECT_DOUBLE_EQ(m4.rho0, 4.0 * m1.rho0);
  EXPECT_DOUBLE_EQ(m4.body_force.mean[0], 0.25 * m1.body_force.mean[0]);
  EXPECT_DOUBLE_EQ(m4.rho0 * m4.body_force.mean[0], m1.rho0 * m1.body_force.mean[0]);  // the pressure gradient
  EXPECT_DOUBLE_EQ(four->scales.kinematic_viscosity, 0.25 * one->scales.kinematic_viscosity);
  // Dynamic viscosity (what stresses see) unchanged: mu = nu rho0.
  EXPECT_NEAR(four->scales.kinematic_viscosity * m4.rho0, one->scales.kinematic_viscosity * m1.rho0, 1e-18);
  EXPECT_NEAR(four->solver->limits().viscous / one->solver->limits().viscous, 4.0, 1e-9);
}

TEST(InertiaScale, SteadyChannelFlowUnchanged) {
  const double exact_u = 0.02 * 0.2e-3 * 0.2e-3 / (8.0 * 1e-6);  // f H^2 / (8 nu)
  const double exact_tau = 1000.0 * 0.02 * 0.2e-3 / 2.0;         // rho f H / 2
  const Steady a = run_channel(1.0), b = run_channel(4.0);
  std::printf("  u_max %.6g / %.6g m/s (exact %.6g), wall stress %.6g / %.6g Pa (exact %.6g)\n", a.u_max, b.u_max,
              exact_u, a.wall_stress, b.wall_stress, exact_tau);
  // The centreline speed carries this coarse channel's own discretisation error (20 spacings, dynamic
  // walls: 2.7 % high, the same at both s; it is not what this test is about): 5 % checks that both
  // runs reached the right steady flow. The wall stress is the force balance of the steady state,
  // exact to the remaining start-up: 0.5 %.
  EXPECT_NEAR(a.u_max / exact_u, 1.0, 0.05);
  EXPECT_NEAR(b.u_max / exact_u, 1.0, 0.05);
  EXPECT_NEAR(a.wall_stress / exact_tau, 1.0, 0.005);
  EXPECT_NEAR(b.wall_stress / exact_tau, 1.0, 0.005);
  // Between the two: only the remaining start-up (1e-3) and round-off; 0.5 % leaves room for the
  // density field's small differences (c0 follows the viscous step).
  EXPECT_NEAR(b.u_max / a.u_max, 1.0, 0.005);
  EXPECT_NEAR(b.wall_stress / a.wall_stress, 1.0, 0.005);
}

// SPDX-License-Identifier: MIT
// Stability where methods fail (docs/stability.md): a configuration just inside its measured
// stable time-step factor runs many steps with energy and density bounded; one just outside is
// stopped by the growth check with a message that names the violated factor, the step and the
// particle, instead of running on into noise or NaN. Start-up Poiseuille flow with explicit
// viscosity (the sound speed set low, so that the viscous limit sets the step) and the hydrostatic
// column for the acoustic factor of the Verlet scheme; partitioned coupling with a stiff membrane.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/coupled_step.hpp"

using namespace hemosph::app;

namespace {

RunOutcome run_case(const std::string& file, const std::vector<std::string>& sets) {
  const CaseReader r(HEMOSPH_SOURCE_DIR "/cases/validation/" + file, sets);
  return with_dimension(r.dimension(), [&]<int D>() {
    auto scene = build_scene<D>(r);
    RunOptions opt;
    opt.out_dir = (std::filesystem::temp_directory_path() / "hemosph_test_stability" /
                   ::testing::UnitTest::GetInstance()->current_test_info()->name())
                      .string();
    opt.progress = false;
    std::ostringstream log;
    opt.log = &log;
    return run_scene<D>(*scene, opt);
  });
}

const std::vector<std::string> kPoiseuille = {"particles.spacing=50um", "fluid.sound_speed=2.5e-4m/s", "time.end=0.3s"};

std::vector<std::string> with(std::vector<std::string> v, const std::string& s) {
  v.push_back(s);
  return v;
}

}  // namespace

TEST(Stability, ExplicitViscosityJustInsideItsLimitRunsAndMatches) {
  for (const char* integrator : {"symplectic", "verlet"}) {
    SCOPED_TRACE(integrator);
    auto sets = with(with(kPoiseuille, std::string("methods.integrator=") + integrator), "time.cfl_viscous=0.5");
    const auto o = run_case("poiseuille_2d.yaml", sets);
    ASSERT_TRUE(o.completed) << o.error;
    EXPECT_GT(o.steps, 100u);
    // The start-up rows are the bounded-energy check: the velocity follows the series solution.
    for (const auto& m : o.metrics) EXPECT_TRUE(m.pass) << m.metric << " = " << m.value;
  }
}

TEST(Stability, ExplicitViscosityJustOutsideIsStoppedNamingTheFactor) {
  for (const char* integrator : {"symplectic", "verlet"}) {
    SCOPED_TRACE(integrator);
    const auto o =
        run_case("poiseuille_2d.yaml",
                 with(with(kPoiseuille, std::string("methods.integrator=") + integrator), "time.cfl_viscous=0.6"));
    ASSERT_FALSE(o.completed);
    EXPECT_NE(o.error.find("step"), std::string::npos) << o.error;
    // Symplectic: caught by the growth check, which names the factor; Verlet: caught earlier by the
    // density band (its leapfrog fails through the density), which names the particle.
    if (std::string(integrator) == "symplectic") {
      EXPECT_NE(o.error.find("numerical instability"), std::string::npos) << o.error;
      EXPECT_NE(o.error.find("time.cfl_viscous = 0.6 is above 0.5"), std::string::npos) << o.error;
    }
    EXPECT_NE(o.error.find("particle"), std::string::npos) << o.error;
  }
}

TEST(Stability, FarOutsideIsStoppedBeforeItSaturatesIntoNoise) {
  // At twice the limit the instability saturates at 40x the flow speed once the force limit cuts the
  // step: without the 100x-in-10-steps check this run "completed" with a 20x velocity error.
  const auto o = run_case("poiseuille_2d.yaml", with(kPoiseuille, "time.cfl_viscous=1.0"));
  ASSERT_FALSE(o.completed);
  EXPECT_NE(o.error.find("numerical instability"), std::string::npos) << o.error;
  EXPECT_LT(o.steps, 30u);
}

TEST(Stability, VerletAcousticFactorInsideAndOutside) {
  const std::vector<std::string> base = {"particles.spacing=10mm", "methods.integrator=verlet", "time.end=0.3s"};
  const auto inside = run_case("hydrostatic_2d.yaml", with(base, "time.cfl_acoustic=0.4"));
  EXPECT_TRUE(inside.completed) << inside.error;
  const auto outside = run_case("hydrostatic_2d.yaml", with(base, "time.cfl_acoustic=0.6"));
  ASSERT_FALSE(outside.completed);
  EXPECT_NE(outside.error.find("particle id"), std::string::npos) << outside.error;
}

// Partitioned coupling where it fails: one cell in shear (rbc_shear at 1 um, 252 vertices) with
// every membrane modulus x 100, so the membrane's stable explicit step (3.0e-8 s) is a third of the
// fluid's acoustic step (8.7e-8 s). Stepped at the fluid's own limit (membrane sub-steps taking
// up the difference) the membrane is driven out of phase by the force held over the fluid step and
// the density next to it leaves the band (measured: step 221; at 2.0x the membrane step, step
// 2371; stable over 3000 steps at 1.0x and 1.5x). The fluid step held to the membrane's stable step
// (CellMarkers::max_step, the `coupling` limit) runs.
TEST(Stability, StiffMembraneCouplingFailsAboveItsStepAndRunsAtIt) {
  const std::vector<std::string> sets = {"particles.spacing=1um",      "cell.vertices=252", "cell.modulus_scale=100",
                                         "validation.regime=tumbling", "time.end=36us",     "output.interval=12us",
                                         "output.probe_interval=12us"};
  const CaseReader r(HEMOSPH_SOURCE_DIR "/cases/cells/rbc_shear.yaml", sets);
  {  // outside: the fluid's own limit, past the layer's cap (coupled_step without it)
    auto scene = build_scene<3>(r);
    auto& solver = *scene->solver;
    scene->coupling.publish(solver.particles());
    solver.initialize();
    scene->coupling.collect(solver.particles());
    const double cap = scene->coupling.max_step();
    const double rho0 = solver.model().rho0;
    int failed_at = -1;
    for (int k = 0; k < 600 && failed_at < 0; ++k) {
      const double dt = solver.advance(1e9);
      if (k == 0) {
        EXPECT_GT(dt, 2.0 * cap);  // the scene is past the limit: a test of the failure
      }
      scene->coupling.collect(solver.particles());
      scene->coupling.advance(solver.rates_time(), dt, solver.particles());
      scene->coupling.publish(solver.particles());
      const auto& p = solver.particles();
      for (std::size_t i = 0; i < p.n_real; ++i) {
        if (!(std::abs(p.density[i] / rho0 - 1.0) < 0.2)) failed_at = k;
      }
    }
    std::printf("  stepped at %.3g s (coupling limit %.3g s): density out of band at step %d\n",
                solver.time() / (failed_at + 1), cap, failed_at);
    EXPECT_GE(failed_at, 0) << "the stiff membrane stepped at the fluid's limit stayed stable over 600 steps";
  }
  // inside: the run loop with the coupling limit, over more steps than the failure took.
  const auto o = run_case("../cells/rbc_shear.yaml", sets);
  EXPECT_TRUE(o.completed) << o.error;
  EXPECT_GT(o.steps, 1000u);  // 36 us at the coupling limit (~3e-8 s), not the acoustic 8.7e-8 s
}

// Incompressible SPH (methods.integrator: isph, docs/isph.md): where it holds and where it fails.
namespace {

const std::vector<std::string> kIsphCavity = {"particles.spacing=40um", "methods.integrator=isph",
                                              "methods.wall_model=dynamic", "methods.implicit_viscosity=true",
                                              "methods.shifting=lind_2012"};

// The lid-driven cavity (1 mm, nu = 1e-6 m^2/s) under isph with the lid at `lid` mm/s (Re = lid).
RunOutcome isph_cavity(double lid, const std::vector<std::string>& more = {}) {
  auto sets = kIsphCavity;
  sets.push_back("walls[3].velocity=[" + std::to_string(lid) + " mm/s, 0]");
  for (const auto& s : more) sets.push_back(s);
  return run_case("../examples/lid_driven_cavity_2d.yaml", sets);
}

}  // namespace

TEST(Stability, IsphPressureToleranceIsLooseAtTheIncrementalProjection) {
  // The projection is incremental (the pressure is the last step's plus the increment), so a loose
  // solve is corrected over the next steps: the 75 % stenosis passes every row at 1e-3 (1e-2 too,
  // measured: excess drop 3.9 % at 1.2 iterations per step, 3.9 % at 1e-6 with 177), and the
  // cylinder array at solid fraction 0.3 at 1e-3 (drag 2.70 %, 1e-6: 2.67 %). At 1e-2 the array's
  // drag misses its 5 % by little (5.24 %): inaccurate, within 10x its tolerance, not a blow-up.
  const auto st = run_case("stenosis_lubrication_75_2d_isph.yaml",
                           {"particles.spacing=1.25um", "time.end=1ms", "methods.pressure_tolerance=1e-3"});
  ASSERT_TRUE(st.completed) << st.error;
  for (const auto& m : st.metrics) EXPECT_TRUE(m.pass) << m.metric << " = " << m.value;
  const std::vector<std::string> array = {"particles.spacing=50um", "time.end=0.3s"};
  const auto inside = run_case("cylinder_array_phi030_2d_isph.yaml", with(array, "methods.pressure_tolerance=1e-3"));
  ASSERT_TRUE(inside.completed) << inside.error;
  for (const auto& m : inside.metrics) EXPECT_TRUE(m.pass) << m.metric << " = " << m.value;
  const auto loose = run_case("cylinder_array_phi030_2d_isph.yaml", with(array, "methods.pressure_tolerance=1e-2"));
  ASSERT_TRUE(loose.completed) << loose.error;
  ASSERT_FALSE(loose.metrics.empty());
  const auto& drag = loose.metrics.front();
  EXPECT_FALSE(drag.pass) << drag.metric;
  EXPECT_LT(drag.value, 10.0 * drag.tolerance) << drag.metric;
}

TEST(Stability, IsphLidCavityFailsAtItsCornerAndIsStopped) {
  // The incompressible scheme is for creeping flow: the lid's downstream corner, where the pressure
  // is singular, lets a fluid particle through the wall. Measured over 0.1 s at cfl_advection 0.25:
  // Re = 1 and 5 complete (Re 1 fails later, at 0.58 s), Re = 10 is stopped at 87 ms (the step
  // collapses), Re = 20, 50, 100 at 33, 20 and 11 ms with a particle through the lid. The failure
  // comes after about 220-250 steps whatever the step (Re 10 at cfl_advection 0.1 and 0.05: 218 and
  // 219 steps), so a larger step outlives it: Re 10 at cfl_advection 0.5 completes 0.1 s (and 0.3 s).
  // Each stop names the step and, for a crossing, the particle and the side.
  const auto re5 = isph_cavity(5.0);
  EXPECT_TRUE(re5.completed) << re5.error;
  const auto re20 = isph_cavity(20.0);
  ASSERT_FALSE(re20.completed);
  EXPECT_NE(re20.error.find("left the domain through the y_max side"), std::string::npos) << re20.error;
  EXPECT_NE(re20.error.find("particle id"), std::string::npos) << re20.error;
  EXPECT_LT(re20.simulated_time, 0.05);
  const auto re10 = isph_cavity(10.0);
  ASSERT_FALSE(re10.completed);
  EXPECT_NE(re10.error.find("step"), std::string::npos) << re10.error;
  const auto re10_long_steps = isph_cavity(10.0, {"time.cfl_advection=0.5"});
  EXPECT_TRUE(re10_long_steps.completed) << re10_long_steps.error;
}

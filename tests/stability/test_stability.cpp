// SPDX-License-Identifier: MIT
// Stability where methods fail (docs/stability.md): a configuration just inside its measured
// stable time-step factor runs many steps with energy and density bounded; one just outside is
// stopped by the growth check with a message that names the violated factor, the step and the
// particle, instead of running on into noise or NaN. Start-up Poiseuille flow with explicit
// viscosity (the sound speed set low, so that the viscous limit sets the step) and the hydrostatic
// column for the acoustic factor of the Verlet scheme.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"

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
    const auto o = run_case("poiseuille_2d.yaml",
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

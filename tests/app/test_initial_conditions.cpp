// SPDX-License-Identifier: MIT
// initial_conditions (issue 24 item 13): velocity, pressure and solute as expressions of position.
// The decaying Taylor-Green vortex of cases/examples/taylor_green_2d.yaml starts on its exact
// field and decays at the Navier-Stokes rate; the pressure and the solute start at their
// expressions; a bad expression is a located error of the case; a scene with red cells states the
// fluid its cells take.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"
#include "coupling/cell_markers.hpp"
#include "fluid/eos/eos.hpp"

using namespace hemosph::app;

namespace {

const std::string kVortex = HEMOSPH_SOURCE_DIR "/cases/examples/taylor_green_2d.yaml";
constexpr double kU = 1e-3, kL = 1e-3, kRho = 1000.0, kNu = 1e-6;
constexpr double kK = 2.0 * std::numbers::pi / kL;

double kinetic_energy(const hemosph::fluid::ParticleSet<2>& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  return e;
}

std::string error_of(const std::string& yaml) {
  try {
    const CaseReader r = CaseReader::from_string(yaml, "ic.yaml");
    (void)build_scene<2>(r);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kBox = R"(dimension: 2
domain: {min: [0, 0], max: [1 mm, 1 mm], periodic: [x, y]}
particles: {spacing: 50 um}
fluid: {kinematic_viscosity: 1.0e-6 m^2/s, sound_speed: 0.1 m/s}
time: {end: 1 ms}
)";

}  // namespace

TEST(InitialConditions, TaylorGreenStartsOnItsFieldAndDecaysAtTheNavierStokesRate) {
  const CaseReader r(kVortex);
  auto scene = build_scene<2>(r);
  const auto& p = scene->solver->particles();
  // Every particle starts on the expressions (the same arithmetic: equal to rounding).
  const auto& eos = scene->solver->model().eos;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const double x = p.position[i][0], y = p.position[i][1];
    EXPECT_NEAR(p.velocity[i][0], -kU * std::cos(kK * x) * std::sin(kK * y), 1e-15);
    EXPECT_NEAR(p.velocity[i][1], kU * std::sin(kK * x) * std::cos(kK * y), 1e-15);
    const double want = -kRho * kU * kU / 4.0 * (std::cos(2.0 * kK * x) + std::cos(2.0 * kK * y));
    // The density inverts the equation of state: its pressure is the expression to 1e-9 of rho U^2.
    EXPECT_NEAR(hemosph::fluid::eos_pressure(eos, p.density[i]), want, 1e-9 * kRho * kU * kU) << i;
  }
  const double e0 = kinetic_energy(p);
  RunOptions opt;
  opt.out_dir = (std::filesystem::temp_directory_path() / "hemosph_test_initial_conditions").string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  const auto o = run_scene<2>(*scene, opt);
  ASSERT_TRUE(o.completed) << o.error;
  // Energy decay rate against 4 nu k^2 = 157.9 1/s. Measured 0.958, 0.969, 0.972 of it at 40, 20,
  // 10 um (the residual ~3 % is the weakly compressible scheme's, converged in dp at fixed h/dp):
  // 5 % bounds it at 20 um; a field not set (no energy), a wrong component (no vortex) or the
  // viscosity off (rate 0) are far outside.
  const double rate = -std::log(kinetic_energy(p) / e0) / scene->solver->time();
  EXPECT_NEAR(rate / (4.0 * kNu * kK * kK), 1.0, 0.05) << "rate " << rate << " 1/s";
}

TEST(InitialConditions, SoluteStartsAtItsExpression) {
  const CaseReader r = CaseReader::from_string(kBox + R"yaml(solute: {diffusivity: 1e-9 m^2/s}
initial_conditions:
  constants: {C0: 2 mol/m^3, L: 1 mm}
  solute: "C0*(1 + x/L)"
)yaml");
  auto scene = build_scene<2>(r);
  const auto& p = scene->solver->particles();
  ASSERT_GT(p.n_real, 100u);
  for (std::size_t i = 0; i < p.n_real; ++i) EXPECT_NEAR(p.solute[i], 2.0 * (1.0 + p.position[i][0] / 1e-3), 1e-12);
}

TEST(InitialConditions, BadExpressionsAreLocatedErrors) {
  auto with = [&](const std::string& section) { return error_of(kBox + section); };
  // z in a 2D case: muparser's reason, the column and the variables there are.
  EXPECT_NE(with("initial_conditions: {velocity: [\"z\", 0]}")
                .find("initial_conditions.velocity: cannot read 'z': Unexpected token \"z\""),
            std::string::npos)
      << with("initial_conditions: {velocity: [\"z\", 0]}");
  EXPECT_NE(with("initial_conditions: {velocity: [\"z\", 0]}").find("the names here: x, y, pi"), std::string::npos);
  // One expression per axis.
  EXPECT_NE(with("initial_conditions: {velocity: [\"x\"]}").find("expected a list of 2 expressions"),
            std::string::npos);
  // Not finite at a particle: the key and the position.
  const std::string inf = with("initial_conditions: {pressure: \"1/(x - x)\"}");
  EXPECT_NE(inf.find("initial_conditions.pressure: '1/(x - x)' is inf at x = ("), std::string::npos) << inf;
  // A constant needs a name and a number; the expression's unknown constant is named.
  EXPECT_NE(with("initial_conditions: {constants: {pi: 3}, pressure: \"1\"}").find("'pi' cannot name a constant"),
            std::string::npos);
  EXPECT_NE(with("initial_conditions: {constants: {U: fast}, pressure: \"U\"}").find("initial_conditions.constants.U"),
            std::string::npos);
  EXPECT_NE(with("initial_conditions: {pressure: \"P0*x\"}").find("P0"), std::string::npos)
      << with("initial_conditions: {pressure: \"P0*x\"}");
  // Contradictions with the keys the expressions replace.
  const std::string both = error_of(R"yaml(dimension: 2
domain: {min: [0, 0], max: [1 mm, 1 mm], periodic: [x, y]}
particles: {spacing: 50 um}
fluid: {kinematic_viscosity: 1.0e-6 m^2/s, initial_velocity: [1 mm/s, 0]}
time: {end: 1 ms}
initial_conditions: {velocity: ["0", "0"]}
)yaml");
  EXPECT_NE(both.find("fluid.initial_velocity: contradicts initial_conditions.velocity"), std::string::npos) << both;
  EXPECT_NE(with("initial_conditions: {solute: \"1\"}").find("needs the solute section"), std::string::npos);
}

TEST(InitialConditions, CellsStateTheFluidTheyTake) {
  // The Fahraeus-Lindqvist tube at its quick resolution (0.8 um, 3 cells of 252 vertices packed by
  // growth) and the same tube without its cells: the note on the fluid the cells take states the
  // lattice points missing from the cells' scene and the shell they leave beyond the cells' own
  // volume (docs/validation.md: 1.8 times the cells' volume at this resolution).
  const CaseReader cells(HEMOSPH_SOURCE_DIR "/cases/validation/fahraeus_lindqvist_10um.yaml",
                         {"particles.spacing=0.8 um", "cell.vertices=252"});
  auto count_fluid = [](const Scene<3>& s) {
    const auto& p = s.solver->particles();
    long n = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) n += p.is_fluid(i) ? 1 : 0;
    return n;
  };
  auto with = build_scene<3>(cells);
  auto without = build_scene<3>(cells.without({"cell", "cells", "validation"}));
  ASSERT_TRUE(with->cells.has_value());
  double volume = 0.0;  // m^3
  for (std::size_t c = 0; c < with->cells->markers->count(); ++c)
    volume += with->cells->markers->cell(c).rest().volume() * 1e-18;
  const long taken = count_fluid(*without) - count_fluid(*with);
  const double dp3 = std::pow(0.8e-6, 3), shell = taken * dp3 - volume;
  const double percent = 100.0 * shell / (count_fluid(*with) * dp3);
  std::string note;
  for (const auto& n : with->notes)
    if (n.find("the fluid lattice gives up") != std::string::npos) note = n;
  ASSERT_FALSE(note.empty());
  // The note's numbers are the independent count's, as printed ({} and {:.4g}, {:.1f}).
  EXPECT_NE(note.find(fmt::format("gives up {} points", taken)), std::string::npos) << note;
  EXPECT_NE(note.find(fmt::format("a shell of {:.4g} m^3", shell)), std::string::npos) << note;
  EXPECT_NE(note.find(fmt::format("{:.1f} % of the fluid's volume", percent)), std::string::npos) << note;
  // The shell is the fluid kept 0.75 dp off every vertex: more than half the cells' volume here.
  EXPECT_GT(shell, 0.5 * volume);
}

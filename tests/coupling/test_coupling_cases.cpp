// SPDX-License-Identifier: MIT
// Coupling validations through the hemosph case path (quick variants), and the torque on a disc
// spinning in fluid at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "coupling/coupled_step.hpp"
#include "tests/validation/quick_case.hpp"

TEST(CouplingCases, FreeSphereDragInPeriodicArrayWithinFivePercent) {
  // A free Bullet sphere pulled against the drive in a periodic cube at solid fraction 0.05
  // (a = 3.7 spacings): Hasimoto's drag factor 2.50 within 5 % (measured 2.445, 2.1 %, with the
  // central viscosity), the steady force balance within 1 %, and the sphere's velocity reported.
  expect_quick_case_passes("sphere_settling_hasimoto_3d", 3);
}

TEST(CouplingCases, FreeDiscInShearSpinsAtHalfTheShearRate) {
  // Jeffery: w = -gamma/2 within 5 % (measured -0.04931 rad/s, 1.4 %, a = 4 spacings); drift and
  // particle Reynolds number reported.
  expect_quick_case_passes("jeffery_disc_couette_2d", 3);
}

// A heavy disc (it keeps its spin) turning at w in fluid at rest in the Couette cell of the Jeffery
// case, walls at rest: the torque on it is the rotlet's, 4 pi mu a^2 w, raised by the walls at
// 8 radii by O((a/H)^2) ~ 1 %. Measured +1.3 % at a = 4 spacings with the central viscosity
// (monaghan_2005); the Morris form gave 53 % of it (docs/coupling.md). 5 %: the tolerance.
TEST(CouplingCases, TorqueOnSpinningDiscIsTheRotlets) {
  const double w = -0.05, a = 62.5e-6, mu = 1e-3;
  // The Jeffery case without its validation block (with the walls at rest it is no Jeffery orbit,
  // and its monitor refuses it).
  std::ifstream in(HEMOSPH_SOURCE_DIR "/cases/validation/jeffery_disc_couette_2d.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto block = yaml.find("\nvalidation:");
  ASSERT_NE(block, std::string::npos);
  yaml.erase(block + 1);  // the validation block is the file's last
  const auto r = hemosph::app::CaseReader::from_string(
      yaml, "jeffery_disc_spinning.yaml",
      {"particles.spacing=15.625um", "obstacles[0].density=1e12kg/m^3", "fluid.initial_shear_rate=0 s^-1",
       "walls[0].velocity=[0, 0]", "walls[1].velocity=[0, 0]", "fluid.sound_speed=0.1 m/s"});
  auto s = hemosph::app::build_scene<2>(r);
  auto& p = s->solver->particles();
  auto& disc = s->coupling.body(s->obstacles.bodies.front());
  auto state = disc.state();
  state[12] = w;  // angular velocity about z (RigidBody::state layout)
  disc.restore(state);
  s->coupling.publish(p);
  s->solver->initialize();
  // 0.06 s: 15 spin-up times a^2/nu, the rotlet established over the disc's neighbourhood.
  while (s->solver->time() < 0.06) hemosph::coupling::coupled_step(*s->solver, s->coupling);
  const double rotlet = -4.0 * std::numbers::pi * mu * a * a * w;
  std::printf("  torque %.5g N m/m, rotlet %.5g (ratio %.4f)\n", disc.torque_z(), rotlet, disc.torque_z() / rotlet);
  EXPECT_NEAR(disc.torque_z() / rotlet, 1.0, 0.05);
}

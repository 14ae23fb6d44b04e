// SPDX-License-Identifier: MIT
// Stokes flow through periodic arrays of cylinders (obstacles of boundary particles) against
// Sangani & Acrivos (1982), in the quick variants (L/20 to L/40): drag F/(mu U) within 5 % at solid
// fractions 0.1-0.6 and the steady force balance on the obstacle within 1 %; and the Re ~ 1
// lattice case of Morris et al. (1997). Rows: drag, permeability (reported), force balance.
#include <gtest/gtest.h>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "quick_case.hpp"

TEST(CylinderArray, DragWithinFivePercentAtSolidFractions01To06) {
  for (const char* name : {"cylinder_array_phi010_2d", "cylinder_array_phi020_2d", "cylinder_array_phi030_2d",
                           "cylinder_array_phi040_2d", "cylinder_array_phi050_2d", "cylinder_array_phi060_2d"}) {
    SCOPED_TRACE(name);
    expect_quick_case_passes(name, 3);
  }
}

TEST(CylinderArray, MorrisLatticeAtReynoldsOne) { expect_quick_case_passes("cylinder_lattice_morris1997_2d", 3); }

TEST(CylinderArray, ObstacleParticlesSealNothingAndFluidStaysOut) {
  // The obstacle's particles sit inside the disc only (depth > 0), at most wall_layers deep, with
  // unit normals pointing out of the disc; no fluid particle starts inside it.
  const hemosph::app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/validation/cylinder_array_phi040_2d.yaml",
                                   {"particles.spacing=50um"});
  auto s = hemosph::app::build_scene<2>(r);
  const auto& p = s->solver->particles();
  ASSERT_EQ(s->obstacle_bodies.size(), 1u);
  const double R = r.quantity("obstacles[0].radius");
  const Eigen::Vector2d c(0.5e-3, 0.5e-3);
  std::size_t markers = 0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const double d = (p.position[i] - c).norm();
    if (p.is_fluid(i)) {
      EXPECT_GE(d, R) << "fluid particle inside the cylinder";
      continue;
    }
    if (p.body[i] != s->obstacle_bodies[0]) continue;
    ++markers;
    EXPECT_LT(d, R);
    EXPECT_NEAR(p.wall_distance[i], R - d, 1e-12);
    EXPECT_LE(p.wall_distance[i], s->wall_layers * 50e-6);
    EXPECT_NEAR(p.wall_normal[i].norm(), 1.0, 1e-12);
    EXPECT_GT(p.wall_normal[i].dot(p.position[i] - c), 0.0);
  }
  EXPECT_GT(markers, 50u);
}

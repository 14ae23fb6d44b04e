// SPDX-License-Identifier: MIT
// Stokes flow through periodic arrays of cylinders (obstacles of boundary particles) against
// Sangani & Acrivos (1982), in the quick variants (L/20 to L/40): drag F/(mu U) within 5 % at solid
// fractions 0.1-0.6 and the steady force balance on the obstacle within 1 %; and the Re ~ 1
// lattice case of Morris et al. (1997). Rows: drag, permeability (reported), force balance.
#include <gtest/gtest.h>

#include <filesystem>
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

TEST(SphereArray, PeriodicStokesDragWithinFivePercent) {
  // One sphere per periodic cube at solid fraction 0.05 (a = 3.7 spacings in the quick variant):
  // Hasimoto's periodic-array drag factor 2.50 (measured 2.513, 0.6 %).
  expect_quick_case_passes("sphere_array_hasimoto_3d", 2);
}

TEST(CylinderArray, MorrisLatticeAtReynoldsOne) { expect_quick_case_passes("cylinder_lattice_morris1997_2d", 3); }

TEST(CylinderArray, ObstacleParticlesSealNothingAndFluidStaysOut) {
  // The obstacle's particles sit inside the disc only (depth > 0), at most wall_layers deep, with
  // unit normals pointing out of the disc; no fluid particle starts inside it.
  const hemosph::app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/validation/cylinder_array_phi040_2d.yaml",
                                   {"particles.spacing=50um"});
  auto s = hemosph::app::build_scene<2>(r);
  const auto& p = s->solver->particles();
  ASSERT_EQ(s->obstacles.bodies.size(), 1u);
  const double R = r.quantity("obstacles[0].radius");
  const Eigen::Vector2d c(0.5e-3, 0.5e-3);
  std::size_t markers = 0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const double d = (p.position[i] - c).norm();
    if (p.is_fluid(i)) {
      EXPECT_GE(d, R) << "fluid particle inside the cylinder";
      continue;
    }
    if (p.body[i] != s->obstacles.bodies[0]) continue;
    ++markers;
    EXPECT_LT(d, R);
    EXPECT_NEAR(p.wall_distance[i], R - d, 1e-12);
    EXPECT_LE(p.wall_distance[i], s->layout.wall_layers * 50e-6);
    EXPECT_NEAR(p.wall_normal[i].norm(), 1.0, 1e-12);
    EXPECT_GT(p.wall_normal[i].dot(p.position[i] - c), 0.0);
  }
  EXPECT_GT(markers, 50u);
}

TEST(PorousMatrix, PermeabilityOfTheQuickMatrixWithOpenPores) {
  // cases/porous/darcy_matrix_2d.yaml, quick (4 x 4 grains): the flow passes the matrix (K of the
  // order of Kozeny-Carman, not the ~0 of sealed throats) and the steady force balance holds.
  const auto r = hemosph::app::run_validation_case(
      HEMOSPH_SOURCE_DIR "/cases/porous/darcy_matrix_2d.yaml", false,
      (std::filesystem::temp_directory_path() / "hemosph_test_validation" / "porous_matrix").string());
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows.size(), 4u);
  for (const auto& row : r.rows) {
    std::printf("  %-70s %.4g\n", row.metric.c_str(), row.value);
    EXPECT_TRUE(row.pass || row.informational) << row.metric;
  }
  // Between the square array at the same porosity (K/d^2 = 0.00295 from Sangani & Acrivos) and
  // twice it: jitter opens some throats and narrows others.
  EXPECT_GT(r.rows[0].value, 0.8 * 0.00295);
  EXPECT_LT(r.rows[0].value, 2.0 * 0.00295);
}

TEST(PorousMatrix, SameSeedSameMatrixAndSealingGapsRefused) {
  auto grains = [](const std::vector<std::string>& sets) {
    const hemosph::app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/porous/darcy_matrix_2d.yaml", sets);
    auto s = hemosph::app::build_scene<2>(r);
    std::vector<Eigen::Vector2d> x;
    const auto& p = s->solver->particles();
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.body[i] == s->obstacles.bodies.at(0)) x.push_back(p.position[i]);
    return x;
  };
  const auto a = grains({}), b = grains({}), c = grains({"porous_matrix.seed=2"});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ((a[i] - b[i]).norm(), 0.0);
  bool differ = a.size() != c.size();
  for (std::size_t i = 0; !differ && i < a.size(); ++i) differ = (a[i] - c[i]).norm() > 0.0;
  EXPECT_TRUE(differ);
  EXPECT_THROW(grains({"porous_matrix.gap=15um"}), hemosph::app::CaseError);  // 1.5 spacings would seal
}

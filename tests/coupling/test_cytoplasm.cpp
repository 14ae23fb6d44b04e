// SPDX-License-Identifier: MIT
// Cells filled with cytoplasm (cell.interior: cytoplasm): the particles inside a membrane carry the
// cytoplasm's viscosity and do not interact with the plasma outside (fluid::Model::compartments),
// so the membrane alone passes momentum between them; over a run in shear no particle changes side.
#include <gtest/gtest.h>

#include <cmath>

#include "app/case/reader.hpp"
#include "app/scene.hpp"
#include "bodies/cells/membrane_mesh.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/coupled_step.hpp"
#include "fluid/solver.hpp"

using namespace hemosph;

TEST(Cytoplasm, FluidOfDifferentCompartmentsDoesNotInteract) {
  // Two fluid particles 0.8 dp apart with different velocities and densities: in one compartment
  // they exchange momentum and mass rate; in two they do not (nothing else is in range).
  for (std::uint32_t other : {0u, 1u}) {
    fluid::Model<3> m;
    m.dp = 1e-6;
    m.h = 1.3 * m.dp;
    m.rho0 = 1000.0;
    m.c0 = 1.0;
    m.eos = fluid::eos::Tait{m.rho0, m.c0, 7.0, 0.0};
    m.viscosity = fluid::ViscosityModel::morris_1997;
    m.compartments = true;
    fluid::Domain<3> d;
    d.lo = fluid::Vec<3>::Zero();
    d.hi = fluid::Vec<3>::Constant(10e-6);
    fluid::Solver<3> s(m, d);
    auto& p = s.particles();
    const double mass = m.rho0 * 1e-18;
    p.add(fluid::Kind::fluid, fluid::Vec<3>(5e-6, 5e-6, 5e-6), mass, 1001.0, 1.2e-3);
    p.add(fluid::Kind::fluid, fluid::Vec<3>(5.8e-6, 5e-6, 5e-6), mass, 999.0, 6e-3);
    p.velocity[0] = fluid::Vec<3>(1e-3, 2e-3, 0.0);
    p.compartment[1] = other;
    s.initialize();
    const std::size_t a = p.id[0] == 0 ? 0 : 1;  // the particles are sorted by cell
    if (other == 0) {
      EXPECT_GT(p.acceleration[a].norm(), 0.0);
      EXPECT_NE(p.density_rate[a], 0.0);
    } else {
      EXPECT_EQ(p.acceleration[a].norm(), 0.0);  // exactly: no pair term is evaluated
      EXPECT_EQ(p.density_rate[a], 0.0);
    }
  }
}

TEST(Cytoplasm, NoParticleCrossesTheMembraneInShear) {
  // One cytoplasm-filled cell in Couette flow at 1000 1/s (rbc_shear at 1 um, 252 vertices),
  // 1500 steps (0.13 ms, 0.13 strain units): every particle stays on its side of the membrane.
  const app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/cells/rbc_shear.yaml",
                          {"particles.spacing=1um", "cell.vertices=252", "cell.interior=cytoplasm", "time.end=1ms"});
  auto scene = app::build_scene<3>(r);
  auto& solver = *scene->solver;
  auto& p = solver.particles();
  std::size_t cytoplasm = 0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i) && p.compartment[i] > 0) {
      ++cytoplasm;
      EXPECT_DOUBLE_EQ(p.viscosity[i], 6e-3);
    }
  // The 94 um^3 interior at 1 um spacing less the points within 0.75 dp of a vertex: 16 (a disc
  // 1-2.6 um thick holds few points at this spacing; 0.5 um is the resolution for its flow).
  EXPECT_GE(cytoplasm, 10u);
  scene->coupling.publish(p);
  solver.initialize();
  scene->coupling.collect(p);
  const auto& cells = *scene->cells->markers;
  long wrong_side = 0;
  for (int k = 0; k < 1500; ++k) {
    coupling::coupled_step(solver, scene->coupling, 1e9);
    if (k % 100 != 99) continue;
    const auto v = cells.cell(0).positions();
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i)) continue;
      Eigen::Vector3d x = p.position[i] / 1e-6;
      const Eigen::Vector3d c = cells.cell(0).measure().centroid;
      x.x() -= 16.0 * std::round((x.x() - c.x()) / 16.0);  // periodic x and z (16 x 12 um)
      x.z() -= 12.0 * std::round((x.z() - c.z()) / 12.0);
      double nearest = 1e300;
      for (const auto& q : v) nearest = std::min(nearest, (q - x).norm());
      if (nearest < 0.25) continue;  // touching the membrane: either side of a triangle's chord
      const bool in = bodies::winding_number(v, cells.cell(0).rest(), x) > 0.5;
      if (in != (p.compartment[i] > 0)) ++wrong_side;
    }
  }
  EXPECT_EQ(wrong_side, 0);
  // Volume conservation holds with the incompressible interior too (the empty cell: < 1 %).
  EXPECT_LT(std::abs(cells.cell(0).measure().volume_ratio - 1.0), 0.01);
}

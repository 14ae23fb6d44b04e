// SPDX-License-Identifier: MIT
// Many cells: placement at a haematocrit without overlap, contact forces that conserve momentum
// and keep cells apart, and a parallel step identical to the serial one.
#include <gtest/gtest.h>

#include <omp.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

#include "bodies/cells/cell_population.hpp"
#include "bodies/cells/evans_fung_1972.hpp"

namespace hb = hemosph::bodies;

namespace {

const hb::MembraneMesh& mesh252() {
  static const hb::MembraneMesh m = hb::make_evans_fung_mesh(5);
  return m;
}

}  // namespace

TEST(CellPlacement, HaematocritWithoutOverlapInsideTheLumen) {
  hb::Lumen lumen;
  lumen.radius = 8.0;
  lumen.length = 60.0;
  const double gap = 0.3;
  // Random sequential addition with random orientations reaches about 0.2 in a lumen of two cell
  // diameters (the jamming limit of the method, docs/cells.md); 0.15 is well inside it.
  const auto p = hb::place_cells(mesh252(), lumen, 0.15, 7, gap);
  ASSERT_TRUE(p.error.empty()) << p.error;
  // round(0.25 V_lumen / V_cell) cells: the achieved haematocrit is within one cell of the target.
  EXPECT_EQ(static_cast<int>(p.cells.size()), p.wanted);
  EXPECT_NEAR(p.haematocrit, 0.15, 0.5 * mesh252().volume() / lumen.volume());
  hb::Positions x;
  std::vector<int> cell_of;
  for (std::size_t c = 0; c < p.cells.size(); ++c)
    for (const auto& v : mesh252().vertices) {
      x.push_back(p.cells[c].rotation * v + p.cells[c].centre);
      cell_of.push_back(static_cast<int>(c));
      ASSERT_LE(std::hypot(x.back().y(), x.back().z()), lumen.radius - gap + 1e-12);
      ASSERT_GE(x.back().x(), lumen.x0);
      ASSERT_LE(x.back().x(), lumen.x0 + lumen.length);
    }
  EXPECT_GE(hb::CellContact::min_separation(x, cell_of, 1.0), gap);
  // Same seed, same placement; another seed, another.
  const auto again = hb::place_cells(mesh252(), lumen, 0.15, 7, gap);
  EXPECT_EQ((again.cells[3].centre - p.cells[3].centre).norm(), 0.0);
  const auto other = hb::place_cells(mesh252(), lumen, 0.15, 8, gap);
  EXPECT_GT((other.cells[3].centre - p.cells[3].centre).norm(), 1e-3);
}

TEST(CellPlacement, TooFullIsAClearError) {
  hb::Lumen lumen;
  lumen.radius = 5.0;
  lumen.length = 20.0;
  const auto p = hb::place_cells(mesh252(), lumen, 0.8, 1, 0.3, 200);
  EXPECT_FALSE(p.error.empty());
  EXPECT_NE(p.error.find("lower the haematocrit"), std::string::npos);
}

TEST(CellContact, PairForcesCancelAndRepel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  hb::Positions x(400);
  std::vector<int> cell_of(400);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = Eigen::Vector3d(u(rng), u(rng), u(rng));
    cell_of[i] = static_cast<int>(i % 4);
  }
  const hb::CellContact contact(0.3, 0.1);
  hb::Positions f(x.size(), Eigen::Vector3d::Zero());
  const auto pairs = contact.add_forces(x, cell_of, f);
  EXPECT_GT(pairs, 100u);
  Eigen::Vector3d net = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    net += f[i];
    torque += x[i].cross(f[i]);
  }
  EXPECT_LT(net.norm(), 1e-14);     // pair by pair, round-off only
  EXPECT_LT(torque.norm(), 1e-13);  // central forces
  // Brute force: the same pairs and forces.
  hb::Positions g(x.size(), Eigen::Vector3d::Zero());
  std::size_t brute = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const Eigen::Vector3d r = x[i] - x[j];
      if (cell_of[i] == cell_of[j] || r.norm() >= 0.3) continue;
      const Eigen::Vector3d fi = 0.1 * (0.3 - r.norm()) * r.normalized();
      g[i] += fi;
      g[j] -= fi;
      ++brute;
    }
  EXPECT_EQ(pairs, brute);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT((f[i] - g[i]).norm(), 1e-14);
}

TEST(CellContact, PeriodicAlongXMatchesMinimumImageBruteForce) {
  // Nodes in a periodic box of length 2.2 um along x (not a multiple of the range: the bins are
  // stretched), positions anywhere in [-3, 5] (cells carry unwrapped coordinates): every pair within
  // the range by the minimum image is found, with the brute-force force, and the forces still cancel.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-3.0, 5.0), u(0.0, 1.0);
  const double L = 2.2;
  hb::Positions x(300);
  std::vector<int> cell_of(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = Eigen::Vector3d(ux(rng), u(rng), u(rng));
    cell_of[i] = static_cast<int>(i % 3);
  }
  hb::CellContact contact(0.3, 0.1);
  contact.set_periodic_x(L);
  hb::Positions f(x.size(), Eigen::Vector3d::Zero());
  const auto pairs = contact.add_forces(x, cell_of, f);
  hb::Positions g(x.size(), Eigen::Vector3d::Zero());
  std::size_t brute = 0, across = 0;
  Eigen::Vector3d net = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    net += f[i];
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      Eigen::Vector3d r = x[i] - x[j];
      const double shift = L * std::round(r.x() / L);
      r.x() -= shift;
      if (cell_of[i] == cell_of[j] || r.norm() >= 0.3) continue;
      const Eigen::Vector3d fi = 0.1 * (0.3 - r.norm()) * r.normalized();
      g[i] += fi;
      g[j] -= fi;
      ++brute;
      if (shift != 0.0) ++across;
    }
  }
  EXPECT_GT(across, 10u);  // the test does exercise pairs across images
  EXPECT_EQ(pairs, brute);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT((f[i] - g[i]).norm(), 1e-14);
  EXPECT_LT(net.norm(), 1e-14);
  EXPECT_THROW(contact.set_periodic_x(0.8), std::invalid_argument);  // under three ranges
}

TEST(CellContact, WallOfVaryingRadiusPushesTowardTheAxis) {
  // A wall whose radius narrows along x (a throat): a node 0.1 um inside the local radius is pushed
  // radially inward by k (rc - gap); one further inside than rc feels nothing.
  hb::CellContact contact(0.3, 0.1);
  hb::CylinderWall w;
  w.radius_at = [](double s) { return 5.0 - 0.1 * s; };
  contact.set_wall(w);
  const hb::Positions x = {{10.0, 0.0, 3.9}, {0.0, 3.0, 0.0}};  // R(10) = 4: gap 0.1; R(0) = 5: gap 2
  hb::Positions f(2, Eigen::Vector3d::Zero());
  contact.add_forces(x, {0, 1}, f);
  EXPECT_NEAR(f[0].z(), -0.1 * (0.3 - 0.1), 1e-14);
  EXPECT_NEAR(f[0].x(), 0.0, 1e-15);
  EXPECT_EQ(f[1].norm(), 0.0);
}

TEST(CellPopulation, TwoCellsPushedTogetherStayApartAndParallelIsSerial) {
  // Two cells stacked face to face (centres 3 um apart, rims 2.57 um thick), pressed together by
  // 50 pN each and settled by the relaxation drag: contact holds them apart (in contact, not
  // crossed). 1 and 2 threads give identical positions.
  std::vector<hb::CellPlacement> pl(2);
  pl[1].centre = Eigen::Vector3d(0, 0, 3.0);
  hb::Positions final1;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    hb::CellPopulation pop(mesh252(), hb::MembraneModel{}, pl, hb::CellContact(0.3, 0.1));
    for (auto& f : pop.external_load(0)) f = Eigen::Vector3d(0, 0, 2e-4);  // 0.2 pN per node toward the other
    for (auto& f : pop.external_load(1)) f = Eigen::Vector3d(0, 0, -2e-4);
    pop.cell(0).set_relaxation_drag(0.05);
    pop.cell(1).set_relaxation_drag(0.05);
    const double dt = pop.stable_time_step();
    for (int k = 0; k < 1000; ++k) pop.step(dt);
    const auto x = pop.positions();
    EXPECT_GT(hb::CellContact::min_separation(x, pop.cell_of_node(), 1.0), 0.05);
    EXPECT_GT(pop.contact_pairs(), 0u);
    if (threads == 1)
      final1 = x;
    else
      for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ((x[i] - final1[i]).norm(), 0.0);
  }
  omp_set_num_threads(1);
}

TEST(CellPopulation, ParkedCellsTouchNothingAndRest) {
  // Three cells in the same place (an inflow's pool parked outside the fluid): parked, they feel no
  // contact and do not move however they overlap. Cell 0 then becomes active, 0.2 um apart from
  // cell 1 (within the 0.3 um contact range) and pressed toward it: it feels the contact of the
  // active cell 1 (which is pushed away) but not of the parked cell 2 it overlaps.
  std::vector<hb::CellPlacement> pl(3);
  hb::CellPopulation pop(mesh252(), hb::MembraneModel{}, pl, hb::CellContact(0.3, 0.1));
  for (std::size_t c = 0; c < 3; ++c) pop.set_mode(c, hb::CellMode::parked);
  const auto x0 = pop.positions();
  double dt = pop.stable_time_step();  // the contact spring's alone: no cell steps
  for (int k = 0; k < 20; ++k) pop.step(dt);
  EXPECT_EQ(pop.contact_pairs(), 0u);
  const auto x1 = pop.positions();
  for (std::size_t i = 0; i < x0.size(); ++i) ASSERT_EQ((x1[i] - x0[i]).norm(), 0.0);

  auto y = pop.cell(1).positions();  // discs face z, 2.57 um thick: 2.77 um along z is 0.2 um clear
  for (auto& q : y) q.z() += 2.77;
  pop.cell(1).set_positions(y);
  pop.set_mode(0, hb::CellMode::active);
  pop.set_mode(1, hb::CellMode::active);
  dt = pop.stable_time_step();  // now the active cells' limit
  pop.step(dt);
  EXPECT_GT(pop.contact_pairs(), 0u);  // 0 with 1 (0 with 2 would be thousands of pairs: they coincide)
  const auto f = pop.contact_forces();
  double fz0 = 0.0, fz2 = 0.0;
  for (std::size_t i = 0; i < mesh252().vertices.size(); ++i)
    fz0 += f[i].z(), fz2 += f[2 * mesh252().vertices.size() + i].z();
  EXPECT_LT(fz0, 0.0);  // pushed away from cell 1, along -z
  EXPECT_EQ(fz2, 0.0);
  const auto z = pop.cell(2).positions();
  for (std::size_t i = 0; i < z.size(); ++i) ASSERT_EQ((z[i] - x0[2 * z.size() + i]).norm(), 0.0);
}

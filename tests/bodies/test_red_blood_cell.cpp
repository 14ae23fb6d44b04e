// SPDX-License-Identifier: MIT
// The Bullet cell (bodies/cells/red_blood_cell): the resting shape is an equilibrium, rigid motion
// is not damped (momentum and angular momentum kept with membrane viscosity on), the stretched
// equilibrium does not depend on the time step or the relaxation drag, while Bullet's classic
// position-based soft body does (the reason this path is not used).
#include <gtest/gtest.h>

#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <Eigen/Geometry>

#include "bodies/cells/evans_fung_1972.hpp"
#include "bodies/cells/optical_tweezers.hpp"
#include "bodies/cells/red_blood_cell.hpp"

namespace hb = hemosph::bodies;

namespace {

const hb::MembraneMesh& mesh252() {
  static const hb::MembraneMesh m = hb::make_evans_fung_mesh(5);
  return m;
}

Eigen::Vector3d momentum(const hb::RedBloodCell& c) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const auto v = c.velocities();
  for (std::size_t i = 0; i < v.size(); ++i) p += c.node_mass(i) * v[i];
  return p;
}

Eigen::Vector3d angular_momentum(const hb::RedBloodCell& c) {
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  const auto x = c.positions();
  const auto v = c.velocities();
  for (std::size_t i = 0; i < v.size(); ++i) l += c.node_mass(i) * x[i].cross(v[i]);
  return l;
}

}  // namespace

TEST(RedBloodCell, RestShapeIsAnEquilibrium) {
  hb::MembraneModel model;
  model.membrane_viscosity = 1e-6;
  hb::RedBloodCell cell(mesh252(), model);
  const auto x0 = cell.positions();
  const double dt = cell.stable_time_step();
  for (int k = 0; k < 5000; ++k) cell.step(dt);  // ~1 ms, many periods of the stiffest modes
  const auto x = cell.positions();
  double drift = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) drift = std::max(drift, (x[i] - x0[i]).norm());
  // Forces at rest are round-off (~1e-15 nN); over 5000 steps that moves nothing measurable.
  EXPECT_LT(drift, 1e-9);
  const auto m = cell.measure();
  EXPECT_NEAR(m.area_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m.volume_ratio, 1.0, 1e-12);
}

TEST(RedBloodCell, RigidMotionIsNotDamped) {
  // Membrane viscosity on (edge dashpots, solved implicitly by Bullet): a rigid translation plus
  // rotation has no relative velocity along any edge, so it must coast. Symplectic Euler with
  // central forces keeps linear and angular momentum exactly, and so does the dashpot solve (every
  // iterate is a sum of central pair impulses): round-off only.
  hb::MembraneModel model;
  model.membrane_viscosity = 1e-6;
  hb::RedBloodCell cell(mesh252(), model,
                        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                        Eigen::Vector3d(5, -2, 1));
  const Eigen::Vector3d V(0.01, -0.02, 0.005);  // um/us (cm/s)
  const Eigen::Vector3d omega(0, 0, 2e-4);      // rad/us: 200 rad/s, tank-treading rates of shear flow
  const auto x = cell.positions();
  const Eigen::Vector3d c = cell.measure().centroid;
  hb::Positions v(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) v[i] = V + omega.cross(x[i] - c);
  cell.set_velocities(v);
  const Eigen::Vector3d p0 = momentum(cell), l0 = angular_momentum(cell);
  const double dt = cell.stable_time_step();
  for (int k = 0; k < 1000; ++k) cell.step(dt);
  EXPECT_LT((momentum(cell) - p0).norm(), 1e-9 * p0.norm());
  EXPECT_LT((angular_momentum(cell) - l0).norm(), 1e-6 * l0.norm());
  // The centroid moved with V: 1000 dt * V.
  const Eigen::Vector3d moved = cell.measure().centroid - c;
  EXPECT_LT((moved - 1000 * dt * V).norm(), 1e-6 * (1000 * dt * V).norm());
  // A drag on absolute velocity (the relaxation device) does damp it: the check above can fail.
  cell.set_relaxation_drag(0.01);
  for (int k = 0; k < 2000; ++k) cell.step(dt);
  EXPECT_LT(momentum(cell).norm(), 0.1 * p0.norm());
}

TEST(RedBloodCell, StretchedEquilibriumIndependentOfTimeStepAndDrag) {
  // The same physics at dt and dt/2 (and twice the drag): the equilibrium at 100 pN must agree to
  // the relaxation tolerance (1e-4 um, a few of them after accumulation).
  double da[3], dtr[3];
  const double dts[3] = {1.0, 0.5, 1.0}, drags[3] = {0.2, 0.2, 0.4};
  for (int k = 0; k < 3; ++k) {
    hb::RedBloodCell cell(mesh252(), hb::MembraneModel{});
    hb::TweezersSettings s;
    s.drag_rate = drags[k];
    s.time_step = dts[k] * cell.stable_time_step();
    hb::OpticalTweezers tw(cell, s);
    const auto p = tw.equilibrate(0.1);  // nN
    ASSERT_TRUE(p.converged);
    da[k] = p.shape.axial;
    dtr[k] = p.shape.transverse;
  }
  EXPECT_NEAR(da[1], da[0], 2e-3);
  EXPECT_NEAR(dtr[1], dtr[0], 2e-3);
  EXPECT_NEAR(da[2], da[0], 2e-3);
  EXPECT_GT(da[0], 12.0);  // and it did stretch (about 13.5 um)
}

TEST(RedBloodCell, ClassicPositionBasedSoftBodyDependsOnTimeStep) {
  // Bullet's btSoftRigidDynamicsWorld: links are position constraints; each solver iteration
  // removes kLST of the length error, so the effective stiffness ~ kLST m / dt^2 changes with dt
  // (notes/bullet-soft-body.md). Same mesh, same loads, two steps: the diameters differ a lot.
  double da[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 0.2 : 0.1;  // us
    btSoftBodyRigidBodyCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btSoftRigidDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
    world.setGravity(btVector3(0, 0, 0));
    world.getWorldInfo().m_gravity.setZero();
    world.getWorldInfo().m_sparsesdf.Initialize();
    const auto& m = mesh252();
    std::vector<btVector3> x;
    std::vector<btScalar> mass(m.vertices.size(), 100.0 / m.vertices.size());
    for (const auto& v : m.vertices) x.emplace_back(v.x(), v.y(), v.z());
    auto* body = new btSoftBody(&world.getWorldInfo(), static_cast<int>(x.size()), x.data(), mass.data());
    for (const auto& e : m.edges) body->appendLink(e[0], e[1]);
    for (const auto& t : m.triangles) body->appendFace(t[0], t[1], t[2]);
    body->m_materials[0]->m_kLST = 0.1;
    body->m_cfg.piterations = 4;
    body->m_cfg.kDP = 0.01;
    body->m_cfg.collisions = 0;
    body->setActivationState(DISABLE_DEACTIVATION);
    world.addSoftBody(body);
    int left = 0, right = 0;
    for (int i = 0; i < body->m_nodes.size(); ++i) {
      if (m.vertices[i].x() < m.vertices[left].x()) left = i;
      if (m.vertices[i].x() > m.vertices[right].x()) right = i;
    }
    for (int step = 0; step < static_cast<int>(2000 / dt); ++step) {
      body->addForce(btVector3(-0.05, 0, 0), left);
      body->addForce(btVector3(0.05, 0, 0), right);
      world.stepSimulation(dt, 0);
    }
    da[k] = body->m_nodes[right].m_x.x() - body->m_nodes[left].m_x.x();
    world.removeSoftBody(body);
    delete body;
  }
  // Halving dt stiffens the classic body: the stretch changes by more than 10 %.
  EXPECT_GT(std::abs(da[0] - da[1]), 0.1 * (da[0] - 7.8)) << "dt 0.2: " << da[0] << " um, dt 0.1: " << da[1] << " um";
}

// SPDX-License-Identifier: MIT
#include "bodies/rigid/rigid_body.hpp"

#include <stdexcept>

#include <btBulletDynamicsCommon.h>

namespace hemosph::bodies {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

struct RigidBody::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  btSphereShape shape{1.0};  // Bullet wants a shape; no contacts are generated from it
  std::unique_ptr<btRigidBody> body;
};

RigidBody::RigidBody(const RigidBodySpec& spec) : spec_(spec), bt_(std::make_unique<Bullet>()) {
  if (!(spec.mass > 0.0) || !(spec.inertia.minCoeff() > 0.0))
    throw std::invalid_argument("a rigid body needs a positive mass and positive moments of inertia");
  bt_->world.setGravity(btVector3(0, 0, 0));
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, &bt_->shape, bt(spec.inertia));
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(bt(spec.position));
  bt_->body = std::make_unique<btRigidBody>(info);
  auto& b = *bt_->body;
  b.setActivationState(DISABLE_DEACTIVATION);  // never put to sleep at the small speeds of Stokes flow
  b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  b.setFlags(b.getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);  // explicit Euler equations, as the fluid
  if (spec.planar) {
    b.setLinearFactor(btVector3(1, 1, 0));
    b.setAngularFactor(btVector3(0, 0, 1));
  }
  b.setLinearVelocity(bt(spec.velocity));
  b.setAngularVelocity(bt(spec.angular_velocity));
  bt_->world.addRigidBody(&b);
  b.setGravity(btVector3(0, 0, 0));
}

RigidBody::~RigidBody() {
  if (bt_ && bt_->body) bt_->world.removeRigidBody(bt_->body.get());
}

void RigidBody::advance(double dt, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  auto& b = *bt_->body;
  b.clearForces();
  b.applyCentralForce(bt(force));
  b.applyTorque(bt(torque));
  // maxSubSteps = 0: exactly one internal step of dt (no fixed-step interpolation).
  bt_->world.stepSimulation(dt, 0);
}

Eigen::Vector3d RigidBody::position() const { return eig(bt_->body->getCenterOfMassPosition()); }

Eigen::Matrix3d RigidBody::rotation() const {
  const btMatrix3x3& m = bt_->body->getCenterOfMassTransform().getBasis();
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

Eigen::Vector3d RigidBody::velocity() const { return eig(bt_->body->getLinearVelocity()); }
Eigen::Vector3d RigidBody::angular_velocity() const { return eig(bt_->body->getAngularVelocity()); }

void RigidBody::state(double* out) const {
  const btTransform& t = bt_->body->getCenterOfMassTransform();
  const btQuaternion q = t.getRotation();
  const btVector3 x = t.getOrigin(), v = bt_->body->getLinearVelocity(), w = bt_->body->getAngularVelocity();
  const double s[kStateSize] = {x.x(), x.y(), x.z(), q.x(), q.y(), q.z(), q.w(),
                                v.x(), v.y(), v.z(), w.x(), w.y(), w.z()};
  for (int k = 0; k < kStateSize; ++k) out[k] = s[k];
}

void RigidBody::restore(const double* s) {
  btTransform t;
  t.setOrigin(btVector3(s[0], s[1], s[2]));
  t.setRotation(btQuaternion(s[3], s[4], s[5], s[6]));
  auto& b = *bt_->body;
  b.setCenterOfMassTransform(t);
  b.setLinearVelocity(btVector3(s[7], s[8], s[9]));
  b.setAngularVelocity(btVector3(s[10], s[11], s[12]));
}

}  // namespace hemosph::bodies

// SPDX-License-Identifier: MIT
// A rigid body moved by Bullet (btRigidBody in a btDiscreteDynamicsWorld of its own, double
// precision, SI units, no gravity and no collision response: every force comes from the caller).
// Bullet's step is semi-implicit Euler: v += dt F/m, w += dt I^-1 T, then x += dt v and the
// orientation by the exponential map of dt w (btTransformUtil::integrateTransform), so the
// momentum it gains in a step is exactly dt F (the coupling ledger relies on that).
//
// planar: motion in the x-y plane only (2D scenes): translation along z and rotation about x and y
// are locked (Bullet's linear/angular factors).
#pragma once
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hemosph::bodies {

struct RigidBodySpec {
  double mass = 1.0;                                           // kg (2D: kg per metre of depth)
  Eigen::Vector3d inertia = Eigen::Vector3d::Ones();           // principal moments, kg m^2
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          // of the centre of mass, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s
  bool planar = false;
};

class RigidBody {
 public:
  explicit RigidBody(const RigidBodySpec& spec);
  ~RigidBody();
  RigidBody(const RigidBody&) = delete;
  RigidBody& operator=(const RigidBody&) = delete;

  // One Bullet step of dt under the force and torque (about the centre of mass), held over it.
  void advance(double dt, const Eigen::Vector3d& force, const Eigen::Vector3d& torque);

  Eigen::Vector3d position() const;
  Eigen::Matrix3d rotation() const;  // body frame -> world
  Eigen::Vector3d velocity() const;
  Eigen::Vector3d angular_velocity() const;
  double mass() const { return spec_.mass; }
  const RigidBodySpec& spec() const { return spec_; }

  // State for checkpoints: position (3), quaternion x y z w (4), velocity (3), angular velocity (3).
  static constexpr int kStateSize = 13;
  void state(double* out) const;
  void restore(const double* in);

 private:
  struct Bullet;
  RigidBodySpec spec_;
  std::unique_ptr<Bullet> bt_;
};

}  // namespace hemosph::bodies

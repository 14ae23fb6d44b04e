// SPDX-License-Identifier: MIT
// A Bullet rigid body (bodies/rigid/rigid_body.hpp) as a body of the layer: its markers are boundary
// particles fixed in the body frame (a shell as deep as the kernel support, so the fluid sees a full
// wall), placed at X + R r_k with velocity V + w x (R r_k) on every publish: the no-slip velocity and
// the markers' own motion are the same, the rigid motion. The fluid's marker forces, summed in marker
// order, give the force and the torque about the centre of mass; with the external force (weight,
// the share of the driving pressure gradient, a force the case applies) they advance Bullet one step
// of the fluid's dt. Explicit, partitioned coupling: the body moves under the forces of the fluid
// step's last evaluation (its midpoint for the symplectic scheme), so the impulse it takes is
// exactly the opposite of the impulse the fluid took from it (the ledger checks it).
#pragma once
#include <functional>
#include <memory>

#include "bodies/rigid/rigid_body.hpp"
#include "coupling/body.hpp"

namespace hemosph::coupling {

template <int D>
class RigidBodyMarkers final : public Body<D> {
 public:
  // markers: body-frame offsets from the centre of mass and normals (the initial orientation is
  // the identity). external(t): the force on the body other than the fluid's, at time t.
  RigidBodyMarkers(std::string name, const bodies::RigidBodySpec& spec, std::vector<MarkerSeed<D>> markers,
                   std::function<fluid::Vec<D>(double)> external)
      : Body<D>(std::move(name)),
        body_(std::make_unique<bodies::RigidBody>(spec)),
        seeds_(std::move(markers)),
        external_(std::move(external)) {}

  const char* kind() const override { return "rigid"; }
  bool rewrites_positions() const override { return true; }
  bool dynamic() const override { return true; }

  // Markers move with the body: the no-slip velocity and the position_rate are both the rigid
  // velocity at the marker.
  void kinematics(std::size_t k, MarkerKinematics<D>& out) const override {
    const Eigen::Vector3d lever = rotation_ * lift(seeds_[k].position);
    out.position = drop(position_ + lever);
    out.normal = drop(rotation_ * lift(seeds_[k].normal));
    out.velocity = drop(velocity_ + omega_.cross(lever));
    out.position_rate = out.velocity;
  }

  void advance(double t, double dt) override {
    // Torque about the centre of mass with the levers of the evaluation the forces come from (the
    // symplectic midpoint: each marker half a step along its velocity). With central pair forces
    // (monaghan_2005) it is exactly minus the torque the fluid received.
    torque_ = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < seeds_.size() && k < this->marker_forces_.size(); ++k) {
      const Eigen::Vector3d lever = rotation_ * lift(seeds_[k].position);
      torque_ += (lever + 0.5 * dt * omega_.cross(lever)).cross(lift(this->marker_forces_[k]));
    }
    Eigen::Vector3d f = lift(this->force_);
    if (external_) f += lift(external_(t));
    body_->advance(dt, f, torque_);
    refresh();
  }

  double torque_z() const override { return torque_.z(); }
  fluid::Vec<D> momentum() const override { return drop(body_->mass() * velocity_); }
  std::vector<double> state() const override {
    std::vector<double> s(bodies::RigidBody::kStateSize);
    body_->state(s.data());
    return s;
  }
  void restore(const std::vector<double>& s) override {
    if (s.size() == static_cast<std::size_t>(bodies::RigidBody::kStateSize)) body_->restore(s.data());
    refresh();
  }

  fluid::Vec<D> position() const { return drop(position_); }
  fluid::Vec<D> velocity() const { return drop(velocity_); }
  Eigen::Vector3d angular_velocity() const { return omega_; }

 private:
  static Eigen::Vector3d lift(const fluid::Vec<D>& v) {
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int a = 0; a < D; ++a) out[a] = v[a];
    return out;
  }
  static fluid::Vec<D> drop(const Eigen::Vector3d& v) { return v.template head<D>(); }
  void refresh() {
    position_ = body_->position();
    rotation_ = body_->rotation();
    velocity_ = body_->velocity();
    omega_ = body_->angular_velocity();
  }

  std::unique_ptr<bodies::RigidBody> body_;
  std::vector<MarkerSeed<D>> seeds_;
  std::function<fluid::Vec<D>(double)> external_;
  Eigen::Vector3d position_ = body_->position(), velocity_ = body_->velocity(), omega_ = body_->angular_velocity();
  Eigen::Matrix3d rotation_ = body_->rotation();
  Eigen::Vector3d torque_ = Eigen::Vector3d::Zero();
};

}  // namespace hemosph::coupling

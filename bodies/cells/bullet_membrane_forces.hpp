// SPDX-License-Identifier: MIT
// The membrane's forces as Bullet deformable Lagrangian forces (btDeformableMultiBodyDynamicsWorld,
// explicit mode). Bullet 3.24 has no membrane element (notes/bullet-soft-body.md), so:
//  - MembraneElasticity: the conservative terms (springs, bending, area, volume), explicit: Bullet
//    adds dt f/m to the velocities (symplectic Euler with the position update that follows).
//  - MembraneDashpots: membrane viscosity, a central dashpot on every edge,
//    f_i = -gamma ((v_i - v_j) . e_ij) e_ij (the gamma_C term of Fedosov et al. 2010, Eq. 7; their
//    gamma_T term is left out because it damps rigid rotation). Bullet integrates damping forces
//    implicitly (backward Euler, see the class), so any gamma is stable. With gamma_T = 0
//    the network's membrane viscosity is eta_m = sqrt(3) gamma / 4 (their Eq. 17).
//  - RelaxationDrag: f_i = -c m_i v_i, implicit; a numerical device for quasi-static problems
//    (dynamic relaxation), off in flow. It damps rigid motion; equilibria do not depend on it.
//  - NodeLoad: external forces per node held in a persistent buffer (Bullet ignores
//    btSoftBody::addForce in this world), explicit; the tweezers and the fluid write it.
// One body per force object (one world per cell). Type ids are distinct: the world merges forces
// of equal type and would drop ours silently.
#pragma once
#include <memory>
#include <vector>

#include <BulletSoftBody/btDeformableLagrangianForce.h>
#include <Eigen/Core>

#include "bodies/cells/membrane_term.hpp"

namespace hemosph::bodies {

enum : int {
  kMembraneElasticityForce = 101,
  kMembraneDashpotForce = 102,
  kRelaxationDragForce = 103,
  kNodeLoadForce = 104,
};

// Base: a force on one soft body, none of Bullet's implicit-elastic machinery (explicit mode).
class SingleBodyForce : public btDeformableLagrangianForce {
 public:
  void addScaledElasticForceDifferential(btScalar, const TVStack&, TVStack&) override {}
  void addScaledDampingForceDifferential(btScalar, const TVStack&, TVStack&) override {}
  void buildDampingForceDifferentialDiagonal(btScalar, TVStack&) override {}
  void addScaledDampingForce(btScalar, TVStack&) override {}
  void addScaledExplicitForce(btScalar, TVStack&) override {}
  void addScaledForces(btScalar scale, TVStack& force) override {
    addScaledExplicitForce(scale, force);
    addScaledDampingForce(scale, force);
  }

 protected:
  btSoftBody& body() const { return *m_softBodies[0]; }
};

class MembraneElasticity final : public SingleBodyForce {
 public:
  void add_term(std::unique_ptr<MembraneTerm> term) { terms_.push_back(std::move(term)); }
  const std::vector<std::unique_ptr<MembraneTerm>>& terms() const { return terms_; }
  void addScaledExplicitForce(btScalar scale, TVStack& force) override;
  btDeformableLagrangianForceType getForceType() override {
    return static_cast<btDeformableLagrangianForceType>(kMembraneElasticityForce);
  }
  // Forces of every term at the body's current positions (and the total energy if wanted).
  double evaluate(Positions& f, bool want_energy = true) const;
  const Positions& positions() const;  // gathered in the last evaluation

 private:
  std::vector<std::unique_ptr<MembraneTerm>> terms_;
  mutable Positions x_, f_;
};

class MembraneDashpots final : public SingleBodyForce {
 public:
  MembraneDashpots(std::vector<std::array<int, 2>> edges, double gamma) : edges_(std::move(edges)), gamma_(gamma) {}
  // Backward Euler on the dashpots together with this step's explicit impulse I (elasticity and
  // load, which must be added to the world before this force): M dv = I + dt J (v^n + dv), i.e.
  // (M - dt J) dv = I + dt J v^n, J the dashpot Jacobian; M dv then replaces I. Damping the same
  // step's elastic impulse matters in the overdamped regime (a cell in plasma, or mass-scaled
  // quasi-statics), where the viscous velocity -J^-1 f must come out, not dt f / m. Solved here
  // rather than in Bullet's damping solve (whose absolute Krylov tolerance let angular momentum
  // drift by 1e-3 in 2000 steps), by conjugate gradients preconditioned with M: every iterate of
  // M dv - I is a sum of central pair impulses, so momentum and angular momentum are those of I
  // whatever the iteration count; the solve stops at 1e-10 of the right side.
  void addScaledExplicitForce(btScalar scale, TVStack& force) override;
  btDeformableLagrangianForceType getForceType() override {
    return static_cast<btDeformableLagrangianForceType>(kMembraneDashpotForce);
  }
  double gamma() const { return gamma_; }
  void set_gamma(double gamma) { gamma_ = gamma; }

 private:
  void apply_jacobian(const Positions& w, Positions& out) const;  // out = J w (dashpot forces)
  std::vector<std::array<int, 2>> edges_;
  double gamma_;
  mutable Positions e_, v_, b_, x_, r_, z_, p_, ap_;
  std::vector<double> mass_;
};

class RelaxationDrag final : public SingleBodyForce {
 public:
  explicit RelaxationDrag(double rate) : rate_(rate) {}  // c, 1/us
  void addScaledDampingForce(btScalar scale, TVStack& force) override;
  void addScaledDampingForceDifferential(btScalar scale, const TVStack& dv, TVStack& df) override;
  void buildDampingForceDifferentialDiagonal(btScalar scale, TVStack& diag) override;
  btDeformableLagrangianForceType getForceType() override {
    return static_cast<btDeformableLagrangianForceType>(kRelaxationDragForce);
  }
  void set_rate(double rate) { rate_ = rate; }

 private:
  double rate_;
};

class NodeLoad final : public SingleBodyForce {
 public:
  explicit NodeLoad(std::size_t nodes) : load_(nodes, Eigen::Vector3d::Zero()) {}
  void addScaledExplicitForce(btScalar scale, TVStack& force) override;
  btDeformableLagrangianForceType getForceType() override {
    return static_cast<btDeformableLagrangianForceType>(kNodeLoadForce);
  }
  Positions& load() { return load_; }  // nN per node
  const Positions& load() const { return load_; }

 private:
  Positions load_;
};

}  // namespace hemosph::bodies

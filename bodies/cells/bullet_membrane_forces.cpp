// SPDX-License-Identifier: MIT
#include "bodies/cells/bullet_membrane_forces.hpp"

#include <algorithm>

namespace hemosph::bodies {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

double MembraneElasticity::evaluate(Positions& f, bool want_energy) const {
  const btSoftBody& b = *m_softBodies[0];
  const int n = b.m_nodes.size();
  x_.resize(n);
  for (int i = 0; i < n; ++i) x_[i] = eig(b.m_nodes[i].m_x);
  f.assign(n, Eigen::Vector3d::Zero());
  double u = 0.0;
  for (const auto& t : terms_) u += t->add_forces(x_, f, want_energy);
  return u;
}

const Positions& MembraneElasticity::positions() const { return x_; }

void MembraneElasticity::addScaledExplicitForce(btScalar scale, TVStack& force) {
  evaluate(f_, false);
  const btSoftBody& b = body();
  for (int i = 0; i < b.m_nodes.size(); ++i) force[b.m_nodes[i].index] += scale * bt(f_[i]);
}

void MembraneDashpots::apply_jacobian(const Positions& w, Positions& out) const {
  out.assign(w.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    const auto [i, j] = edges_[k];
    const Eigen::Vector3d f = (gamma_ * (w[j] - w[i]).dot(e_[k])) * e_[k];
    out[i] += f;
    out[j] -= f;
  }
}

void MembraneDashpots::addScaledExplicitForce(btScalar scale, TVStack& force) {
  const btSoftBody& b = body();
  const int n = b.m_nodes.size();
  const double dt = scale;
  e_.resize(edges_.size());
  for (std::size_t k = 0; k < edges_.size(); ++k)
    e_[k] = eig(b.m_nodes[edges_[k][1]].m_x - b.m_nodes[edges_[k][0]].m_x).normalized();
  v_.resize(n);
  mass_.resize(n);
  for (int i = 0; i < n; ++i) {
    v_[i] = eig(b.m_nodes[i].m_v);
    mass_[i] = b.m_nodes[i].m_im > 0 ? 1.0 / b.m_nodes[i].m_im : 0.0;
  }
  auto dot = [](const Positions& a, const Positions& c) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i].dot(c[i]);
    return s;
  };
  // Right side: the impulse of the explicit forces already gathered for this step (elasticity and
  // load, added to the world before this force) plus dt J v^n; the solution M dv replaces it.
  apply_jacobian(v_, b_);
  for (int i = 0; i < n; ++i) b_[i] = dt * b_[i] + eig(force[b.m_nodes[i].index]);
  x_.assign(n, Eigen::Vector3d::Zero());
  r_ = b_;
  z_.resize(n);
  for (int i = 0; i < n; ++i) z_[i] = mass_[i] > 0 ? Eigen::Vector3d(r_[i] / mass_[i]) : Eigen::Vector3d::Zero();
  p_ = z_;
  double rz = dot(r_, z_);
  // 1e-10 of the right side, or round-off of impulses (pg um/us) at rest, whichever is larger.
  const double stop = std::max(1e-20 * dot(b_, b_), 1e-28 * n);
  for (int iteration = 0; dot(r_, r_) > stop && iteration < 1000; ++iteration) {
    apply_jacobian(p_, ap_);
    for (int i = 0; i < n; ++i) ap_[i] = mass_[i] * p_[i] - dt * ap_[i];
    const double alpha = rz / dot(p_, ap_);
    for (int i = 0; i < n; ++i) {
      x_[i] += alpha * p_[i];
      r_[i] -= alpha * ap_[i];
      z_[i] = mass_[i] > 0 ? Eigen::Vector3d(r_[i] / mass_[i]) : Eigen::Vector3d::Zero();
    }
    const double rz_new = dot(r_, z_);
    for (int i = 0; i < n; ++i) p_[i] = z_[i] + (rz_new / rz) * p_[i];
    rz = rz_new;
  }
  for (int i = 0; i < n; ++i) force[b.m_nodes[i].index] = bt(mass_[i] * x_[i]);
}

void RelaxationDrag::addScaledDampingForce(btScalar scale, TVStack& force) {
  const btSoftBody& b = body();
  for (int i = 0; i < b.m_nodes.size(); ++i) {
    const auto& n = b.m_nodes[i];
    if (n.m_im > 0) force[n.index] -= (scale * rate_ / n.m_im) * n.m_v;
  }
}

void RelaxationDrag::addScaledDampingForceDifferential(btScalar scale, const TVStack& dv, TVStack& df) {
  const btSoftBody& b = body();
  for (int i = 0; i < b.m_nodes.size(); ++i) {
    const auto& n = b.m_nodes[i];
    if (n.m_im > 0) df[n.index] -= (scale * rate_ / n.m_im) * dv[n.index];
  }
}

void RelaxationDrag::buildDampingForceDifferentialDiagonal(btScalar scale, TVStack& diag) {
  const btSoftBody& b = body();
  for (int i = 0; i < b.m_nodes.size(); ++i) {
    const auto& n = b.m_nodes[i];
    if (n.m_im > 0) diag[n.index] -= btVector3(1, 1, 1) * (scale * rate_ / n.m_im);
  }
}

void NodeLoad::addScaledExplicitForce(btScalar scale, TVStack& force) {
  const btSoftBody& b = body();
  for (int i = 0; i < b.m_nodes.size(); ++i) force[b.m_nodes[i].index] += scale * bt(load_[i]);
}

}  // namespace hemosph::bodies

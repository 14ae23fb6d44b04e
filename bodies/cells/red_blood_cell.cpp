// SPDX-License-Identifier: MIT
#include "bodies/cells/red_blood_cell.hpp"

#include <algorithm>

#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <btBulletDynamicsCommon.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

#include "bodies/cells/area_conservation.hpp"
#include "bodies/cells/bullet_membrane_forces.hpp"
#include "bodies/cells/dihedral_bending.hpp"
#include "bodies/cells/membrane_units.hpp"
#include "bodies/cells/volume_conservation.hpp"
#include "bodies/cells/wlc_pow_spring.hpp"

namespace hemosph::bodies {

namespace {

// Bullet's deformable solver with its Krylov tolerances reachable: the damping velocity solve
// (here only the diagonal relaxation drag, solved in one iteration) stops at an absolute residual
// of 1e-8 um/us by default; a cell's velocities can be that small.
class CellSolver final : public btDeformableBodySolver {
 public:
  void set_tolerance(double t) {
    m_cg.setTolerance(t);
    m_cr.setTolerance(t);
  }
};

}  // namespace

struct RedBloodCell::BulletParts {
  btSoftBodyRigidBodyCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  CellSolver deformable_solver;
  btDeformableMultiBodyConstraintSolver constraint_solver;
};

RedBloodCell::RedBloodCell(const MembraneMesh& rest, const MembraneModel& model, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& centre)
    : rest_(rest), parts_(std::make_unique<BulletParts>()) {
  namespace u = cell_units;
  if (rest_.edges.empty()) rest_.build_topology();
  mu_ = model.shear_modulus * u::stiffness;
  ka_ = model.area_modulus_global * u::stiffness;
  kd_ = model.area_modulus_local * u::stiffness;
  kv_ = model.volume_modulus * u::pressure;
  kb_ = 2.0 * model.bending_modulus * u::energy / std::sqrt(3.0);
  parts_->deformable_solver.set_tolerance(1e-16);
  parts_->constraint_solver.setDeformableSolver(&parts_->deformable_solver);
  world_ = std::make_unique<btDeformableMultiBodyDynamicsWorld>(&parts_->dispatcher, &parts_->broadphase,
                                                                &parts_->constraint_solver, &parts_->configuration,
                                                                &parts_->deformable_solver);
  world_->setGravity(btVector3(0, 0, 0));
  world_->getWorldInfo().m_gravity.setZero();
  world_->getWorldInfo().m_sparsesdf.Initialize();

  const int n = static_cast<int>(rest_.vertices.size());
  // Node masses: the cell's mass shared by area (a third of each adjacent triangle).
  std::vector<double> area_share(n, 0.0);
  for (const auto& t : rest_.triangles) {
    const double a =
        0.5 * (rest_.vertices[t[1]] - rest_.vertices[t[0]]).cross(rest_.vertices[t[2]] - rest_.vertices[t[0]]).norm();
    for (int k : t) area_share[k] += a / 3.0;
  }
  const double total_area = rest_.area();
  std::vector<btVector3> x(n);
  std::vector<btScalar> m(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = rotation * rest_.vertices[i] + centre;
    x[i] = btVector3(p.x(), p.y(), p.z());
    m[i] = model.mass * u::mass * area_share[i] / total_area;
  }
  body_ = new btSoftBody(&world_->getWorldInfo(), n, x.data(), m.data());
  // No Bullet faces or links: the membrane terms carry their own topology, contact is ours
  // (cell_contact.hpp), and Bullet would otherwise refit face trees and normals every step for
  // nothing (about a third of a cell's step, bench/cells.cpp).
  body_->m_cfg.collisions = 0;  // cell contact is a repulsion between cells (cell_contact.hpp)
  body_->m_cfg.drag = 0;        // no absolute-velocity damping (it would slow a convected cell)
  body_->m_cfg.kDP = 0;
  body_->setActivationState(DISABLE_DEACTIVATION);  // else a slow cell sleeps and ignores forces
  body_->getCollisionShape()->setMargin(0.01);
  for (int i = 0; i < n; ++i) body_->m_nodes[i].index = i;
  world_->addSoftBody(body_);

  // The membrane's terms, built on the resting mesh at its placement (rigid motion changes nothing).
  MembraneMesh placed = rest_;
  for (int i = 0; i < n; ++i) placed.vertices[i] = rotation * rest_.vertices[i] + centre;
  elasticity_ = std::make_unique<MembraneElasticity>();
  auto springs = std::make_unique<WlcPowSpring>(placed, mu_, 1.0 / model.max_extension, model.power_exponent);
  auto area = std::make_unique<AreaConservation>(placed, ka_, kd_);
  auto volume = std::make_unique<VolumeConservation>(placed, kv_);
  springs_ = springs.get();
  area_ = area.get();
  volume_ = volume.get();
  elasticity_->add_term(std::move(springs));
  elasticity_->add_term(std::make_unique<DihedralBending>(placed, model.bending_modulus * u::energy));
  elasticity_->add_term(std::move(area));
  elasticity_->add_term(std::move(volume));
  world_->addForce(body_, elasticity_.get());
  load_ = std::make_unique<NodeLoad>(n);
  world_->addForce(body_, load_.get());
  drag_ = std::make_unique<RelaxationDrag>(0.0);
  set_membrane_viscosity(model.membrane_viscosity);
}

RedBloodCell::~RedBloodCell() {
  if (world_ && body_) {
    world_->removeSoftBodyForce(body_);
    world_->removeSoftBody(body_);
    delete body_;
  }
}

void RedBloodCell::step(double dt, int substeps) {
  if (!(dt > 0.0) || substeps < 1) throw std::invalid_argument("RedBloodCell::step: dt > 0 and substeps >= 1");
  world_->stepSimulation(dt, substeps, dt / substeps);
}

std::size_t RedBloodCell::nodes() const { return rest_.vertices.size(); }

namespace {

Positions gather(const btSoftBody& b, btVector3 btSoftBody::Node::*field) {
  Positions p(static_cast<std::size_t>(b.m_nodes.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const btVector3& x = b.m_nodes[static_cast<int>(i)].*field;
    p[i] = Eigen::Vector3d(x.x(), x.y(), x.z());
  }
  return p;
}

}  // namespace

Positions RedBloodCell::positions() const { return gather(*body_, &btSoftBody::Node::m_x); }

Positions RedBloodCell::velocities() const { return gather(*body_, &btSoftBody::Node::m_v); }

void RedBloodCell::set_velocities(const Positions& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto& node = body_->m_nodes[static_cast<int>(i)];
    node.m_v = btVector3(v[i].x(), v[i].y(), v[i].z());
    node.m_vn = node.m_v;
  }
}

void RedBloodCell::set_positions(const Positions& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    auto& node = body_->m_nodes[static_cast<int>(i)];
    node.m_x = btVector3(x[i].x(), x[i].y(), x[i].z());
    node.m_q = node.m_x;
  }
}

double RedBloodCell::node_mass(std::size_t i) const { return 1.0 / body_->m_nodes[static_cast<int>(i)].m_im; }

Positions& RedBloodCell::load() { return load_->load(); }

void RedBloodCell::set_relaxation_drag(double rate) {
  drag_->set_rate(rate);
  if (rate > 0.0 && !drag_added_) {
    world_->addForce(body_, drag_.get());
    drag_added_ = true;
  }
}

void RedBloodCell::set_membrane_viscosity(double eta) {
  const double gamma = 4.0 * eta * cell_units::surface_viscosity / std::sqrt(3.0);
  if (dashpots_) {
    dashpots_->set_gamma(gamma);
  } else if (gamma > 0.0) {
    dashpots_ = std::make_unique<MembraneDashpots>(rest_.edges, gamma);
    world_->addForce(body_, dashpots_.get());
  }
}

double RedBloodCell::dashpot_coefficient() const { return dashpots_ ? dashpots_->gamma() : 0.0; }

void RedBloodCell::scale_mass(double factor) {
  if (!(factor > 0.0)) throw std::invalid_argument("RedBloodCell::scale_mass: factor must be > 0");
  for (int i = 0; i < body_->m_nodes.size(); ++i) body_->m_nodes[i].m_im /= factor;
}

Positions RedBloodCell::membrane_forces(double* energy) const {
  Positions f;
  const double u = elasticity_->evaluate(f);
  if (energy) *energy = u;
  return f;
}

std::vector<double> RedBloodCell::local_stiffness(const Positions& x) const {
  const std::size_t n = x.size();
  std::vector<double> k(n, 0.0);
  // Springs: tangent stiffness dT/dl plus the geometric part |T|/l, on both ends (Gershgorin).
  const auto& edges = springs_->edges();
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [i, j] = edges[e];
    const double l = (x[j] - x[i]).norm();
    const double dl = 1e-6 * l;
    const double kt = std::abs(springs_->tension(e, l + dl) - springs_->tension(e, l - dl)) / (2.0 * dl) +
                      std::abs(springs_->tension(e, l)) / l;
    k[i] += 2.0 * kt;
    k[j] += 2.0 * kt;
  }
  // Local area and bending: per corner, kd |dA_j/dx|^2 / A_j0 ~ kd l^2 / (4 A_j) and kb (2 / h)^2.
  for (const auto& t : rest_.triangles) {
    const double a = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    for (int c = 0; c < 3; ++c) {
      const double l2 = (x[t[(c + 1) % 3]] - x[t[(c + 2) % 3]]).squaredNorm();
      const double h2 = 4.0 * a * a / l2;  // squared height over the opposite edge
      k[t[c]] += 2.0 * kd_ * l2 / (4.0 * a) + 3.0 * 4.0 * kb_ / h2;
    }
  }
  return k;
}

double RedBloodCell::max_local_stiffness() const {
  const std::vector<double> k = local_stiffness(positions());
  return *std::max_element(k.begin(), k.end());
}

double RedBloodCell::stable_time_step() const {
  const Positions x = positions();
  const std::size_t n = x.size();
  const std::vector<double> k = local_stiffness(x);
  double omega2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) omega2 = std::max(omega2, k[i] / node_mass(i));
  // Global area and volume: rank-one terms, eigenvalue (k / X0) sum_i |dX/dx_i|^2 / m_i.
  Positions ga(n, Eigen::Vector3d::Zero()), gv(n, Eigen::Vector3d::Zero());
  for (const auto& t : rest_.triangles) {
    const Eigen::Vector3d nrm = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
    for (int c = 0; c < 3; ++c) {
      ga[t[c]] += 0.5 * nrm.normalized().cross(x[t[(c + 2) % 3]] - x[t[(c + 1) % 3]]);
      gv[t[c]] += nrm / 6.0;
    }
  }
  double sa = 0.0, sv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sa += ga[i].squaredNorm() / node_mass(i);
    sv += gv[i].squaredNorm() / node_mass(i);
  }
  omega2 += ka_ / area_->rest_area() * sa + kv_ / volume_->rest_volume() * sv;
  return 0.5 * 2.0 / std::sqrt(omega2);
}

CellMeasures RedBloodCell::measure(const Eigen::Vector3d& axis, const Eigen::Vector3d& normal) const {
  const Positions x = positions();
  CellMeasures m;
  m.centroid = Eigen::Vector3d::Zero();
  for (const auto& p : x) m.centroid += p;
  m.centroid /= static_cast<double>(x.size());
  // Extent of the node cloud along a unit direction.
  auto extent = [&](const Eigen::Vector3d& d) {
    double lo = 1e300, hi = -1e300;
    for (const auto& p : x) {
      const double s = (p - m.centroid).dot(d);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    return hi - lo;
  };
  const Eigen::Vector3d a = axis.normalized();
  m.axial = extent(a);
  m.transverse = extent(normal.cross(a).normalized());
  // Deformation index from the two longest principal axes of the node cloud: L along the first,
  // B along the second (extents), DI = (L - B) / (L + B); 0 for the resting disc.
  Eigen::Matrix3d gyration = Eigen::Matrix3d::Zero();
  for (const auto& p : x) gyration += (p - m.centroid) * (p - m.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(gyration);
  const double L = extent(eig.eigenvectors().col(2)), B = extent(eig.eigenvectors().col(1));
  m.deformation_index = (L - B) / (L + B);
  m.area_ratio = area_->area(x) / area_->rest_area();
  m.volume_ratio = volume_->volume(x) / volume_->rest_volume();
  m.max_strain = springs_->max_strain(x);
  return m;
}

}  // namespace hemosph::bodies

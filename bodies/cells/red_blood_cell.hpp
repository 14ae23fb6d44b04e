// SPDX-License-Identifier: MIT
// A red blood cell: a closed membrane mesh as a Bullet soft body, in its own
// btDeformableMultiBodyDynamicsWorld (explicit mode; one world per cell, so cells advance in
// parallel), with the membrane forces of bullet_membrane_forces.hpp. Parameters enter in SI
// (MembraneModel) and are converted once to the module's um-us-pg units (membrane_units.hpp);
// positions, velocities, loads and times of this class are in those units.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/membrane_term.hpp"

class btSoftBody;
class btDeformableMultiBodyDynamicsWorld;

namespace hemosph::bodies {

class WlcPowSpring;
class AreaConservation;
class VolumeConservation;
class MembraneElasticity;
class MembraneDashpots;
class RelaxationDrag;
class NodeLoad;

// Physical parameters, SI. Defaults: a healthy human cell (docs/cells.md gives the sources).
struct MembraneModel {
  double shear_modulus = 6.3e-6;        // mu0, N/m (5-10 uN/m measured; Fedosov et al. 2010 use 6.3)
  double max_extension = 2.2;           // lmax / l0 of the WLC springs (Fedosov et al. 2010)
  double power_exponent = 2.0;          // m of the POW term
  double bending_modulus = 2.0e-19;     // kappa, J
  double area_modulus_global = 5.0e-3;  // ka, N/m
  double area_modulus_local = 1.0e-4;   // kd, N/m
  double volume_modulus = 5.0e3;        // kv, Pa
  double membrane_viscosity = 0.0;      // eta_m, N s/m (surface viscosity); 0 = off
  double mass = 1.0e-13;                // kg, the cell with the cytoplasm it carries
};

struct CellMeasures {
  Eigen::Vector3d centroid;        // um
  double axial = 0.0;              // extent along the measuring axis, um
  double transverse = 0.0;         // largest extent across it, um
  double deformation_index = 0.0;  // (L - B) / (L + B) from the inertia ellipsoid's long/short in-plane axes
  double area_ratio = 1.0, volume_ratio = 1.0;  // to the resting cell
  double max_strain = 0.0;                      // max edge l / l0 - 1
};

class RedBloodCell {
 public:
  // `rest` is the resting mesh (um), placed by rotation then translation (um).
  RedBloodCell(const MembraneMesh& rest, const MembraneModel& model,
               const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(),
               const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
  ~RedBloodCell();
  RedBloodCell(const RedBloodCell&) = delete;
  RedBloodCell& operator=(const RedBloodCell&) = delete;

  // Advances by dt (us) in `substeps` equal Bullet steps.
  void step(double dt, int substeps = 1);
  std::size_t nodes() const;
  Positions positions() const;   // um
  Positions velocities() const;  // um/us
  void set_velocities(const Positions& v);
  // Moves every node to x (um), e.g. from a checkpoint; velocities are left as they are.
  void set_positions(const Positions& x);
  double node_mass(std::size_t i) const;  // pg
  Positions& load();                      // external force per node, nN (persists until changed)
  // Dynamic relaxation for quasi-static problems: drag rate c (1/us), 0 = off.
  void set_relaxation_drag(double rate);
  // Membrane viscosity eta_m (N s/m, SI), edge dashpots gamma = 4 eta_m / sqrt(3); 0 = off.
  void set_membrane_viscosity(double eta);
  double dashpot_coefficient() const;  // gamma, nN us/um (0 when off)
  // Multiplies every node mass by `factor` (quasi-static mass scaling: the explicit limit grows as
  // sqrt(factor); valid while the inertial time m / gamma stays far below the viscous times).
  void scale_mass(double factor);
  // A stable explicit step (us) for the current shape: 0.5 * 2 / omega_max, omega_max from a
  // Gershgorin bound of the springs' tangent stiffness and the area, volume and bending terms.
  double stable_time_step() const;
  // The largest Gershgorin bound of a node's stiffness (nN/um = mN/m) from the springs, the local
  // area and the bending terms (the global area and volume terms are rank-one, left out): the
  // stiffness an inertia-free node holds against the fluid's drag (immersed boundary).
  double max_local_stiffness() const;
  double global_area_modulus() const { return ka_; }  // ka, nN/um (= mN/m)
  // Shape measures, diameters along `axis` and across it in the plane normal to `normal`.
  CellMeasures measure(const Eigen::Vector3d& axis = Eigen::Vector3d::UnitX(),
                       const Eigen::Vector3d& normal = Eigen::Vector3d::UnitZ()) const;
  const MembraneMesh& rest() const { return rest_; }
  // Sum of all conservative node forces (nN) and the membrane energy (nN um) at the current shape.
  Positions membrane_forces(double* energy = nullptr) const;

 private:
  std::vector<double> local_stiffness(const Positions& x) const;  // per node, nN/um

  MembraneMesh rest_;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world_;
  struct BulletParts;
  std::unique_ptr<BulletParts> parts_;
  btSoftBody* body_ = nullptr;
  WlcPowSpring* springs_ = nullptr;
  AreaConservation* area_ = nullptr;
  VolumeConservation* volume_ = nullptr;
  std::unique_ptr<MembraneElasticity> elasticity_;
  std::unique_ptr<MembraneDashpots> dashpots_;
  std::unique_ptr<RelaxationDrag> drag_;
  std::unique_ptr<NodeLoad> load_;
  bool drag_added_ = false;
  double kb_ = 0.0, ka_ = 0.0, kd_ = 0.0, kv_ = 0.0, mu_ = 0.0;
};

}  // namespace hemosph::bodies

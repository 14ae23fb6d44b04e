// SPDX-License-Identifier: MIT
// Contact between cells and with a vessel wall: a short-range repulsion between membrane nodes,
// U = k (rc - r)^2 / 2 for r < rc, between nodes of different cells, and against a cylindrical
// wall (distance from the wall surface, whose radius may vary along the axis: a stenosed vessel), in
// space that may be periodic along x (minimum image, for cells in a periodic vessel segment). Chosen over Bullet's
// collision detection because every cell lives in a world of its own (they advance in parallel), because a force (not
// Bullet's velocity-level contact projection) enters the coupling's force ledger and conserves momentum pair by pair,
// and because it is smooth, so it does not limit the explicit step more than the membrane does. The same kind of
// repulsion between cells is used by Fedosov et al. (2011, PNAS 108:11772) and Lanotte et al. (2016) with DPD and
// lattice-Boltzmann fluids. Nodes are binned with a spatial hash of cell size rc (O(N) per evaluation).
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "bodies/cells/membrane_term.hpp"

namespace hemosph::bodies {

struct CylinderWall {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit
  double radius = 0.0;                              // um
  // Radius at an axial coordinate (um -> um) where the wall is not straight; `radius` otherwise.
  std::function<double(double)> radius_at;
  double at(double s) const { return radius_at ? radius_at(s) : radius; }
};

class CellContact {
 public:
  // range rc (um), stiffness k (nN/um).
  CellContact(double range, double stiffness) : rc_(range), k_(stiffness) {}
  void set_wall(const CylinderWall& w) { wall_ = w; }
  bool has_wall() const { return wall_.has_value(); }
  // Space periodic along x with period `length` (um): pairs across the boundary are found by the
  // minimum image. The period must hold at least three contact ranges.
  void set_periodic_x(double length);
  double period_x() const { return period_x_; }
  double range() const { return rc_; }
  double stiffness() const { return k_; }
  // Adds contact forces (nN) to f for nodes x of many cells; cell_of[i] is node i's cell.
  // Returns the number of node pairs in contact.
  std::size_t add_forces(const Positions& x, const std::vector<int>& cell_of, Positions& f) const;
  // Smallest distance between nodes of different cells (um), or +inf with fewer than two cells
  // in range; uses the same hash with cell size `probe`.
  static double min_separation(const Positions& x, const std::vector<int>& cell_of, double probe);

 private:
  double rc_, k_;
  double period_x_ = 0.0;  // 0: not periodic
  std::optional<CylinderWall> wall_;
};

}  // namespace hemosph::bodies

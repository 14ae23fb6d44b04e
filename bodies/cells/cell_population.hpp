// SPDX-License-Identifier: MIT
// Many red blood cells: placement in a vessel lumen at a target haematocrit without overlap
// (random sequential addition with uniformly random orientations, seeded), and the population's
// step: contact forces (cell_contact.hpp) from all cells' nodes, then every cell's Bullet world
// advanced on its own, in parallel over OpenMP threads. Deterministic: each cell's step depends on
// its own state and the contact forces, which are summed in a fixed order.
// Modes (a vessel with an inlet and an outlet, app/cells/cell_inflow.hpp): an active cell steps by
// its dynamics; a parked one (a spare of the inflow's pool, outside the fluid) rests and takes no
// part in contact.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bodies/cells/cell_contact.hpp"
#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/red_blood_cell.hpp"

namespace hemosph::bodies {

struct CellPlacement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // um
  std::vector<Eigen::Vector3d> nodes;                // um: a deformed start; empty: the rest shape moved
};

// A lumen along x from x0 to x0 + length (um): a cylinder of radius R, or of the radius profile
// radius_at(x) where given (a stenosis).
struct Lumen {
  double x0 = 0.0, length = 0.0, radius = 0.0;
  std::function<double(double)> radius_at;
  double at(double x) const { return radius_at ? radius_at(x) : radius; }
  double volume() const;  // pi integral of R(x)^2 (midpoint rule, 1000 slices, where R varies)
};

struct PlacementResult {
  std::vector<CellPlacement> cells;
  int wanted = 0;            // cells for the target haematocrit
  double haematocrit = 0.0;  // achieved: cells * cell volume / lumen volume
  std::string error;         // non-empty when fewer than `wanted` could be placed
};

// Places round(Ht V_lumen / V_cell) cells, every node at least `gap` (um) from other cells' nodes
// and from the wall. Gives up after `attempts` tries per cell.
PlacementResult place_cells(const MembraneMesh& rest, const Lumen& lumen, double haematocrit, unsigned seed, double gap,
                            int attempts = 2000);

enum class CellMode { active, parked };

class CellPopulation {
 public:
  CellPopulation(const MembraneMesh& rest, const MembraneModel& model, const std::vector<CellPlacement>& placements,
                 const CellContact& contact);
  // One step of every cell (contact forces evaluated at the start), `substeps` Bullet sub-steps;
  // with `stepped` set, only the cells it marks (across ranks: this rank's share; the others keep
  // their state, which their own rank steps).
  void step(double dt, int substeps = 1);
  void step_only(std::vector<char> stepped) { stepped_ = std::move(stepped); }
  // The contact forces (nN) on every node at the current shapes, cell after cell (as positions()).
  const Positions& contact_forces();
  std::size_t size() const { return cells_.size(); }
  RedBloodCell& cell(std::size_t i) { return *cells_[i]; }
  const RedBloodCell& cell(std::size_t i) const { return *cells_[i]; }
  CellMode mode(std::size_t i) const { return mode_[i]; }
  // Sets cell i's mode (a parked cell's velocities are zeroed).
  void set_mode(std::size_t i, CellMode m);
  // External forces per node of cell i (nN; the fluid writes them), added to the contact forces.
  Positions& external_load(std::size_t i) { return external_[i]; }
  Positions positions() const;  // all nodes, cell after cell
  const std::vector<int>& cell_of_node() const { return cell_of_; }
  std::vector<std::array<int, 3>> triangles() const;  // of all cells, indexing positions()
  std::size_t contact_pairs() const { return contact_pairs_; }
  double stable_time_step() const;  // the smallest active cell's limit, and the contact spring's
  const CellContact& contact() const { return contact_; }
  // Wall-clock seconds spent so far in the stages of step(): gathering nodes and bounding boxes,
  // the contact search and forces, and the cells' Bullet steps.
  struct StageSeconds {
    double gather = 0.0, contact = 0.0, cells = 0.0;
  };
  const StageSeconds& stage_seconds() const { return stages_; }

 private:
  std::vector<std::unique_ptr<RedBloodCell>> cells_;
  std::vector<CellMode> mode_;
  std::vector<Positions> external_;
  std::vector<int> cell_of_;
  CellContact contact_;
  Positions x_, f_, candidates_, cf_;
  std::vector<std::size_t> offsets_;
  std::vector<Eigen::Vector3d> lo_, hi_;
  std::vector<char> near_;
  std::size_t contact_pairs_ = 0;
  StageSeconds stages_;
  std::vector<char> stepped_;  // empty: every cell
};

}  // namespace hemosph::bodies

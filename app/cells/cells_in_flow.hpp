// SPDX-License-Identifier: MIT
// The `cells` section of a fluid case: red blood cells (the `cell` membrane model) placed by hand
// (`cells.at`) or at a haematocrit in a vessel's lumen (random sequential addition, seeded), their
// contact with each other and with the vessel wall, and which fluid lattice points they displace
// (those inside a membrane or closer to a vertex than half a spacing). 3D only.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/geometry.hpp"
#include "bodies/cells/cell_population.hpp"

namespace hemosph::app {

struct CellsInFlow {
  std::unique_ptr<bodies::CellPopulation> population;
  double time_step_safety = 1.0;
  std::vector<std::string> notes;
  // True where a fluid lattice point (m) would lie inside a cell or on its membrane.
  bool displaces(const Eigen::Vector3d& x) const;

  std::vector<bodies::Positions> vertices;      // um, per cell, at placement
  std::vector<Eigen::Vector3d> lo, hi;           // bounding boxes (um) grown by the clearance
  double clearance = 0.0;                        // um
  double period_x = 0.0;                         // um; 0: not periodic
};

// Reads `cell` (membrane) and `cells` (placement, contact); masses scaled by `inertia_scale`.
CellsInFlow read_cells(const CaseReader& r, const Geometry<3>& geo, double dp, double inertia_scale);

}  // namespace hemosph::app

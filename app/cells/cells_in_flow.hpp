// SPDX-License-Identifier: MIT
// The `cells` section of a fluid case: red blood cells (the `cell` membrane model) placed by hand
// (`cells.at`) or at a haematocrit in a vessel's lumen (random sequential addition, seeded), their
// contact with each other and with the vessel wall, and which fluid lattice points they displace
// (those closer to a vertex than 0.75 spacings, and those inside a membrane unless the interior is
// filled with cytoplasm: `cell.interior`; with a membrane barrier, `cells.barrier_range`, those
// inside, those within barrier_range - dp/2 of a triangle and those within dp/2 of a vertex; none under the
// immersed-boundary coupling, whose fluid fills the cells). 3D only.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/cells/cell_inflow.hpp"
#include "app/geometry.hpp"
#include "bodies/cells/cell_population.hpp"
#include "fluid/particles.hpp"

namespace hemosph::app {

struct CellsInFlow {
  std::unique_ptr<bodies::CellPopulation> population;
  double time_step_safety = 1.0;
  std::vector<std::string> notes;
  // True where a fluid lattice point (m) is taken out: on a membrane, or inside an empty cell.
  bool displaces(const Eigen::Vector3d& x) const;
  // The cell whose membrane encloses x (m), or -1.
  int inside(const Eigen::Vector3d& x) const;
  // Cytoplasm: the fluid particles inside a membrane take cell c's compartment (c + 1) and the
  // cytoplasm's viscosity. Returns how many.
  std::size_t tag_cytoplasm(fluid::ParticleSet<3>& p) const;

  bool cytoplasm = false;            // cell.interior: cytoplasm
  bool immersed = false;             // cells.coupling: immersed_boundary (the fluid fills the cells)
  double cytoplasm_viscosity = 0.0;  // Pa s

  std::vector<bodies::Positions> vertices;  // um, per cell, at placement
  std::vector<Eigen::Vector3d> lo, hi;      // bounding boxes (um) grown by the clearances
  double vertex_clearance = 0.0;            // um: 0.75 dp, or dp/2 with a barrier
  // cells.barrier_range (um; 0: none) and cells.barrier_strength. With a barrier the lattice is
  // also cleared within barrier_range - dp/2 of the membranes' triangles (surface_clearance).
  double barrier_range = 0.0;
  double barrier_strength = 1.0;
  double surface_clearance = 0.0;          // um; 0 without a barrier
  double period_x = 0.0;                   // um; 0: not periodic
  std::shared_ptr<CellInflowPlan> inflow;  // cells.inflow: cells through the inlet (the pool starts parked)
};

// Reads `cell` (membrane) and `cells` (placement, contact); masses scaled by `inertia_scale`.
CellsInFlow read_cells(const CaseReader& r, const Geometry<3>& geo, double dp, double inertia_scale);

}  // namespace hemosph::app

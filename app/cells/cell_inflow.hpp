// SPDX-License-Identifier: MIT
// Red blood cells through an inlet (`cells.inflow`, a vessel with open_boundaries): cells enter at
// a discharge haematocrit H_D and leave through the outlet, so the cell count in the vessel is the
// flow's, not the placement's. A pool of cells (Bullet soft bodies with their markers) serves them;
// a pool cell is in the vessel, leaving it, or parked outside the fluid as a spare.
//
// Inflow: a reservoir of cells packed at H_D (bodies/cells/growth_packing.hpp: random positions and
// orientations, seeded, no overlap) in a periodic tube of the inlet's radius, of length L_r, is
// conveyed into the vessel at the inlet's mean speed U(t): after a conveyor travel s(t) = int U dt,
// reservoir cell j of pass n (the column repeated upstream, each pass turned about the axis by a
// seeded random angle) has reached the inlet when s >= n L_r + (L_r - x_j), x_j its trailing node
// in the column. A cell volume flux H_D U A through an inlet of area A carrying the volume flux U A:
// the discharge haematocrit is H_D by construction (Pries, Secomb & Gaehtgens 1990 for the
// definition; the cell-resolved inlets of HemoCell, Zavodszky et al. 2017, feed a vessel from a
// pre-packed periodic domain in the same spirit). The cell is placed whole inside the vessel, its
// trailing node one spacing past the inlet plane, in the conveyed shape and orientation; the fluid
// particles it takes (inside the membrane, and within 0.75 spacings of a node, as at placement:
// cells_in_flow.hpp) are removed and their mass booked, its nodes take the fluid velocity
// interpolated at them and its markers the fluid's density there. A cell that would come within
// cells.gap of another waits (the queue keeps its order) and the time waited is reported.
//
// Outflow: a cell whose leading node reaches the outlet plane leaves there: it is parked, and its
// place (inside the membrane and within the clearance of its nodes) is refilled with fluid on a
// lattice of one spacing, clear of the other particles, at the fluid's velocity and density there.
// (The buffer particles past the plane do not act on markers, so a cell half through it would feel
// the fluid on one side only; carried out kinematically, a leaving cell opened voids or blocked the
// outflow: docs/open_boundaries.md.)
//
// Measured at every probe (cell_inflow.csv): cells in the vessel, entered, left, waiting, and the
// discharge haematocrit delivered at the inlet and measured at the outlet (cell volume over the
// fluid volume that crossed the plane, between the first and the last cell), both cumulative. Checkpointed: the
// conveyor, the queue and the counters.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "bodies/cells/cell_population.hpp"

namespace hemosph::app {

struct CellInflowPlan {
  double discharge_haematocrit = 0.0;
  unsigned seed = 1;
  // The reservoir column (um): cells with their nodes, x in [0, length) by centroid, periodic.
  double reservoir_length = 0.0, reservoir_radius = 0.0, reservoir_haematocrit = 0.0;
  std::vector<bodies::Positions> reservoir;
  std::vector<double> trailing;  // each reservoir cell's smallest node x (um)
  std::size_t pool = 0;
  Eigen::Vector3d park_centre = Eigen::Vector3d::Zero();  // um, past the outlet buffer
  double gap = 0.0;                                       // um
  double cell_volume = 0.0;                               // um^3 (rest)
};

template <int D>
class Observer;

template <int D>
struct Scene;

// The observer that runs the inflow and the outflow after every step (registry.cpp).
std::unique_ptr<Observer<3>> make_cell_inflow(Scene<3>& s, const std::string& dir, std::optional<double> resume);

}  // namespace hemosph::app

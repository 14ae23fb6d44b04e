// SPDX-License-Identifier: MIT
// Optical-tweezers stretching of a red blood cell (Mills et al. 2004, Mol. Cell. Biomech. 1:169):
// two silica beads bound at opposite ends of the cell's rim pull with equal and opposite forces F.
// As in the simulations of Fedosov et al. (2010, Biophys. J. 98:2215), F is spread equally over
// the membrane nodes inside a contact patch at each end: here the nodes within contact_diameter / 2
// of the rim's outermost point along the stretch axis (x). The equilibrium under each F is found
// by dynamic relaxation (RedBloodCell::set_relaxation_drag): it is the static equilibrium of the
// membrane model, independent of the drag, the node masses and the time step.
#pragma once
#include <functional>
#include <vector>

#include "bodies/cells/red_blood_cell.hpp"

namespace hemosph::bodies {

struct TweezersSettings {
  double contact_diameter = 2.0;  // um
  double drag_rate = 0.0;         // 1/us; 0 = chosen from the cell (critical damping estimate)
  double time_step = 0.0;         // us; 0 = RedBloodCell::stable_time_step at rest
  double tolerance = 1e-4;        // um: equilibrium when diameters change less than this per window
  double window = 50.0;           // us of relaxation between convergence checks
  double max_time = 20000.0;      // us of relaxation per force level before giving up
};

struct StretchPoint {
  double force = 0.0;  // nN, on each bead
  CellMeasures shape;
  double relaxation_time = 0.0;  // us of dynamic relaxation used
  bool converged = false;
};

class OpticalTweezers {
 public:
  OpticalTweezers(RedBloodCell& cell, const TweezersSettings& s);
  // Equilibrium at force F (nN per bead), starting from the cell's current state.
  StretchPoint equilibrate(double force);
  std::size_t patch_nodes() const { return left_.size(); }
  double time_step() const { return dt_; }
  double drag_rate() const { return drag_; }

 private:
  RedBloodCell& cell_;
  TweezersSettings s_;
  std::vector<int> left_, right_;
  double dt_ = 0.0, drag_ = 0.0;
};

}  // namespace hemosph::bodies

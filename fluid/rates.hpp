// SPDX-License-Identifier: MIT
// The rates of one evaluation (step 3 of DESIGN.md section 3): density rate, acceleration and
// position rate of every particle of the run, from its neighbours: the pair terms over the
// neighbour lists, the passes before them (summation density, SPS stress, Adami walls) over the
// cell list. Each particle gathers its own sums (no scatter), so the result does not depend on
// the thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "fluid/model.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid {

struct RatesStats {
  double max_fluid_acceleration = 0.0;  // |dv/dt| incl. body force, fluid only (Eq. 4-3)
  double max_mu = 0.0;                  // max |h v_ij . r_ij / (r^2 + eta^2)| (Eq. 4-2)
  double max_sound_speed = 0.0;
  double max_kinematic_viscosity = 0.0;
  double max_fluid_speed = 0.0;  // |v|, fluid only (the advection limit of incompressible SPH)
  std::uint64_t pairs = 0;       // interacting pairs (r < support), counted once per ordered pair
};

// Per-particle values the pair loop reads instead of dividing per pair; reused between calls.
struct RatesWorkspace {
  std::vector<double> inv_density;             // 1 / rho
  std::vector<double> pressure_over_density2;  // p / rho^2
  std::vector<double> fluid_flag;              // 1 for a fluid particle, 0 for a boundary one (vector loop only)
  std::vector<double> next_slab;               // the shares from the slab below (fluid/pairs_once_loop.hpp)
  std::size_t bytes() const {
    return (inv_density.capacity() + pressure_over_density2.capacity() + fluid_flag.capacity() + next_slab.capacity()) *
           sizeof(double);
  }
};

// Requires: pressure of all particles (incl. images) up to date, images built, cells built over
// [0, n_total) and their positions current, lists built with a skin no particle has moved half of. With
// DensityModel::summation the density (and pressure) is computed here first. lagged_viscosity: the laminar and SPS
// terms use velocity0 (the previous step's velocity) instead of the current one; the Verlet integrator needs it (see
// integrators/verlet.hpp). laminar = false leaves the laminar (Morris) term out, for the implicit viscosity's first
// stage.
template <int D>
RatesStats compute_rates(ParticleSet<D>& p, const CellList<D>& cells, const VerletList<D>& list, const Model<D>& model,
                         double time, RatesWorkspace& workspace, bool lagged_viscosity = false, bool laminar = true);

}  // namespace hemosph::fluid

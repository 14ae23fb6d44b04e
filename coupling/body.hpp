// SPDX-License-Identifier: MIT
// What every body in the coupling layer does (DESIGN.md section 3, steps 1 and 5): it owns a set of
// markers, boundary particles of the fluid, and
//  - publishes their kinematics: the velocity of the surface the no-slip condition takes, the
//    markers' own motion (position_rate, which continuity and the integrator take) and, for a body
//    whose markers follow its own dynamics (rigid, soft), their positions and wall normals;
//  - receives the force the fluid exerted on each marker in the last evaluation, in marker order;
//  - advances over the fluid step.
// A fixed or sliding wall, a prescribed-motion wall, a porous matrix (a fixed wall of grains), a
// Bullet rigid body and a Bullet soft cell all implement it; the layer (coupling_layer.hpp) maps
// marker k of body b to a particle slot by the particle's id, which sorting does not change.
#pragma once
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "coupling/rank_coupling.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/particles.hpp"
#include "fluid/vec.hpp"

namespace hemosph::coupling {

template <int D>
struct MarkerKinematics {
  fluid::Vec<D> position;       // written only where the body rewrites positions
  fluid::Vec<D> normal;         // unit, into the fluid; written with the position
  fluid::Vec<D> velocity;       // of the surface (no-slip)
  fluid::Vec<D> position_rate;  // of the marker itself
};

// The initial marker of a body: where the layer puts its particle.
template <int D>
struct MarkerSeed {
  fluid::Vec<D> position;
  fluid::Vec<D> normal;
  double depth;  // behind the surface
};

template <int D>
class Body {
 public:
  explicit Body(std::string name) : name_(std::move(name)) {}
  virtual ~Body() = default;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  const std::string& name() const { return name_; }
  virtual const char* kind() const = 0;  // "wall", "rigid", "cell": for probes and messages
  // True where the markers' positions and normals come from the body on every publish (otherwise
  // the integrator moves them by their position_rate).
  virtual bool rewrites_positions() const { return false; }
  // False for a body whose markers never move (their position_rate is zero throughout): the
  // particles then need not hold a position_rate (fluid::ParticleSet::hold_position_rate).
  virtual bool moves() const { return true; }
  // True where the body moves in response to the forces (its momentum enters the ledger).
  virtual bool dynamic() const { return false; }
  virtual void kinematics(std::size_t marker, MarkerKinematics<D>& out) const = 0;
  // The fluid's force on each marker (N; 2D: N/m), and the body's step over dt from time t.
  virtual void advance(double /*t*/, double /*dt*/) {}
  // The largest fluid step (s) at which the explicit, partitioned coupling with this body stays
  // stable; infinite where the fluid's own limits suffice.
  virtual double max_step() const { return std::numeric_limits<double>::infinity(); }

  // A body immersed in the fluid (the immersed-boundary form, immersed_boundary_peskin_2002.hpp)
  // has no markers: its forces enter the fluid's rates at every evaluation (spread, which adds to
  // the particles' acceleration), and after the fluid's step it moves with the fluid (follow) instead of advancing by
  // its own dynamics.
  virtual bool immersed() const { return false; }
  // Whether spread() is called at every evaluation: the immersed bodies, and bodies with markers
  // that also push the fluid directly (a membrane barrier, membrane_barrier.hpp).
  virtual bool spreads() const { return immersed(); }
  virtual void spread(fluid::ParticleSet<D>& /*p*/, const fluid::CellList<D>& /*cells*/) {}
  virtual void follow(const fluid::ParticleSet<D>& /*p*/, double /*dt*/) {}
  // The total force an immersed body put on the fluid in its last spread, summed over the particles
  // (the ledger's fluid side for it).
  virtual fluid::Vec<D> force_on_fluid() const { return fluid::Vec<D>::Zero(); }

  // Called by the layer after each gather: the per-marker forces and their sums (marker order).
  // An immersed body keeps the forces of its own spread (the fluid's reaction on its nodes).
  virtual void receive(std::vector<fluid::Vec<D>>&& marker_forces);
  const std::vector<fluid::Vec<D>>& marker_forces() const { return marker_forces_; }
  const fluid::Vec<D>& force() const { return force_; }  // sum of the fluid's forces on the markers
  // Torque of those forces about the body's reference point (z component in 2D); zero for walls.
  virtual double torque_z() const { return 0.0; }
  // Momentum of the body (kg m/s; 2D per metre) for the ledger; zero for static bodies.
  virtual fluid::Vec<D> momentum() const { return fluid::Vec<D>::Zero(); }
  // Body state for checkpoints (empty for bodies without state of their own).
  virtual std::vector<double> state() const { return {}; }
  virtual void restore(const std::vector<double>& /*state*/) {}
  // Across ranks every rank holds the whole body (issue 22). A body whose step splits into parts
  // (the cells: one membrane each) steps only the parts of this rank (`share`), and after the step
  // `zero_others` clears, in its state, what other ranks stepped: the sum of every rank's state is
  // then the whole body's step (CouplingLayer::align_states). A body that does not split is stepped
  // whole by every rank and takes rank 0's state. Returns whether the body splits.
  virtual bool share(int /*rank*/, int /*ranks*/) { return false; }
  virtual void zero_others(std::vector<double>& /*state*/) const {}
  // Across ranks, for a body whose coupling sums over the fluid particles of every rank (the
  // immersed boundary's weights and interpolation): the sum over the ranks and this rank's slab.
  virtual void across_ranks(const RankCoupling& /*ranks*/) {}

 protected:
  std::vector<fluid::Vec<D>> marker_forces_;
  fluid::Vec<D> force_ = fluid::Vec<D>::Zero();

 private:
  std::string name_;
};

template <int D>
void Body<D>::receive(std::vector<fluid::Vec<D>>&& marker_forces) {
  marker_forces_ = std::move(marker_forces);
  force_.setZero();
  for (const auto& f : marker_forces_) force_ += f;
}

}  // namespace hemosph::coupling

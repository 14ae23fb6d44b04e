// SPDX-License-Identifier: MIT
// The exchange between the fluid and the bodies (DESIGN.md section 3, steps 1 and 5): each body's
// markers are boundary particles of the fluid tagged with the body's index; before a step the layer
// writes the body's kinematics into them (publish), after it the force the fluid exerted on each
// body is gathered from its markers (collect). Walls of prescribed velocity are the only bodies so
// far; cells and porous matrices join through the same two calls.
#pragma once
#include <string>
#include <vector>

#include "bodies/walls/wall.hpp"
#include "fluid/particles.hpp"

namespace hemosph::coupling {

template <int D>
class CouplingLayer {
 public:
  struct Body {
    std::string name;
    fluid::Vec<D> velocity = fluid::Vec<D>::Zero();
    fluid::Vec<D> force = fluid::Vec<D>::Zero();  // exerted by the fluid on the body, last collect()
    std::size_t markers = 0;
  };

  // Adds the wall's particles to the fluid as boundary particles of mass rho0 * volume.
  int add_wall(const bodies::Wall<D>& wall, fluid::ParticleSet<D>& p, double rho0, double mu, double volume) {
    const int index = static_cast<int>(bodies_.size());
    bodies_.push_back({wall.name, wall.velocity, fluid::Vec<D>::Zero(), wall.particles.size()});
    for (const auto& w : wall.particles) {
      const std::size_t i = p.add(fluid::Kind::boundary, w.position, rho0 * volume, rho0, mu, index);
      p.wall_normal[i] = w.normal;
      p.wall_distance[i] = w.depth;
      p.velocity[i] = wall.velocity;
      p.position_rate[i] = wall.particles_move ? wall.velocity : fluid::Vec<D>::Zero();
    }
    return index;
  }

  // Body kinematics -> marker particles.
  void publish(fluid::ParticleSet<D>& p) const {
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.body[i] >= 0) p.velocity[i] = bodies_[static_cast<std::size_t>(p.body[i])].velocity;
  }

  // Marker forces -> bodies, summed in particle order (deterministic).
  void collect(const fluid::ParticleSet<D>& p) {
    for (auto& b : bodies_) b.force.setZero();
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.body[i] >= 0) bodies_[static_cast<std::size_t>(p.body[i])].force += p.mass[i] * p.acceleration[i];
  }

  const std::vector<Body>& bodies() const { return bodies_; }

 private:
  std::vector<Body> bodies_;
};

}  // namespace hemosph::coupling

// SPDX-License-Identifier: MIT
// A wall of dynamic boundary particles (bodies/walls/wall.hpp) as a body: fixed, sliding along itself
// (a lid, a Couette plate), or translating with its surface along a periodic axis (prescribed
// motion: the particles move by their position_rate). An obstacle or the grains of a porous matrix
// are fixed walls too. The fluid's force on it is gathered (wall pressure, wall shear stress, drag);
// it does not move in response.
#pragma once
#include "bodies/walls/wall.hpp"
#include "coupling/body.hpp"

namespace hemosph::coupling {

template <int D>
class WallBody final : public Body<D> {
 public:
  explicit WallBody(const bodies::Wall<D>& wall)
      : Body<D>(wall.name), velocity_(wall.velocity), moves_(wall.particles_move) {}
  const char* kind() const override { return "wall"; }
  bool moves() const override { return moves_; }
  void kinematics(std::size_t, MarkerKinematics<D>& out) const override {
    out.velocity = velocity_;
    out.position_rate = moves_ ? velocity_ : fluid::Vec<D>::Zero();
  }
  const fluid::Vec<D>& velocity() const { return velocity_; }

 private:
  fluid::Vec<D> velocity_;
  bool moves_;
};

}  // namespace hemosph::coupling

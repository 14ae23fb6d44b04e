// SPDX-License-Identifier: MIT
// A run that cannot go on (blow-up): what failed, when and where.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace hemosph::fluid {

struct SimulationError : std::runtime_error {
  SimulationError(const std::string& what, double time, std::uint64_t step, std::int64_t particle_id = -1)
      : std::runtime_error(what), time(time), step(step), particle_id(particle_id) {}
  double time;
  std::uint64_t step;
  std::int64_t particle_id;
};

}  // namespace hemosph::fluid

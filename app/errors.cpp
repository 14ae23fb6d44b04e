// SPDX-License-Identifier: MIT
#include "app/errors.hpp"

#include <filesystem>
#include <new>

#include "fluid/simulation_error.hpp"

namespace hemosph::app {

ExitStatus exit_status_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return ExitStatus::bad_input;
  // A library's precondition that the case reader let through (a mesh, a porosity, a periodic
  // length the kernel does not fit): still the input's fault.
  if (dynamic_cast<const std::invalid_argument*>(&e)) return ExitStatus::bad_input;
  if (dynamic_cast<const fluid::SimulationError*>(&e)) return ExitStatus::stopped;
  if (dynamic_cast<const OutputError*>(&e) || dynamic_cast<const CheckpointError*>(&e) ||
      dynamic_cast<const std::filesystem::filesystem_error*>(&e))
    return ExitStatus::output_failed;
  return ExitStatus::internal;
}

}  // namespace hemosph::app

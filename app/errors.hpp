// SPDX-License-Identifier: MIT
// The ways a hemosph command ends, each with its documented exit status (README, "Exit status"),
// and the error classes that carry them. One rule maps an exception to its status (exit_status_of),
// so that an input error found late (a validation type that does not fit the case, a restart of a
// validation case) still exits 2, not as an output failure.
#pragma once
#include <stdexcept>
#include <string>

namespace hemosph::app {

enum class ExitStatus : int {
  success = 0,
  validation_failed = 1,  // a validation row failed
  bad_input = 2,          // the case file, an option or a referenced file is wrong (InputError)
  stopped = 3,            // the run stopped early: blow-up (fluid::SimulationError) or time.max_steps
  output_failed = 4,      // an output could not be written (OutputError) or a checkpoint read (CheckpointError)
  interrupted = 5,        // SIGINT / SIGTERM, after writing a checkpoint
  internal = 6,           // a bug or no memory left: anything else
};

constexpr int code(ExitStatus s) { return static_cast<int>(s); }

// Bad input, found at any stage (exit 2). CaseError (case/case_error.hpp) is the located kind.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An output file or folder that could not be written (exit 4): says which file and why.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A checkpoint that could not be read, or is not one of this case (exit 4).
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The status a command ends with when `e` reaches its top level.
ExitStatus exit_status_of(const std::exception& e);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// `hemosph check`: validates a case without running it and reports what running it will cost:
// particle counts, memory, every time-step limit and the dominant one, the step count, the
// estimated wall time (from a few calibration steps of the case itself) and the dimensionless numbers.
#pragma once
#include <ostream>

#include "app/case/reader.hpp"

namespace hemosph::app {

// Prints the report; returns the number of warnings.
int check_case(const CaseReader& reader, std::ostream& out);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// `hemosph check`: validates a case without running it and reports what running it will cost:
// particle counts, memory, every time-step limit and the dominant one, the step count, the
// estimated wall time (from a few calibration steps of the case itself) and the dimensionless numbers.
#pragma once
#include <ostream>
#include <vector>

#include "app/case/reader.hpp"
#include "app/scene.hpp"

namespace hemosph::app {

// Prints the report of a scene built from the reader's case; returns the number of warnings. Takes
// a few calibration steps of the scene (the flow experiment's check, app/experiment.hpp).
// ranks: rank counts for which to print the domain decomposition's plan (slabs, halos, cost).
template <int D>
int check_scene(const CaseReader& reader, Scene<D>& scene, std::ostream& out, const std::vector<int>& ranks = {});

}  // namespace hemosph::app

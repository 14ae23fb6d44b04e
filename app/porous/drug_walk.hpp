// SPDX-License-Identifier: MIT
// `hemosph run` of a case with a `drug_particles` section: drug particles (clusters of molecules)
// leave a microneedle, or a slab, and random-walk through the pore space of a fixed matrix of
// overlapping grains (fluid/brownian_drug.hpp, bodies/porous/overlapping_grains.hpp), for
// drug_particles.trials trials with different matrix and walk seeds. Writes drug_crossing.csv (the
// particles below the depth plane per trial, the ensemble mean and standard deviation, the
// concentration it means), drug_particles.csv (trial 1's positions at every output time),
// matrix.csv (trial 1's grains) and summary.json; validation types drug_walk_erfc,
// drug_walk_matrix and microneedle.
#pragma once
#include <ostream>
#include <string>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"

namespace hemosph::app {

RunOutcome run_drug_walk(const CaseReader& reader, const std::string& out_dir, std::ostream& log);
// `hemosph check`: particles, grains, the step and its limits, an estimate of the run time.
int check_drug_walk(const CaseReader& reader, std::ostream& out);

}  // namespace hemosph::app

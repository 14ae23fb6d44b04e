// SPDX-License-Identifier: MIT
// `hemosph run` of a case with a `stretch` section: the optical-tweezers experiment on one cell
// (bodies/cells/optical_tweezers.hpp) at each force level of stretch.forces, then optionally the
// release and shape recovery. Writes stretch.csv, recovery.csv, cells.h5/.xdmf, summary.json; with
// validation.type rbc_stretch, the rows against both digitisations of Mills et al. (2004).
#pragma once
#include <ostream>
#include <string>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"

namespace hemosph::app {

RunOutcome run_stretch_experiment(const CaseReader& reader, const std::string& out_dir, std::ostream& log);
// `hemosph check`: the mesh, the membrane time step, the measured cost per step and an estimate
// of the run time, without running it.
int check_stretch_experiment(const CaseReader& reader, std::ostream& out);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// The `cell` section of a case -> the membrane model (SI) and the resting mesh.
#pragma once
#include "app/case/reader.hpp"
#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/red_blood_cell.hpp"

namespace hemosph::app {

bodies::MembraneModel read_membrane_model(const CaseReader& r);
bodies::MembraneMesh read_cell_mesh(const CaseReader& r);

}  // namespace hemosph::app

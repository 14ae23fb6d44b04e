// SPDX-License-Identifier: MIT
// A scene's run across ranks (issue 22, docs/scaling.md): the split of its particles into slabs
// and, for the observers that read the whole state (the validation monitor, the cells' files),
// rank 0's view of it.
#pragma once
#include <memory>
#include <ostream>

#include "app/run_loop.hpp"
#include "app/scene.hpp"
#include "coupling/rank_coupling.hpp"
#include "fluid/decomposition/mpi_slabs.hpp"

namespace hemosph::app {

// The axis the slabs cut: the vessel's (x), else the longest extent of the particles (the planner
// of `hemosph check --ranks` and the run take the same).
template <int D>
int slab_axis(const Scene<D>& scene);

// Refuses (InputError) what does not run across ranks yet before anything is computed, cuts the
// slabs along the vessel's axis (else the domain's longest), keeps this rank's and says where on
// `log` (rank 0's).
template <int D>
std::shared_ptr<fluid::MpiSlabs<D>> split_across_ranks(Scene<D>& scene, const RunOptions& options, std::ostream& log);

// What the bodies coupled over every rank's fluid need of the ranks (coupling/rank_coupling.hpp):
// the sum over the ranks and this rank's slab along the slabs' axis, as the slabs stand when asked.
template <int D>
coupling::RankCoupling rank_coupling(const std::shared_ptr<fluid::MpiSlabs<D>>& x);

// Every rank's particles gathered into the view's solver on rank 0 (ordered by id; `scratch` on
// the others), with the clock, the driving force's scale, the walls' forces and the free bodies'
// states (every rank calls it).
template <int D>
void gather_view(fluid::MpiSlabs<D>& x, const Scene<D>& scene, Scene<D>* view, fluid::ParticleSet<D>& scratch);

}  // namespace hemosph::app

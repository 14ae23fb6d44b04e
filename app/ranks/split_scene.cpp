// SPDX-License-Identifier: MIT
#include "app/ranks/split_scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/errors.hpp"

namespace hemosph::app {

template <int D>
int slab_axis(const Scene<D>& s) {
  if (s.layout.vessel) return 0;
  const auto& p = s.solver->particles();
  fluid::Vec<D> lo = fluid::Vec<D>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < p.n_real; ++i) lo = lo.cwiseMin(p.position[i]), hi = hi.cwiseMax(p.position[i]);
  int axis = 0;
  if (p.n_real > 0) (hi - lo).maxCoeff(&axis);
  return axis;
}

template <int D>
coupling::RankCoupling rank_coupling(const std::shared_ptr<fluid::MpiSlabs<D>>& x) {
  coupling::RankCoupling c;
  c.sum = [x](double* v, int n) { x->sum(v, n); };
  c.slab = [x] {
    const auto& b = x->bounds();
    return std::make_pair(b[static_cast<std::size_t>(x->rank())], b[static_cast<std::size_t>(x->rank()) + 1]);
  };
  c.axis = x->axis();
  return c;
}

template <int D>
std::shared_ptr<fluid::MpiSlabs<D>> split_across_ranks(Scene<D>& s, const RunOptions& opt, std::ostream& log) {
  const auto refuse = [&](const std::string& what) {
    throw InputError(
        fmt::format("{} does not run across ranks yet (mpirun -np {}); run it on one rank", what, opt.ranks));
  };
  if (s.cells && s.cells->inflow) refuse("a case whose cells flow in and out (`cells.inflow`)");
  const int axis = slab_axis(s);
  auto x = std::make_shared<fluid::MpiSlabs<D>>(MPI_COMM_WORLD, axis);
  try {
    s.solver->set_exchange(x);
    // The bodies that step in parts: each rank its share; the immersed cells' sums over the ranks.
    s.coupling.share(x->rank(), x->ranks(), rank_coupling(x));
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{} (mpirun -np {}); run the case on one rank", e.what(), opt.ranks));
  }
  const auto& b = x->bounds();
  std::string cuts;
  for (std::size_t k = 1; k + 1 < b.size(); ++k) cuts += fmt::format("{}{:.4g}", k > 1 ? ", " : "", b[k] * 1e6);
  log << fmt::format(
      "note: running on {} ranks, slabs along {} cut at {} um; the snapshots and checkpoints are written by every rank "
      "together, "
      "the probes summed over the ranks\n",
      opt.ranks, "xyz"[axis], cuts);
  return x;
}

template <int D>
void gather_view(fluid::MpiSlabs<D>& x, const Scene<D>& scene, Scene<D>* view, fluid::ParticleSet<D>& scratch) {
  const auto& solver = *scene.solver;
  auto& into = view ? view->solver->particles() : scratch;
  fluid::gather_particles(x.communicator(), solver.particles(), into, 0);
  if (!view) return;
  std::vector<std::uint32_t> order(into.n_real);
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return into.id[a] < into.id[b]; });
  into.registry.permute_sorted(order);
  auto& v = *view->solver;
  v.restore_clock(solver.time(), solver.step_count(), solver.particle_updates(), solver.pair_interactions(),
                  solver.total_iterations());
  v.set_forcing_scale(solver.model().body_force.scale);
  v.adopt_grid(solver.grid());  // every rank's grid is the same (over all particles): the checkpoint's
  view->coupling.collect(into);
  for (std::size_t b = 0; b < scene.coupling.bodies().size(); ++b)
    if (scene.coupling.bodies()[b]->dynamic()) view->coupling.body(b).restore(scene.coupling.bodies()[b]->state());
}

#define HEMOSPH_SPLIT(D)                                                                                           \
  template coupling::RankCoupling rank_coupling<D>(const std::shared_ptr<fluid::MpiSlabs<D>>&);                    \
  template std::shared_ptr<fluid::MpiSlabs<D>> split_across_ranks<D>(Scene<D>&, const RunOptions&, std::ostream&); \
  template void gather_view<D>(fluid::MpiSlabs<D>&, const Scene<D>&, Scene<D>*, fluid::ParticleSet<D>&);
HEMOSPH_SPLIT(2)
HEMOSPH_SPLIT(3)
#undef HEMOSPH_SPLIT

}  // namespace hemosph::app

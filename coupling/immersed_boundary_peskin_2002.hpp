// SPDX-License-Identifier: MIT
// The immersed-boundary coupling of a membrane with the SPH fluid (Peskin 2002, Acta Numerica
// 11:479, sections 4-6; the form HemoCell uses with lattice Boltzmann, Zavodszky et al. 2017): the
// membrane's nodes carry no mass and no particles of their own. The fluid fills both sides, the
// nodes' forces F_k are spread onto the fluid particles around them, and the nodes move with the
// fluid velocity interpolated at them. Spreading and interpolation use the same weights, the SPH
// kernel normalised over the fluid particles in the node's support (Shepard):
//   w_ik = V_i W(x_i - X_k, h) / sum_j V_j W(x_j - X_k, h),         sum_i w_ik = 1,
//   spread:      m_i a_i += sum_k w_ik F_k    =>  sum_i m_i a_i = sum_k F_k exactly (momentum),
//   interpolate: U_k = sum_i w_ik u_i          =>  a uniform flow moves every node with it exactly.
// Being each other's transpose (Peskin's Eq. 4.7-4.8 with the delta function replaced by the
// normalised kernel), they exchange power without loss: sum_k F_k . U_k = sum_i m_i a_i . u_i.
// Weights are taken at the state the forces are evaluated at (the step's start); the velocity
// interpolated after the step is the mean of each particle's old and new velocity, the one the
// incompressible integrator moved the particle with (integrators/projection.hpp), so nodes and
// fluid are advected alike. Only fluid particles enter (the contact spring keeps cells off the
// walls); periodic images are weighed at their source particle. Spreading is serial in node order
// (deterministic for any thread count); weighing and interpolating are parallel over nodes.
// The first node without fluid is the smallest index (the check after the weights are summed).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "coupling/rank_coupling.hpp"
#include "fluid/domain.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::coupling {

template <int D>
class ImmersedBoundary {
 public:
  // Weights of every node X_k (m; unwrapped coordinates are wrapped here) over the fluid around it.
  // Returns the index of the first node with no fluid particle in its support, or -1.
  // Across ranks (`ranks` given; every rank holds every node) each rank weighs over its own fluid
  // particles only, the halo's being another rank's, and the normalisations sum_j V_j W are added
  // over the ranks: each rank then spreads onto its own particles exactly their share, and the
  // interpolations add up over the ranks (interpolate). Along the slabs' axis a rank has no periodic
  // images of its own particles (the halo brings the other ranks' across the ends), so a node is
  // taken at its periodic copy nearest to the rank's slab, and skipped where that lies farther
  // than 1.5 supports from it (no particle of the rank's can be in its support there).
  long weigh(const fluid::ParticleSet<D>& p, const fluid::CellList<D>& cells, const fluid::Domain<D>& dom,
             const fluid::Model<D>& m, const std::vector<fluid::Vec<D>>& nodes, const RankCoupling* ranks = nullptr) {
    std::pair<double, double> slab{0.0, 0.0};
    if (ranks) slab = ranks->slab();
    const int axis = ranks ? ranks->axis : -1;
    const double period = axis >= 0 ? dom.hi[axis] - dom.lo[axis] : 0.0;
    const bool periodic_axis = axis >= 0 && dom.periodic[static_cast<std::size_t>(axis)];
    const auto n = static_cast<std::int64_t>(nodes.size());
    lists_.resize(nodes.size());
    sums_.assign(nodes.size(), 0.0);
    long empty = -1;
    std::visit(
        [&](auto shape) {
          const fluid::Kernel<decltype(shape), D> W(m.h);
          // A local name for the particles: clang cannot reach the enclosing function's parameter
          // from the neighbour lambda inside an OpenMP region inside this generic lambda.
          const fluid::ParticleSet<D>& P = p;
#pragma omp parallel for schedule(static) if (n > 256)
          for (std::int64_t kk = 0; kk < n; ++kk) {
            auto& list = lists_[static_cast<std::size_t>(kk)];
            list.clear();
            fluid::Vec<D> x = nodes[static_cast<std::size_t>(kk)];
            dom.wrap(x);
            double total = 0.0;
            if (axis >= 0) {
              const auto gap = [&](double y) { return std::max({slab.first - y, y - slab.second, 0.0}); };
              if (periodic_axis)
                for (const double shift : {-period, period})
                  if (gap(x[axis] + shift) < gap(x[axis])) x[axis] += shift;
              if (gap(x[axis]) > 1.5 * W.radius()) {
                sums_[static_cast<std::size_t>(kk)] = 0.0;
                continue;
              }
            }
            cells.for_each_neighbour(x, W.radius(), [&](std::uint32_t j, const fluid::Vec<D>&, double r2) {
              if (!P.is_fluid(j)) return;
              const std::uint32_t src = j < P.n_real ? j : P.image_source[j - P.n_real];
              if (src >= P.n_real) return;  // a halo particle: its owner weighs it
              const double w = P.mass[src] / P.density[src] * W.value(std::sqrt(r2));
              if (!(w > 0.0)) return;
              list.push_back({src, w});
              total += w;
            });
            sums_[static_cast<std::size_t>(kk)] = total;
          }
        },
        m.kernel);
    if (ranks && n > 0) ranks->sum(sums_.data(), static_cast<int>(n));
    for (std::int64_t kk = 0; kk < n; ++kk) {
      const double total = sums_[static_cast<std::size_t>(kk)];
      if (!(total > 0.0)) {
        if (empty < 0) empty = static_cast<long>(kk);
        continue;
      }
      for (auto& e : lists_[static_cast<std::size_t>(kk)]) e.weight /= total;
    }
    return empty;
  }

  // m_i a_i += sum_k w_ik F_k (N) on the fluid particles of the last weighing; on_fluid() is then
  // sum_i m_i (added a_i), summed from the particles' side.
  void spread(fluid::ParticleSet<D>& p, const std::vector<fluid::Vec<D>>& F) {
    touched_.clear();
    if (added_.size() < p.n_real) added_.assign(p.n_real, fluid::Vec<D>::Zero());
    for (std::size_t k = 0; k < lists_.size(); ++k)
      for (const auto& e : lists_[k]) {
        if (added_[e.particle] == fluid::Vec<D>::Zero()) touched_.push_back(e.particle);
        added_[e.particle] += (e.weight / p.mass[e.particle]) * F[k];
      }
    on_fluid_.setZero();
    for (const std::uint32_t i : touched_) {
      p.acceleration[i] += added_[i];
      on_fluid_ += p.mass[i] * added_[i];
      added_[i].setZero();
    }
  }
  const fluid::Vec<D>& on_fluid() const { return on_fluid_; }

  // Marks each fluid particle in a node's support with the unit normal of the node that weighs it
  // most (ParticleSet::membrane_normal; zero elsewhere), over the last weighing.
  void mark_normals(fluid::ParticleSet<D>& p, const std::vector<fluid::Vec<D>>& normals) {
    if (!p.membrane_normal.active()) return;
    best_.assign(p.n_real, 0.0);
    for (std::size_t i = 0; i < p.n_real; ++i) p.membrane_normal[i].setZero();
    for (std::size_t k = 0; k < lists_.size(); ++k)
      for (const auto& e : lists_[k])
        if (e.weight > best_[e.particle]) {
          best_[e.particle] = e.weight;
          p.membrane_normal[e.particle] = normals[k];
        }
  }

  // U_k = sum_i w_ik (v0_i + v_i) / 2 over the last weighing (m/s): the velocity the step moved the
  // fluid around node k with (across ranks, `sum` given, each rank's particles' share added).
  std::vector<fluid::Vec<D>> interpolate(const fluid::ParticleSet<D>& p,
                                         const std::function<void(double*, int)>& sum = {}) const {
    std::vector<fluid::Vec<D>> U(lists_.size(), fluid::Vec<D>::Zero());
    const auto n = static_cast<std::int64_t>(lists_.size());
#pragma omp parallel for schedule(static) if (n > 256)
    for (std::int64_t kk = 0; kk < n; ++kk) {
      const auto k = static_cast<std::size_t>(kk);
      for (const auto& e : lists_[k]) U[k] += (0.5 * e.weight) * (p.velocity0[e.particle] + p.velocity[e.particle]);
    }
    if (sum && !U.empty()) sum(U[0].data(), static_cast<int>(U.size()) * D);
    return U;
  }

  // Fluid particles in node k's support at the last weighing.
  std::size_t support(std::size_t k) const { return lists_[k].size(); }

 private:
  struct Entry {
    std::uint32_t particle;
    double weight;
  };
  std::vector<std::vector<Entry>> lists_;
  std::vector<double> sums_;  // each node's sum_j V_j W over the fluid (this rank's, then every rank's)
  std::vector<fluid::Vec<D>> added_;
  std::vector<std::uint32_t> touched_;
  std::vector<double> best_;
  fluid::Vec<D> on_fluid_ = fluid::Vec<D>::Zero();
};

}  // namespace hemosph::coupling

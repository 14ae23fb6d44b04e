// SPDX-License-Identifier: MIT
// The exchange between the fluid and the bodies (DESIGN.md section 3, steps 1 and 5). Each body's
// markers are boundary particles of the fluid tagged with the body's index; the layer maps marker k
// of body b to its particle through the particle id (stable under the solver's sorting).
//  publish(): body kinematics -> marker particles (velocity, position_rate; positions and normals of
//             bodies that move by their own dynamics);
//  collect(): fluid force on each marker (mass x the acceleration the fluid gave it) -> the body, in
//             marker order, so every sum is the same whatever the particle order or thread count;
//             and the ledger (coupling/ledger.hpp);
//  advance(): each dynamic body steps over the fluid's dt.
// `fluid/` knows only particles, `bodies/` only bodies; this is the one place that knows both.
#pragma once
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bodies/walls/wall.hpp"
#include "coupling/body.hpp"
#include "coupling/ledger.hpp"
#include "coupling/wall_body.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::coupling {

template <int D>
class CouplingLayer {
 public:
  // Adds the wall's particles to the fluid as boundary particles of mass rho0 * volume.
  int add_wall(const bodies::Wall<D>& wall, fluid::ParticleSet<D>& p, double rho0, double mu, double volume) {
    std::vector<MarkerSeed<D>> seeds;
    seeds.reserve(wall.particles.size());
    for (const auto& w : wall.particles) seeds.push_back({w.position, w.normal, w.depth});
    return add_body(std::make_unique<WallBody<D>>(wall), seeds, p, rho0, mu, volume);
  }

  // Adds a body with its markers at the given positions (marker k = seeds[k]).
  int add_body(std::unique_ptr<Body<D>> body, const std::vector<MarkerSeed<D>>& seeds, fluid::ParticleSet<D>& p,
               double rho0, double mu, double volume) {
    const int index = static_cast<int>(bodies_.size());
    if (body->moves()) p.hold_position_rate();
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const std::size_t i = p.add(fluid::Kind::boundary, seeds[k].position, rho0 * volume, rho0, mu, index);
      if (p.wall_normal.active()) {
        p.wall_normal[i] = seeds[k].normal;
        p.wall_distance[i] = seeds[k].depth;
      }
      if (marker_of_id_.size() <= p.id[i]) marker_of_id_.resize(p.id[i] + 1, kNone);
      marker_of_id_[p.id[i]] = static_cast<std::uint32_t>(k);
    }
    counts_.push_back(seeds.size());
    bodies_.push_back(std::move(body));
    publish(p);
    return index;
  }

  // Body kinematics -> marker particles.
  void publish(fluid::ParticleSet<D>& p) const {
    const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (fluid::parallel_light_loop(n))
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (p.body[i] < 0) continue;
      const Body<D>& b = *bodies_[static_cast<std::size_t>(p.body[i])];
      MarkerKinematics<D> m;
      b.kinematics(marker_of_id_[p.id[i]], m);
      p.velocity[i] = m.velocity;
      if (p.position_rate.active()) p.position_rate[i] = m.position_rate;  // else the body stays (Body::moves)
      if (b.rewrites_positions()) {
        p.position[i] = m.position;
        if (p.wall_normal.active()) p.wall_normal[i] = m.normal;
      }
    }
  }

  // Marker forces -> bodies (marker order), and the ledger of this evaluation (its balance only where
  // the particles are still those the evaluation saw: `balance`). Across ranks (`ranks`) each rank
  // holds the markers in its slab: the ledger adds every rank's sums, and a body that moves under
  // the forces (a free rigid body, replicated on every rank) receives every rank's marker forces;
  // a fixed body keeps this rank's share (its force is summed where it is reported).
  void collect(const fluid::ParticleSet<D>& p, bool balance = true, fluid::RankExchange<D>* ranks = nullptr) {
    std::vector<std::vector<fluid::Vec<D>>> f(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b) f[b].assign(counts_[b], fluid::Vec<D>::Zero());
    const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (fluid::parallel_light_loop(n))
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (p.body[i] >= 0)
        f[static_cast<std::size_t>(p.body[i])][marker_of_id_[p.id[i]]] = p.mass[i] * p.acceleration[i];
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) bodies_[b]->receive(std::move(f[b]));
    ledger_.record(p, bodies_, balance, ranks);
    if (!ranks) return;
    for (auto& b : bodies_)
      if (b->dynamic()) {
        std::vector<fluid::Vec<D>> all = b->marker_forces();  // with what its receive added (barriers)
        if (!all.empty()) ranks->sum(all[0].data(), static_cast<int>(all.size()) * D);
        b->Body<D>::receive(std::move(all));  // every rank's shares as they are: nothing added twice
      }
  }

  // Across ranks: which rank steps which part of each moving body (Body::share), once, and the
  // sums over the ranks and the slab for the bodies whose coupling needs them (Body::across_ranks).
  void share(int rank, int ranks, const RankCoupling& coupling = {}) {
    split_.assign(bodies_.size(), false);
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      split_[b] = bodies_[b]->dynamic() && bodies_[b]->share(rank, ranks);
      if (coupling.sum) bodies_[b]->across_ranks(coupling);
    }
  }
  // Across ranks, after the bodies' step: every replicated body whole and alike on every rank. A
  // body split into parts gets each part from the rank that stepped it (the ranks' states summed,
  // each with the others' parts zeroed: x + 0 is exact); a body stepped whole by every rank takes
  // rank 0's state (every rank advanced it from the same forces; this keeps them bit for bit alike
  // whatever order the reductions summed in).
  void align_states(fluid::RankExchange<D>& ranks) {
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      auto& b = bodies_[k];
      if (!b->dynamic()) continue;
      std::vector<double> s = b->state();
      if (s.empty()) continue;
      const bool split = k < split_.size() && split_[k];
      if (split) {
        b->zero_others(s);
        ranks.sum(s.data(), static_cast<int>(s.size()));
      } else {
        ranks.broadcast(s.data(), static_cast<int>(s.size()), 0);
      }
      if (split || ranks.rank() != 0) b->restore(s);
    }
  }

  // Dynamic bodies step over dt from time t (the time of the forces collected last); immersed ones
  // move with the fluid of the step just taken.
  void advance(double t, double dt, const fluid::ParticleSet<D>& p) {
    for (auto& b : bodies_)
      if (b->immersed())
        b->follow(p, dt);
      else if (b->dynamic())
        b->advance(t, dt);
  }
  // The immersed bodies' forces (and the barriers of bodies with markers) into the fluid's rates
  // (fluid::Solver::set_immersed_forcing).
  void spread(fluid::ParticleSet<D>& p, const fluid::CellList<D>& cells) {
    for (auto& b : bodies_)
      if (b->spreads()) b->spread(p, cells);
  }
  // The smallest of the bodies' coupling limits on the fluid step (s).
  double max_step() const {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& b : bodies_) m = std::min(m, b->max_step());
    return m;
  }
  bool has_dynamic_bodies() const {
    for (const auto& b : bodies_)
      if (b->dynamic()) return true;
    return false;
  }

  const std::vector<std::unique_ptr<Body<D>>>& bodies() const { return bodies_; }
  Body<D>& body(std::size_t b) { return *bodies_[b]; }
  const Ledger<D>& ledger() const { return ledger_; }
  // The marker index within its body of the particle with this id.
  std::uint32_t marker_of(std::uint32_t id) const { return marker_of_id_[id]; }
  // Total momentum of the fluid and the dynamic bodies (kg m/s; 2D per metre of depth).
  fluid::Vec<D> momentum(const fluid::ParticleSet<D>& p) const { return total_momentum(p, bodies_); }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::unique_ptr<Body<D>>> bodies_;
  std::vector<std::size_t> counts_;
  std::vector<std::uint32_t> marker_of_id_;  // by particle id: the marker index within its body
  std::vector<bool> split_;                  // across ranks: the bodies each rank steps in parts (share)
  Ledger<D> ledger_;
};

}  // namespace hemosph::coupling

// SPDX-License-Identifier: MIT
// What the fluid solver asks of the other ranks when the particles are split between processes
// (DESIGN.md sections 8-9; issue 22): its own slab of particles, their migration to the rank that
// owns them at every neighbour rebuild, a halo of the other ranks' particles within the lists'
// reach (ghosts, the same mechanism as the periodic images: fluid/neighbours/periodic_images.hpp),
// refreshed before every evaluation and after every pass that changes an imaged field, and the
// reductions that make every rank take the same decisions (the step, the rebuild, a stop).
// fluid/ stays free of MPI: the implementation over MPI is fluid/decomposition/mpi_slabs.cpp, built
// into its own library where MPI is found.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "fluid/domain.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid {

// Halo traffic so far (what the scaling model of docs/scaling.md takes as its inputs).
struct ExchangeCounters {
  std::uint64_t halo_refreshes = 0;  // exchanges of halo fields (every evaluation, and per pass)
  std::uint64_t halo_bytes = 0;      // bytes this rank sent in them
  std::uint64_t halo_messages = 0;   // messages this rank sent in them (to each neighbour, non-empty)
  std::uint64_t halo_builds = 0;     // halos built (neighbour rebuilds)
  std::uint64_t migrated = 0;        // particles this rank sent to another owner
  std::uint64_t rebalances = 0;      // times the slab bounds were moved
  double seconds = 0.0;              // wall time in the exchanges and reductions
  double pack_seconds = 0.0;         // of which packing and unpacking the halo refreshes
};

template <int D>
class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // The axis the slabs are cut along; the solver builds no periodic images along it with more than
  // one rank (the halo brings them, shifted by the period).
  virtual int axis() const = 0;

  // Once, with every rank holding the whole scene: cuts the slabs (equal particle counts) and keeps
  // only this rank's particles. Throws std::invalid_argument where a slab would be thinner than reach.
  virtual void distribute(ParticleSet<D>& p, const Domain<D>& domain, double reach) = 0;
  // At a neighbour rebuild, after the periodic wrap and before the sort: every particle past this
  // rank's slab goes to its owner (every active field with it); the slabs are re-cut first where the
  // counts have drifted apart by more than the rebalance fraction.
  virtual void migrate(ParticleSet<D>& p) = 0;
  // After the sort: the halo, appended as the first images (p.n_halo of them).
  virtual void build_halo(ParticleSet<D>& p, double reach) = 0;
  // These fields of the halo (active ones; imaged, the position shifted across a periodic end), from
  // their owners: before each evaluation the fields a step changes (Solver::evolving_fields).
  virtual void refresh_halo(ParticleSet<D>& p, const std::vector<FieldBase*>& fields) = 0;
  // One field of the halo (a pass changed it on the owners: density, pressure, wall state).
  virtual void refresh_halo(ParticleSet<D>& p, FieldBase& f) = 0;

  // Reductions over the ranks, in place.
  virtual void max(double* values, int n) = 0;
  virtual void min(double* values, int n) = 0;
  virtual double sum(double value) = 0;
  virtual void sum(double* values, int n) = 0;
  // The lowest rank for which `flag` is true, or -1 where none.
  virtual int first_rank_with(bool flag) = 0;
  // `text` of rank `root` on every rank.
  virtual std::string broadcast(const std::string& text, int root) = 0;
  // n values of rank `root` on every rank (a state every rank must hold bit for bit alike).
  virtual void broadcast(double* values, int n, int root) = 0;

  virtual const ExchangeCounters& counters() const = 0;
};

}  // namespace hemosph::fluid

// SPDX-License-Identifier: MIT
// The rank exchange over MPI (issue 22): slabs along one axis with equal particle counts
// (slab_decomposition.hpp), migration through MPI_Alltoallv (after a re-cut a particle may go to
// any rank), the halo of each slab from its two neighbouring slabs (through the periodic wrap with
// the period's shift; two ranks on a periodic axis send each other both sides). Every slab between
// two others must be at least the lists' reach wide, so that the neighbours' halos suffice: fewer
// ranks otherwise. The field layout of a message is the registry's order, field by field, which
// every rank shares (the same scene built everywhere: distribute checks the row size).
#pragma once
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "fluid/decomposition/rank_exchange.hpp"

namespace hemosph::fluid {

template <int D>
class MpiSlabs final : public RankExchange<D> {
 public:
  // comm is duplicated (the exchange's messages stay apart from the caller's). rebalance: the slabs
  // are re-cut when the largest rank holds more than (1 + rebalance) times the mean.
  MpiSlabs(MPI_Comm comm, int axis, double rebalance = 0.1);
  ~MpiSlabs() override;
  MpiSlabs(const MpiSlabs&) = delete;
  MpiSlabs& operator=(const MpiSlabs&) = delete;

  int rank() const override { return rank_; }
  int ranks() const override { return size_; }
  int axis() const override { return axis_; }
  void distribute(ParticleSet<D>& p, const Domain<D>& domain, double reach) override;
  void migrate(ParticleSet<D>& p) override;
  void build_halo(ParticleSet<D>& p, double reach) override;
  void refresh_halo(ParticleSet<D>& p, const std::vector<FieldBase*>& fields) override;
  void refresh_halo(ParticleSet<D>& p, FieldBase& f) override;
  void max(double* values, int n) override;
  void min(double* values, int n) override;
  double sum(double value) override;
  void sum(double* values, int n) override;
  int first_rank_with(bool flag) override;
  std::string broadcast(const std::string& text, int root) override;
  void broadcast(double* values, int n, int root) override;
  const ExchangeCounters& counters() const override { return counters_; }

  MPI_Comm communicator() const { return comm_; }
  // The slab bounds along the axis (ranks + 1; the outer two the period's ends, or infinite).
  const std::vector<double>& bounds() const { return bounds_; }

 private:
  int owner(double x) const;
  void cut(std::vector<double> coordinates);  // new bounds from every rank's coordinates
  // Sends blocks[t] to rank t; returns what the ranks sent here in rank order. recv_bytes: the
  // sizes expected from each rank, or empty (then exchanged first).
  std::vector<char> exchange(const std::vector<std::vector<char>>& blocks, std::vector<int>& recv_bytes);
  void refresh(ParticleSet<D>& p, const std::vector<FieldBase*>& fields);
  void reduce(double* values, int n, MPI_Op op);  // in place over the ranks, timed

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1, axis_ = 0;
  double rebalance_ = 0.1;
  bool periodic_ = false;
  double lo_ = 0.0, hi_ = 0.0, reach_ = 0.0;
  std::vector<double> bounds_;
  std::vector<std::vector<std::uint32_t>> send_rows_;           // halo: per rank, the particles sent to it
  std::vector<std::vector<double>> send_shift_;                 // and their shift along the axis
  std::vector<int> recv_rows_;                                  // halo particles from each rank, in rank order
  std::vector<std::vector<char>> send_buffers_, recv_buffers_;  // of the refreshes, per rank
  ExchangeCounters counters_;
};

// Every rank's particles of the run (every active field) on rank root, in rank order; `into` takes
// the active fields of `from`. The other ranks' `into` is left empty.
template <int D>
void gather_particles(MPI_Comm comm, const ParticleSet<D>& from, ParticleSet<D>& into, int root = 0);

}  // namespace hemosph::fluid

// SPDX-License-Identifier: MIT
// Walls extrapolated from the fluid (Adami, Hu & Adams 2012: a wall particle's value is
// sum_f c_wf u_f over the fluid within its support, c_wf = W_wf / sum_f W_wf, plus what the wall
// condition adds) in an operator over the fluid's unknowns split between ranks (issue 22). A wall
// of this rank's sees fluid within one support of itself, all of it this rank's or in the halo, so
// its extrapolation is folded into the rows as on one process. A wall of the halo sees fluid up to
// two supports past this rank's slab, beyond the halo: instead of a halo twice as wide it stays its
// owner's unknown, its extrapolation computed there and sent, and the rows carry it through a
// second, rectangular matrix B (rows x halo walls). One product A u is then two halo refreshes of
// one double per particle (the fluid ghosts, then the own walls' extrapolations).
// The pressure equation (pressure/ppe_cummins_rudman_1999.cpp) keeps every wall's extrapolation as a
// factor instead (apply_factored, on one process too: W's columns the own walls, then the halo's);
// the implicit viscosity with Adami walls (viscosity/implicit_morris_1997.cpp) folds its own walls in
// (apply).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fluid/decomposition/rank_exchange.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid {

template <int D>
class HaloWalls {
 public:
  // The halo's boundary particles, numbered from 0 in wall_of (resized over the halo; the real
  // particles' entries are kept): the columns of B.
  void number(const ParticleSet<D>& p, std::vector<int>& wall_of) {
    ghosts_.clear();
    wall_of.resize(p.n_real + p.n_halo, -1);
    for (std::size_t i = p.n_real; i < p.n_real + p.n_halo; ++i) {
      if (p.is_fluid(i)) continue;
      wall_of[i] = static_cast<int>(ghosts_.size());
      ghosts_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  std::size_t count() const { return ghosts_.size(); }

  // The halo's walls' values from their owners: value(k) of each own wall k (particle walls[k]).
  template <class Value>
  std::vector<double> from_owners(ParticleSet<D>& p, RankExchange<D>& ranks, const std::vector<std::uint32_t>& walls,
                                  Value&& value) {
    scratch_.data().resize(p.n_total);
    for (std::size_t k = 0; k < walls.size(); ++k) scratch_[walls[k]] = value(k);
    ranks.refresh_halo(p, scratch_);
    std::vector<double> out(ghosts_.size());
    for (std::size_t g = 0; g < ghosts_.size(); ++g) out[g] = scratch_[ghosts_[g]];
    return out;
  }

  // out = A y + W w over this rank's rows, the walls' increments kept as a factor (one process:
  // ranks null): w = each own wall k's sum_f c_wf y_f over its entries (columns k of W), then,
  // across ranks (collective), the halo walls' from their owners (columns past them); y's ghosts
  // (columns[n..], the halo's fluid) first from their owners. The product A + W C itself fills each
  // row next to a wall with the fluid its walls see, up to two supports away.
  template <class Matrix, class Entry>
  void apply_factored(ParticleSet<D>& p, RankExchange<D>* ranks, const Matrix& A, const Matrix& W,
                      const std::vector<std::uint32_t>& columns, const std::vector<std::uint32_t>& walls,
                      const std::vector<std::int64_t>& wall_start, const std::vector<Entry>& wall_entries,
                      const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    const Eigen::VectorXd* yg = &y;
    if (ranks) {
      gather_ghosts(p, *ranks, columns, y);
      yg = &yg_;
    }
    out.noalias() = A * *yg;
    w_.resize(W.cols());
    for (std::size_t k = 0; k < walls.size(); ++k)
      w_[static_cast<Eigen::Index>(k)] = extrapolated(k, wall_start, wall_entries, *yg);
    if (ranks) {
      const std::vector<double> halo =
          from_owners(p, *ranks, walls, [&](std::size_t k) { return w_[static_cast<Eigen::Index>(k)]; });
      for (std::size_t g = 0; g < halo.size(); ++g) w_[static_cast<Eigen::Index>(walls.size() + g)] = halo[g];
    }
    out.noalias() += W * w_;
  }

  // out = A y + B y_walls over this rank's rows (collective), own walls folded into A: y's ghosts (columns[n..], the
  // halo's fluid) from their owners, then the halo walls' extrapolations, each own wall k's sum_f c_wf y_f over its
  // entries [wall_start[k], wall_start[k + 1]) (an entry: .row, a column, and .c, the weight). columns: the particle of
  // each column of A, the rows first.
  template <class Matrix, class Entry>
  void apply(ParticleSet<D>& p, RankExchange<D>& ranks, const Matrix& A, const Matrix& B,
             const std::vector<std::uint32_t>& columns, const std::vector<std::uint32_t>& walls,
             const std::vector<std::int64_t>& wall_start, const std::vector<Entry>& wall_entries,
             const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    gather_ghosts(p, ranks, columns, y);
    out = A * yg_;
    const std::vector<double> w =
        from_owners(p, ranks, walls, [&](std::size_t k) { return extrapolated(k, wall_start, wall_entries, yg_); });
    if (!w.empty()) out += B * Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  }

 private:
  // Own wall k's sum_f c_wf y_f over its entries [wall_start[k], wall_start[k + 1]).
  template <class Entry>
  static double extrapolated(std::size_t k, const std::vector<std::int64_t>& wall_start,
                             const std::vector<Entry>& wall_entries, const Eigen::VectorXd& y) {
    double sum = 0.0;
    for (auto s = wall_start[k]; s < wall_start[k + 1]; ++s) {
      const Entry& e = wall_entries[static_cast<std::size_t>(s)];
      sum += e.c * y[e.row];
    }
    return sum;
  }

  // yg_ = y with its ghost columns (the halo's fluid) from their owners (collective).
  void gather_ghosts(ParticleSet<D>& p, RankExchange<D>& ranks, const std::vector<std::uint32_t>& columns,
                     const Eigen::VectorXd& y) {
    const auto n = y.size();
    scratch_.data().resize(p.n_total);
    for (Eigen::Index q = 0; q < n; ++q) scratch_[columns[static_cast<std::size_t>(q)]] = y[q];
    ranks.refresh_halo(p, scratch_);
    yg_.resize(static_cast<Eigen::Index>(columns.size()));
    yg_.head(n) = y;
    for (std::size_t c = static_cast<std::size_t>(n); c < columns.size(); ++c)
      yg_[static_cast<Eigen::Index>(c)] = scratch_[columns[c]];
  }

  std::vector<std::uint32_t> ghosts_;
  Field<double> scratch_{"halo_walls_exchange", "", 0};  // one value per particle, for the refreshes
  Eigen::VectorXd yg_, w_;
};

}  // namespace hemosph::fluid

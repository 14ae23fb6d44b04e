// SPDX-License-Identifier: MIT
// The sums and extremes a probe takes over the particles, across ranks (issue 22): each rank
// measures its own particles, the partial values are combined on every rank (each then holds the
// whole flow's value), and rank 0 writes the row. On one process there is nothing to combine.
// No rank gathers the particles for a probe.
#pragma once
#include <vector>

#include "fluid/solver.hpp"

namespace hemosph::app {

template <int D>
class RankSums {
 public:
  explicit RankSums(const fluid::Solver<D>& s) : x_(s.exchange()) {}
  // Whether this process writes the probe's file (rank 0, or the one process).
  bool writes() const { return !x_ || x_->rank() == 0; }
  void sum(double* v, int n) const {
    if (x_ && n > 0) x_->sum(v, n);
  }
  void sum(std::vector<double>& v) const { sum(v.data(), static_cast<int>(v.size())); }
  void max(double* v, int n) const {
    if (x_ && n > 0) x_->max(v, n);
  }
  void max(std::vector<double>& v) const { max(v.data(), static_cast<int>(v.size())); }
  void min(double* v, int n) const {
    if (x_ && n > 0) x_->min(v, n);
  }

 private:
  fluid::RankExchange<D>* x_;
};

}  // namespace hemosph::app

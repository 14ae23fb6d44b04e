// SPDX-License-Identifier: MIT
// Gathering a sparse matrix row by row from SPH pairs, deterministically: each thread owns a
// contiguous range of rows (chunk), a row's values accumulate over its columns in a dense scratch
// array (a particle and its periodic image, or the fluid reached through several walls, add up) and
// are emitted in ascending column order, and the threads' row buffers are copied into one CSR
// matrix in row order. The result does not depend on the thread count. Used by the implicit
// viscosity (viscosity/implicit_morris_1997.cpp) and the pressure Poisson equation
// (pressure/ppe_cummins_rudman_1999.cpp).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hemosph::fluid::sparse_rows {

inline int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Rows [begin, end) of chunk t of T over n rows.
inline std::pair<std::size_t, std::size_t> chunk(std::size_t n, int t, int T) {
  const std::size_t per = (n + static_cast<std::size_t>(T) - 1) / static_cast<std::size_t>(T);
  const std::size_t b = std::min(n, per * static_cast<std::size_t>(t));
  return {b, std::min(n, b + per)};
}

class RowAccumulator {
 public:
  explicit RowAccumulator(std::size_t columns) : value_(columns, 0.0), used_(columns, 0) {}
  void add(int col, double v) {
    const auto c = static_cast<std::size_t>(col);
    if (!used_[c]) used_[c] = 1, cols_.push_back(col);
    value_[c] += v;
  }
  template <class Out>
  void emit(Out&& out) {
    std::sort(cols_.begin(), cols_.end());
    for (int col : cols_) {
      const auto c = static_cast<std::size_t>(col);
      out(col, value_[c]);
      value_[c] = 0.0;
      used_[c] = 0;
    }
    cols_.clear();
  }

 private:
  std::vector<double> value_;
  std::vector<std::uint8_t> used_;
  std::vector<int> cols_;
};

// The threads' per-item entry lists (thread t holding the items of chunk t, in order) concatenated
// in item order: start (CSR offsets, one per item and one past the end) and the entries.
template <class Entry>
void concatenate(const std::vector<std::vector<Entry>>& buf, const std::vector<std::int64_t>& count, int T,
                 std::vector<std::int64_t>& start, std::vector<Entry>& entries) {
  const std::size_t n = count.size();
  start.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) start[k + 1] = start[k] + count[k];
  entries.resize(static_cast<std::size_t>(start[n]));
  for (int t = 0; t < T; ++t) {
    const auto [b, e] = chunk(n, t, T);
    if (b < e)
      std::copy(buf[static_cast<std::size_t>(t)].begin(), buf[static_cast<std::size_t>(t)].end(),
                entries.begin() + start[b]);
  }
}

// The unknowns of a fluid operator: one row per real fluid particle, one slot per real boundary
// particle, numbered in particle order; row_of / wall_of map a particle to them (-1: the other kind).
struct FluidAndWalls {
  std::vector<std::uint32_t> row_particle, wall_particle;
  std::vector<std::uint32_t> ghost_particle;   // several ranks: the halo's fluid, columns past the rows
  std::vector<std::uint32_t> column_particle;  // the particle of each column: the rows, then the ghosts
  std::vector<int> row_of, wall_of;
  template <class Particles>
  void number(const Particles& p) {
    row_of.assign(p.n_real + p.n_halo, -1);
    wall_of.assign(p.n_real, -1);
    row_particle.clear();
    wall_particle.clear();
    ghost_particle.clear();
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.is_fluid(i)) {
        row_of[i] = static_cast<int>(row_particle.size());
        row_particle.push_back(static_cast<std::uint32_t>(i));
      } else {
        wall_of[i] = static_cast<int>(wall_particle.size());
        wall_particle.push_back(static_cast<std::uint32_t>(i));
      }
    }
    for (std::size_t i = p.n_real; i < p.n_real + p.n_halo; ++i) {
      if (!p.is_fluid(i)) continue;
      row_of[i] = static_cast<int>(row_particle.size() + ghost_particle.size());
      ghost_particle.push_back(static_cast<std::uint32_t>(i));
    }
    column_particle = row_particle;
    column_particle.insert(column_particle.end(), ghost_particle.begin(), ghost_particle.end());
  }
};

using RowBuffers = std::vector<std::vector<std::pair<int, double>>>;  // per thread: (column, value) of its rows

// The CSR matrix (n_rows square, or n_rows x n_columns: ghost columns, the halo's walls) from the
// threads' row buffers; row_count[q] entries of row q.
template <class Matrix>
void set_matrix(Matrix& A, const RowBuffers& row_buf, const std::vector<int>& row_count, int T,
                std::optional<std::size_t> n_columns = std::nullopt) {
  const std::size_t n_rows = row_count.size();
  A.resize(static_cast<Eigen::Index>(n_rows), static_cast<Eigen::Index>(n_columns.value_or(n_rows)));
  std::int64_t nnz = 0;
  for (int c : row_count) nnz += c;
  A.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* outer = A.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t q = 0; q < n_rows; ++q) outer[q + 1] = outer[q] + row_count[q];
  for (int t = 0; t < T; ++t) {
    const auto [b, e] = chunk(n_rows, t, T);
    if (b >= e) continue;
    const auto& buf = row_buf[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < buf.size(); ++k) {
      A.innerIndexPtr()[outer[b] + static_cast<int>(k)] = buf[k].first;
      A.valuePtr()[outer[b] + static_cast<int>(k)] = buf[k].second;
    }
  }
}

}  // namespace hemosph::fluid::sparse_rows

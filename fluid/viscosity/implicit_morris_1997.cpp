// SPDX-License-Identifier: MIT
#include "fluid/viscosity/implicit_morris_1997.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/IterativeLinearSolvers>

#include "fluid/bicgstab_van_der_vorst_1992.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/parallel.hpp"
#include "fluid/sparse_rows.hpp"
#include "fluid/viscosity/morris_1997.hpp"

namespace hemosph::fluid::viscosity {
using sparse_rows::chunk;
using sparse_rows::RowAccumulator;
using sparse_rows::thread_count;

// The source particle of a neighbour index (a periodic image's, or itself).
template <int D>
std::size_t source_of(const ParticleSet<D>& p, std::uint32_t j) {
  return j < p.n_real ? j : p.image_source[j - p.n_real];
}

template <int D>
void ImplicitMorris<D>::assemble(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt) {
  dt_ = dt;
  adami_ = m.wall_model == WallModel::adami_2012;
  number_unknowns(p);
  const int T = parallel_pair_loop(static_cast<std::int64_t>(row_particle_.size())) ? thread_count() : 1;
  std::visit(
      [&](auto shape) {
        using Shape = decltype(shape);
        assemble_walls<Shape>(p, list, m, T);
        RowBuffers rows(static_cast<std::size_t>(T)), wall_rows(static_cast<std::size_t>(T));
        std::vector<int> row_count(row_particle_.size(), 0), wall_row_count(row_particle_.size(), 0);
        assemble_rows<Shape>(p, list, m, dt, T, rows, row_count, wall_rows, wall_row_count);
        sparse_rows::set_matrix(A_, rows, row_count, T, column_particle_.size());
        sparse_rows::set_matrix(B_, wall_rows, wall_row_count, T, halo_walls_.count());
      },
      m.kernel);
}

// One unknown (row) per real fluid particle, one wall slot per real boundary particle.
template <int D>
void ImplicitMorris<D>::number_unknowns(const ParticleSet<D>& p) {
  sparse_rows::FluidAndWalls u;
  u.number(p);
  row_particle_ = std::move(u.row_particle);
  wall_particle_ = std::move(u.wall_particle);
  row_of_ = std::move(u.row_of);
  wall_of_ = std::move(u.wall_of);
  ghost_particle_ = std::move(u.ghost_particle);
  column_particle_ = std::move(u.column_particle);
  halo_walls_.number(p, wall_of_);  // Adami walls across ranks: the halo's, columns of B_
}

template <int D>
template <class Shape>
void ImplicitMorris<D>::assemble_walls(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, int T) {
  const Kernel<Shape, D> W(m.h);
  const double eta2 = m.viscosity_eta2 * m.h * m.h;
  const std::size_t n_walls = wall_particle_.size();
  // Pass 1, walls: the fluid each sees, with the Adami weights c_wf of the no-slip extrapolation
  // and the coefficients g_wf = m_f k_wf (times beta on dynamic walls) of the reaction.
  std::vector<std::vector<WallEntry>> wall_buf(static_cast<std::size_t>(T));
  std::vector<std::int64_t> wall_count(n_walls, 0);
#pragma omp parallel for schedule(static, 1) num_threads(T) if (T > 1)
  for (int t = 0; t < T; ++t) {
    auto& buf = wall_buf[static_cast<std::size_t>(t)];
    buf.clear();
    const auto [b, e] = chunk(n_walls, t, T);
    for (std::size_t k = b; k < e; ++k) {
      const std::size_t w = wall_particle_[k];
      const std::size_t first = buf.size();
      const double inv_rho_w = 1.0 / p.density[w];
      double sum_w = 0.0;
      list.for_each_neighbour(p, w, W.radius(), [&](std::uint32_t f, const Vec<D>& r, double r2) {
        if (!p.is_fluid(f)) return;
        const double rr = std::sqrt(r2);
        const double wf = W.value(rr);
        const double r_dot_gradW = r.dot(W.gradient_factor(rr) * r);
        double g = -p.mass[f] * morris_coefficient(p.viscosity[w], p.viscosity[f], inv_rho_w / p.density[f],
                                                   r_dot_gradW, 1.0 / (r2 + eta2));
        if (!adami_) {  // r = x_w - x_f: the fluid's distance from the wall surface is -r . n - depth
          const double d_fluid = -r.dot(p.wall_normal[w]) - p.wall_distance[w];
          g *= morris_noslip_beta(d_fluid, p.wall_distance[w], m.noslip_beta_max);
        }
        sum_w += wf;
        buf.push_back({row_of_[source_of(p, f)], wf, g});
      });
      for (std::size_t q = first; q < buf.size(); ++q) buf[q].c = sum_w > 0.0 ? buf[q].c / sum_w : 0.0;
      wall_count[k] = static_cast<std::int64_t>(buf.size() - first);
    }
  }
  sparse_rows::concatenate(wall_buf, wall_count, T, wall_start_, wall_entries_);
}

template <int D>
template <class Shape>
void ImplicitMorris<D>::assemble_rows(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt,
                                      int T, RowBuffers& row_buf, std::vector<int>& row_count, RowBuffers& wall_buf,
                                      std::vector<int>& wall_count) {
  const Kernel<Shape, D> W(m.h);
  const double eta2 = m.viscosity_eta2 * m.h * m.h;
  const std::size_t n_rows = row_particle_.size();
  // Pass 2, fluid rows: A_ii = m_i (1 + dt sum_j k_ij), A_ij = -dt m_i k_ij, Adami fill-in.
  wall_rhs_.setZero(static_cast<Eigen::Index>(n_rows), D);
#pragma omp parallel for schedule(static, 1) num_threads(T) if (T > 1)
  for (int t = 0; t < T; ++t) {
    auto& buf = row_buf[static_cast<std::size_t>(t)];
    auto& wbuf = wall_buf[static_cast<std::size_t>(t)];
    buf.clear();
    wbuf.clear();
    RowAccumulator row(column_particle_.size()), wall_row(halo_walls_.count());
    const auto [b, e] = chunk(n_rows, t, T);
    for (std::size_t q = b; q < e; ++q) {
      const std::size_t i = row_particle_[q];
      const double m_i = p.mass[i], inv_rho_i = 1.0 / p.density[i], mu_i = p.viscosity[i];
      double diag = 0.0;
      Vec<D> rhs = Vec<D>::Zero();
      list.for_each_neighbour(p, i, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
        if (j == i) return;
        const double rr = std::sqrt(r2);
        const double r_dot_gradW = r.dot(W.gradient_factor(rr) * r);
        const double k = -p.mass[j] * morris_coefficient(mu_i, p.viscosity[j], inv_rho_i / p.density[j], r_dot_gradW,
                                                         1.0 / (r2 + eta2));
        if (p.is_fluid(j)) {
          diag += k;
          row.add(row_of_[source_of(p, j)], -k);
          return;
        }
        if (!adami_) {
          const std::size_t w = source_of(p, j);
          const double d_fluid = r.dot(p.wall_normal[j]) - p.wall_distance[j];
          const double kb = k * morris_noslip_beta(d_fluid, p.wall_distance[w], m.noslip_beta_max);
          diag += kb;
          rhs += kb * p.velocity[j];
          return;
        }
        // Adami: -k (v_i - 2 v_w + sum_f c_wf v_f)
        diag += k;
        rhs += (2.0 * k) * p.velocity[j];
        const std::size_t src = source_of(p, j);
        if (src >= p.n_real) {  // a halo wall: its sum_f c_wf v_f is its owner's (halo_walls.hpp)
          wall_row.add(wall_of_[src], k);
          return;
        }
        const auto slot = static_cast<std::size_t>(wall_of_[src]);
        for (auto s = wall_start_[slot]; s < wall_start_[slot + 1]; ++s) {
          const WallEntry& we = wall_entries_[static_cast<std::size_t>(s)];
          row.add(we.row, k * we.c);
        }
      });
      row.add(static_cast<int>(q), 1.0 / dt + diag);
      const std::size_t before = buf.size();
      row.emit([&](int col, double v) { buf.emplace_back(col, dt * m_i * v); });
      row_count[q] = static_cast<int>(buf.size() - before);
      const std::size_t wall_before = wbuf.size();
      wall_row.emit([&](int col, double v) { wbuf.emplace_back(col, dt * m_i * v); });
      wall_count[q] = static_cast<int>(wbuf.size() - wall_before);
      for (int a = 0; a < D; ++a) wall_rhs_(static_cast<Eigen::Index>(q), a) = dt * m_i * rhs[a];
    }
  }
}

template <int D>
ImplicitSolveStats ImplicitMorris<D>::solve(ParticleSet<D>& p, double tolerance, int max_iterations,
                                            RankExchange<D>* ranks) {
  const auto n = static_cast<Eigen::Index>(row_particle_.size());
  ImplicitSolveStats stats;
  if (n == 0 && !ranks) return stats;
  Eigen::Matrix<double, Eigen::Dynamic, D> b(n, D), x0(n, D);
  for (Eigen::Index q = 0; q < n; ++q) {
    const std::size_t i = row_particle_[static_cast<std::size_t>(q)];
    for (int a = 0; a < D; ++a) {
      b(q, a) = p.mass[i] * p.velocity[i][a] + wall_rhs_(q, a);
      x0(q, a) = p.velocity[i][a] + dt_ * p.viscous_acceleration[i][a];
    }
  }
  // The tolerance is relative to the largest component's right-hand side, so that a component
  // that is nearly zero (the cross-flow of a channel) is not chased down to round-off.
  double b_max = 0.0;
  for (int a = 0; a < D; ++a) b_max = std::max(b_max, b.col(a).norm());
  Eigen::Matrix<double, Eigen::Dynamic, D> x(n, D);
  x = x0;
  if (!adami_) {
    stats = solve_in_lockstep(p, b, x, tolerance, max_iterations, ranks);
  } else if (ranks) {
    stats = solve_adami_across_ranks(p, b, x, tolerance, max_iterations, *ranks);
  } else {
    Eigen::BiCGSTAB<Matrix> solver;
    solver.compute(A_);
    solver.setMaxIterations(max_iterations);
    for (int a = 0; a < D; ++a) {
      const double b_norm = b.col(a).norm();
      if (b_norm == 0.0) {
        x.col(a).setZero();
        continue;
      }
      solver.setTolerance(tolerance * b_max / b_norm);
      x.col(a) = solver.solveWithGuess(b.col(a), x0.col(a));
      stats.iterations = std::max(stats.iterations, static_cast<int>(solver.iterations()));
      stats.residual = std::max(stats.residual, solver.error() * b_norm / b_max);
      if (solver.info() != Eigen::Success || !std::isfinite(solver.error())) stats.converged = false;
    }
  }
  for (Eigen::Index q = 0; q < n; ++q) {
    const std::size_t i = row_particle_[static_cast<std::size_t>(q)];
    const Vec<D> v_new = x.row(q).transpose();
    p.viscous_acceleration[i] = (v_new - p.velocity[i]) / dt_;
    p.velocity[i] = v_new;
  }
  return stats;
}

// The ghost rows of v (past the n rows) from their owners: the rows written at their particles,
// the halo exchanged, the ghosts read at theirs.
template <int D>
template <class Rows>
void ImplicitMorris<D>::exchange_ghosts(ParticleSet<D>& p, Rows& v, RankExchange<D>& ranks) {
  const std::size_t n = row_particle_.size();
  auto& s = ghost_scratch_.data();
  s.resize(p.n_total);
  for (std::size_t q = 0; q < n; ++q) s[row_particle_[q]] = v.row(static_cast<Eigen::Index>(q)).transpose();
  ranks.refresh_halo(p, ghost_scratch_);
  for (std::size_t g = 0; g < ghost_particle_.size(); ++g)
    v.row(static_cast<Eigen::Index>(n + g)) = s[ghost_particle_[g]].transpose();
}

// out = A in, row by row (each row by one thread, in column order: the bits do not depend on the
// thread count), the D directions of a row at once: one pass over the matrix for all of them.
template <int D>
void ImplicitMorris<D>::multiply_rows(const RowBlock& in, RowBlock& out) const {
  const auto rows = static_cast<std::int64_t>(row_particle_.size());
  out.resize(rows, D);
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  const double* value = A_.valuePtr();
#pragma omp parallel for schedule(static) if (parallel_pair_loop(rows))
  for (std::int64_t q = 0; q < rows; ++q) {
    Eigen::Matrix<double, 1, D> acc = Eigen::Matrix<double, 1, D>::Zero();
    for (int k = outer[q]; k < outer[q + 1]; ++k) acc += value[k] * in.row(inner[k]);
    out.row(q) = acc;
  }
}

// Conjugate gradient with the Jacobi preconditioner, the D components in lockstep: one product of
// the matrix with the D search directions per iteration (and across ranks one exchange of their
// ghosts and one reduction of each dot product for all of them); a component stops where its
// residual is under tolerance x the largest component's |b|. A is symmetric positive definite
// (dynamic walls). One process (ranks null) takes it too, instead of Eigen's CG per component: the
// immersed-cell stenosis's viscosity stage 3.59 -> 2.94 s a simulated ms on one thread, 5.31 ->
// 5.16 s on two (the same solution to the tolerance; the iterations counted are the products,
// one more than Eigen reports).
template <int D>
ImplicitSolveStats ImplicitMorris<D>::solve_in_lockstep(ParticleSet<D>& p, const Block& b, Block& x, double tolerance,
                                                        int max_iterations, RankExchange<D>* ranks) {
  const auto sum = [&](double* v, int k) { return ranks ? ranks->sum(v, k) : void(); };
  const auto n = static_cast<Eigen::Index>(row_particle_.size());
  const auto cols = static_cast<Eigen::Index>(row_particle_.size() + ghost_particle_.size());
  ImplicitSolveStats stats;
  const Eigen::VectorXd inv_diag = A_.diagonal().cwiseInverse();
  Block xg(cols, D);
  RowBlock d(cols, D);  // row-major: the product reads the matrix once for the D directions
  xg.topRows(n) = x;
  if (ranks) exchange_ghosts(p, xg, *ranks);
  Block r = b - A_ * xg;
  Block z = inv_diag.asDiagonal() * r;
  d.topRows(n) = z;
  double sums[3 * D];
  for (int a = 0; a < D; ++a) {
    sums[a] = r.col(a).dot(z.col(a));
    sums[D + a] = b.col(a).squaredNorm();
    sums[2 * D + a] = r.col(a).squaredNorm();
  }
  sum(sums, 3 * D);
  double rz[D], b_max = 0.0;
  bool active[D];
  for (int a = 0; a < D; ++a) b_max = std::max(b_max, std::sqrt(sums[D + a]));
  if (b_max == 0.0) {  // at rest between resting walls
    x.setZero();
    return stats;
  }
  const double goal = tolerance * b_max;
  int running = 0;
  double residual = 0.0;
  for (int a = 0; a < D; ++a) {
    rz[a] = sums[a];
    active[a] = std::sqrt(sums[2 * D + a]) > goal;
    running += active[a] ? 1 : 0;
    residual = std::max(residual, std::sqrt(sums[2 * D + a]) / b_max);
  }
  int it = 0;
  RowBlock Ad(n, D);
  while (running > 0 && it < max_iterations) {
    ++it;
    if (ranks) exchange_ghosts(p, d, *ranks);
    multiply_rows(d, Ad);
    double dAd[D];
    for (int a = 0; a < D; ++a) dAd[a] = d.col(a).head(n).dot(Ad.col(a));
    sum(dAd, D);
    for (int a = 0; a < D; ++a) {
      if (!active[a]) continue;
      const double alpha = rz[a] / dAd[a];
      x.col(a) += alpha * d.col(a).head(n);
      r.col(a) -= alpha * Ad.col(a);
    }
    z = inv_diag.asDiagonal() * r;
    for (int a = 0; a < D; ++a) {
      sums[a] = r.col(a).dot(z.col(a));
      sums[D + a] = r.col(a).squaredNorm();
    }
    sum(sums, 2 * D);
    running = 0;
    residual = 0.0;
    for (int a = 0; a < D; ++a) {
      const double res = std::sqrt(sums[D + a]);
      residual = std::max(residual, res / b_max);
      if (!active[a]) continue;
      if (res <= goal) {
        active[a] = false;
        continue;
      }
      const double beta = sums[a] / rz[a];
      rz[a] = sums[a];
      d.col(a).head(n) = z.col(a) + beta * d.col(a).head(n);
      ++running;
    }
  }
  stats.iterations = it;
  stats.residual = residual;
  stats.converged = running == 0 && std::isfinite(residual);
  return stats;
}

// Adami walls across ranks: the matrix is not symmetric; one BiCGSTAB over the ranks per velocity
// component (bicgstab_van_der_vorst_1992.hpp, the steps of the one-process Eigen solve), each
// product exchanging the fluid ghosts and the halo walls' sum_f c_wf v_f (halo_walls.hpp); a
// component stops where its residual is under tolerance x the largest component's |b|.
template <int D>
ImplicitSolveStats ImplicitMorris<D>::solve_adami_across_ranks(ParticleSet<D>& p, const Block& b, Block& x,
                                                               double tolerance, int max_iterations,
                                                               RankExchange<D>& ranks) {
  const auto n = static_cast<Eigen::Index>(row_particle_.size());
  ImplicitSolveStats stats;
  double norms[D];
  for (int a = 0; a < D; ++a) norms[a] = b.col(a).squaredNorm();
  ranks.sum(norms, D);
  double b_max = 0.0;
  for (int a = 0; a < D; ++a) b_max = std::max(b_max, std::sqrt(norms[a]));
  if (b_max == 0.0) {
    x.setZero();
    return stats;
  }
  Eigen::VectorXd inv_diag(n);
  for (Eigen::Index q = 0; q < n; ++q) inv_diag[q] = 1.0 / A_.coeff(q, q);
  const auto apply = [&](const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    halo_walls_.apply(p, ranks, A_, B_, column_particle_, wall_particle_, wall_start_, wall_entries_, y, out);
  };
  const auto sum = [&](double* v, int k) { ranks.sum(v, k); };
  for (int a = 0; a < D; ++a) {
    if (norms[a] == 0.0) {
      x.col(a).setZero();
      continue;
    }
    Eigen::VectorXd xa = x.col(a);
    const auto jacobi = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = inv_diag.cwiseProduct(r); };
    const auto r = bicgstab_van_der_vorst_1992(apply, jacobi, b.col(a), xa, tolerance * b_max, max_iterations, sum);
    x.col(a) = xa;
    stats.iterations = std::max(stats.iterations, r.iterations);
    stats.residual = std::max(stats.residual, r.residual / b_max);
    if (!r.converged) stats.converged = false;
  }
  return stats;
}

template <int D>
std::vector<Vec<D>> ImplicitMorris<D>::acceleration(const ParticleSet<D>& p) const {
  if (B_.nonZeros() > 0)  // the halo walls' share needs an exchange: isph, its only user, takes dynamic walls
    throw std::logic_error("ImplicitMorris::acceleration across ranks with Adami walls");
  const auto n = static_cast<Eigen::Index>(row_particle_.size());
  // Across ranks the columns go on over the halo's fluid (their velocities: the last refresh's).
  Eigen::Matrix<double, Eigen::Dynamic, D> v(n + static_cast<Eigen::Index>(ghost_particle_.size()), D);
  for (Eigen::Index q = 0; q < n; ++q) v.row(q) = p.velocity[row_particle_[static_cast<std::size_t>(q)]].transpose();
  for (std::size_t g = 0; g < ghost_particle_.size(); ++g)
    v.row(n + static_cast<Eigen::Index>(g)) = p.velocity[ghost_particle_[g]].transpose();
  const Eigen::Matrix<double, Eigen::Dynamic, D> Av = A_ * v;
  std::vector<Vec<D>> a(static_cast<std::size_t>(n));
  for (Eigen::Index q = 0; q < n; ++q) {
    const double m_i = p.mass[row_particle_[static_cast<std::size_t>(q)]];
    a[static_cast<std::size_t>(q)] = -(Av.row(q) - m_i * v.row(q) - wall_rhs_.row(q)).transpose() / (dt_ * m_i);
  }
  return a;
}

template <int D>
void ImplicitMorris<D>::wall_reaction(ParticleSet<D>& p) const {
  const auto n_walls = static_cast<std::int64_t>(wall_particle_.size());
#pragma omp parallel for schedule(static) if (parallel_light_loop(n_walls))
  for (std::int64_t k = 0; k < n_walls; ++k) {
    const std::size_t w = wall_particle_[static_cast<std::size_t>(k)];
    const auto b = static_cast<std::size_t>(wall_start_[static_cast<std::size_t>(k)]);
    const auto e = static_cast<std::size_t>(wall_start_[static_cast<std::size_t>(k) + 1]);
    auto v_of = [&](std::size_t s) -> const Vec<D>& {  // a row's particle, or a ghost's (across ranks)
      return p.velocity[column_particle_[static_cast<std::size_t>(wall_entries_[s].row)]];
    };
    Vec<D> v_wall = p.velocity[w];
    if (adami_ && e > b) {  // the no-slip velocity the fluid saw: 2 v_w - sum_f c_wf v_f
      Vec<D> mean = Vec<D>::Zero();
      for (std::size_t s = b; s < e; ++s) mean += wall_entries_[s].c * v_of(s);
      v_wall = 2.0 * v_wall - mean;
    }
    Vec<D> acc = Vec<D>::Zero();
    for (std::size_t s = b; s < e; ++s) acc += wall_entries_[s].g * (v_of(s) - v_wall);
    p.viscous_acceleration[w] = acc;
  }
}

template class ImplicitMorris<2>;
template class ImplicitMorris<3>;

}  // namespace hemosph::fluid::viscosity

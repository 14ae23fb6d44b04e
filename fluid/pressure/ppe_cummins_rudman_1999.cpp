// SPDX-License-Identifier: MIT
#include "fluid/pressure/ppe_cummins_rudman_1999.hpp"

#include <algorithm>
#include <cmath>

#include "fluid/bicgstab_van_der_vorst_1992.hpp"
#include "fluid/deflation_nicolaides_1987.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/parallel.hpp"

namespace hemosph::fluid::pressure {
namespace {

using sparse_rows::chunk;
using sparse_rows::RowAccumulator;

template <int D>
std::size_t source_of(const ParticleSet<D>& p, std::uint32_t j) {
  return j < p.n_real ? j : p.image_source[j - p.n_real];
}

// The diagonal's relative raise that fixes the constant of a closed domain's pressure.
constexpr double kNullSpaceShift = 1e-10;

}  // namespace

template <int D>
void PressurePoisson<D>::assemble(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt, double t,
                                  RankExchange<D>* ranks) {
  sparse_rows::FluidAndWalls u;
  u.number(p);
  row_particle_ = std::move(u.row_particle);
  wall_particle_ = std::move(u.wall_particle);
  row_of_ = std::move(u.row_of);
  wall_of_ = std::move(u.wall_of);
  column_particle_ = std::move(u.column_particle);
  halo_walls_.number(p, wall_of_);  // the halo's walls: the last columns of W_
  const int T = parallel_pair_loop(static_cast<std::int64_t>(row_particle_.size())) ? sparse_rows::thread_count() : 1;
  std::visit(
      [&](auto shape) {
        using Shape = decltype(shape);
        assemble_walls<Shape>(p, list, m, t, T);
        ghost_wall_offset_.assign(halo_walls_.count(), 0.0);
        if (ranks)  // the halo's walls' offsets from their owners
          ghost_wall_offset_ =
              halo_walls_.from_owners(p, *ranks, wall_particle_, [&](std::size_t k) { return wall_offset_[k]; });
        sparse_rows::RowBuffers rows(static_cast<std::size_t>(T)), wall_rows(static_cast<std::size_t>(T));
        std::vector<int> row_count(row_particle_.size(), 0), wall_row_count(row_particle_.size(), 0);
        assemble_rows<Shape>(p, list, m, dt, T, rows, row_count, wall_rows, wall_row_count);
        sparse_rows::set_matrix(A_, rows, row_count, T, column_particle_.size());
        sparse_rows::set_matrix(W_, wall_rows, wall_row_count, T, wall_particle_.size() + halo_walls_.count());
      },
      m.kernel);
  if (ranks) reduce_stats(*ranks);
}

// Walls: the fluid each sees, its Adami weights, and the offset r_w of the wall's increment,
// r_w = sum_f c_wf p^n_f + (g - a_w) . sum_f c_wf rho_f (x_w - x_f) - p^n_w.
template <int D>
template <class Shape>
void PressurePoisson<D>::assemble_walls(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double t,
                                        int T) {
  const Kernel<Shape, D> W(m.h);
  const Vec<D> body = m.body_acceleration(t);  // walls do not accelerate (as in boundary/adami_2012.hpp)
  const std::size_t n_walls = wall_particle_.size();
  std::vector<std::vector<WallEntry>> wall_buf(static_cast<std::size_t>(T));
  std::vector<std::int64_t> wall_count(n_walls, 0);
  wall_offset_.assign(n_walls, 0.0);
#pragma omp parallel for schedule(static, 1) num_threads(T) if (T > 1)
  for (int th = 0; th < T; ++th) {
    auto& buf = wall_buf[static_cast<std::size_t>(th)];
    buf.clear();
    const auto [b, e] = chunk(n_walls, th, T);
    for (std::size_t k = b; k < e; ++k) {
      const std::size_t w = wall_particle_[k];
      const std::size_t first = buf.size();
      double sum_w = 0.0, sum_p = 0.0;
      Vec<D> sum_rho_r = Vec<D>::Zero();
      list.for_each_neighbour(p, w, W.radius(), [&](std::uint32_t f, const Vec<D>& r, double r2) {
        if (!p.is_fluid(f)) return;
        const double wf = W.value(std::sqrt(r2));
        sum_w += wf;
        sum_p += wf * p.pressure[f];
        sum_rho_r += (wf * p.density[f]) * r;  // r = x_w - x_f
        buf.push_back({row_of_[source_of(p, f)], wf});
      });
      if (sum_w > 0.0) {
        for (std::size_t q = first; q < buf.size(); ++q) buf[q].c /= sum_w;
        wall_offset_[k] = (sum_p + body.dot(sum_rho_r)) / sum_w - p.pressure[w];
      }
      wall_count[k] = static_cast<std::int64_t>(buf.size() - first);
    }
  }
  sparse_rows::concatenate(wall_buf, wall_count, T, wall_start_, wall_entries_);
}

// Fluid rows, multiplied by m_i dt: A_ii = dt m_i sum_j k_ij, A_ij = -dt m_i k_ij (fluid j), W_iw =
// -dt m_i k_iw (a wall w: its increment sum_f c_wf dp_f + r_w is applied as a factor, not spread
// over its fluid), b_i = -m_i div(v*)_i + dt m_i sum_w k_iw r_w, with
// k_ij = -m_j 8 / (rho_i + rho_j)^2 r . grad W / (r^2 + eta^2) >= 0. The diagonal of the whole
// operator, A_ii + sum_w W_iw c_wi, is kept for the preconditioner.
template <int D>
template <class Shape>
void PressurePoisson<D>::assemble_rows(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt,
                                       int T, sparse_rows::RowBuffers& row_buf, std::vector<int>& row_count,
                                       sparse_rows::RowBuffers& wall_buf, std::vector<int>& wall_count) {
  const Kernel<Shape, D> W(m.h);
  const double eta2 = m.viscosity_eta2 * m.h * m.h;
  const std::size_t n_rows = row_particle_.size();
  b_.setZero(static_cast<Eigen::Index>(n_rows));
  diagonal_.setZero(static_cast<Eigen::Index>(n_rows));
  std::vector<double> div_dt(n_rows, 0.0), rho_err(n_rows, 0.0), scale(n_rows, 0.0);
  support_gradient_.assign(n_rows, Vec<D>::Zero());
#pragma omp parallel for schedule(static, 1) num_threads(T) if (T > 1)
  for (int th = 0; th < T; ++th) {
    auto& buf = row_buf[static_cast<std::size_t>(th)];
    auto& wbuf = wall_buf[static_cast<std::size_t>(th)];
    buf.clear();
    wbuf.clear();
    const std::size_t n_walls = wall_particle_.size();
    RowAccumulator row(column_particle_.size()), wall_row(n_walls + halo_walls_.count());
    const auto [b, e] = chunk(n_rows, th, T);
    for (std::size_t q = b; q < e; ++q) {
      const std::size_t i = row_particle_[q];
      const double m_i = p.mass[i], rho_i = p.density[i];
      const Vec<D> v_i = p.velocity[i];
      double diag = 0.0, rhs = 0.0, flux = 0.0;  // flux = -rho_i div(v)_i
      double wall_diag = 0.0;                    // sum_w -k_iw c_wi: the walls' share of the diagonal
      double rho_sum = m_i * W.value(0.0);
      list.for_each_neighbour(p, i, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
        if (j == i) return;
        const double rr = std::sqrt(r2);
        const Vec<D> gradW = W.gradient_factor(rr) * r;
        const double r_dot_gradW = r.dot(gradW);
        const double sum_rho = rho_i + p.density[j];
        const double k = -p.mass[j] * 8.0 / (sum_rho * sum_rho) * r_dot_gradW / (r2 + eta2);
        rho_sum += p.mass[j] * W.value(rr);
        support_gradient_[q] += (p.mass[j] / p.density[j]) * gradW;
        diag += k;
        // Velocities from the source particle: an image's copy is the state before this step's update.
        const std::size_t src = source_of(p, j);
        if (p.is_fluid(j)) {
          flux += p.mass[j] * (v_i - p.velocity[src]).dot(gradW);
          row.add(row_of_[src], -k);
          return;
        }
        flux += p.mass[j] * (v_i - p.motion(src)).dot(gradW);  // the wall's own motion
        if (src >= p.n_real) {                                 // a halo wall: its increment is its owner's
          const int g = wall_of_[src];
          rhs += k * ghost_wall_offset_[static_cast<std::size_t>(g)];
          wall_row.add(static_cast<int>(n_walls) + g, -k);
          return;
        }
        const auto slot = static_cast<std::size_t>(wall_of_[src]);
        rhs += k * wall_offset_[slot];
        wall_row.add(static_cast<int>(slot), -k);
        for (auto s = wall_start_[slot]; s < wall_start_[slot + 1]; ++s) {
          const WallEntry& we = wall_entries_[static_cast<std::size_t>(s)];
          if (we.row == static_cast<int>(q)) wall_diag -= k * we.c;
        }
      });
      diagonal_[static_cast<Eigen::Index>(q)] = dt * m_i * (diag * (1.0 + kNullSpaceShift) + wall_diag);
      row.add(static_cast<int>(q), diag * (1.0 + kNullSpaceShift));
      const std::size_t before = buf.size();
      row.emit([&](int col, double v) { buf.emplace_back(col, dt * m_i * v); });
      row_count[q] = static_cast<int>(buf.size() - before);
      const std::size_t wall_before = wbuf.size();
      wall_row.emit([&](int col, double v) { wbuf.emplace_back(col, dt * m_i * v); });
      wall_count[q] = static_cast<int>(wbuf.size() - wall_before);
      // div(v*) = -flux / rho_i; the row: dt m_i sum k (p_i - p_j) = -m_i div(v*)
      b_[static_cast<Eigen::Index>(q)] = m_i * flux / rho_i + dt * m_i * rhs;
      // Density relaxation (Model::pressure_density_relaxation): ask div(v) = gamma (rho_sum/rho0 - 1)/dt.
      if (m.pressure_density_relaxation > 0.0)
        b_[static_cast<Eigen::Index>(q)] += m_i * m.pressure_density_relaxation * (rho_sum / m.rho0 - 1.0) / dt;
      div_dt[q] = std::abs(flux / rho_i) * dt;
      scale[q] = m_i * v_i.norm() / m.h;  // the row's b for a velocity varying by all of itself over h
      rho_err[q] = std::abs(rho_sum / m.rho0 - 1.0);
    }
  }
  set_stats(div_dt, rho_err, scale);
}

// This rank's reported errors and the scale of b from the rows' (reduce_stats adds the ranks').
template <int D>
void PressurePoisson<D>::set_stats(const std::vector<double>& div_dt, const std::vector<double>& rho_err,
                                   const std::vector<double>& scale) {
  const std::size_t n_rows = div_dt.size();
  stats_ = PressureSolveStats{};
  double sum_err = 0.0, scale2 = 0.0;
  for (std::size_t q = 0; q < n_rows; ++q) {
    scale2 += scale[q] * scale[q];
    stats_.divergence_dt = std::max(stats_.divergence_dt, div_dt[q]);
    stats_.density_error_max = std::max(stats_.density_error_max, rho_err[q]);
    sum_err += rho_err[q];
  }
  stats_.density_error_mean = n_rows ? sum_err / static_cast<double>(n_rows) : 0.0;
  b_scale_ = std::sqrt(scale2);
}

template <int D>
void PressurePoisson<D>::reduce_stats(RankExchange<D>& ranks) {
  const auto n = static_cast<double>(row_particle_.size());
  double top[2] = {stats_.divergence_dt, stats_.density_error_max};
  double sums[3] = {stats_.density_error_mean * n, n, b_scale_ * b_scale_};
  ranks.max(top, 2);
  ranks.sum(sums, 3);
  stats_.divergence_dt = top[0];
  stats_.density_error_max = top[1];
  stats_.density_error_mean = sums[1] > 0.0 ? sums[0] / sums[1] : 0.0;
  b_scale_ = std::sqrt(sums[2]);
}

template <int D>
typename PressurePoisson<D>::Matrix PressurePoisson<D>::matrix() const {
  // The extrapolation C (own walls x fluid columns) from the walls' entries, then A + W C.
  std::vector<Eigen::Triplet<double>> c;
  c.reserve(wall_entries_.size());
  for (std::size_t k = 0; k < wall_particle_.size(); ++k)
    for (auto s = wall_start_[k]; s < wall_start_[k + 1]; ++s)
      c.emplace_back(static_cast<int>(k), wall_entries_[static_cast<std::size_t>(s)].row,
                     wall_entries_[static_cast<std::size_t>(s)].c);
  Matrix C(static_cast<Eigen::Index>(wall_particle_.size()), A_.cols());
  C.setFromTriplets(c.begin(), c.end());
  const Matrix own_walls = W_.leftCols(static_cast<Eigen::Index>(wall_particle_.size()));
  return A_ + Matrix(own_walls * C);
}

template <int D>
PressureSolveStats PressurePoisson<D>::solve(ParticleSet<D>& p, double tolerance, int max_iterations,
                                             RankExchange<D>* ranks) {
  const auto n = static_cast<Eigen::Index>(row_particle_.size());
  // The tolerance is relative to the larger of |b| and the b of a velocity field that varies by its
  // whole magnitude over h, so that a flow with no divergence to remove (a straight channel) is not
  // chased down to round-off: the divergence left is below tolerance |v|/h either way.
  const double b_norm = ranks ? std::sqrt(ranks->sum(b_.squaredNorm())) : b_.norm();
  const double b_ref = std::max(b_norm, b_scale_);
  // From dp = 0. The last step's increment as the guess took 3.3 iterations a step against 11.7 on
  // the immersed-cell stenosis, but where the tolerance is loose it is accepted as it stands and the
  // pressure drifts by it step after step (the 75 % stenosis at 1e-3: flow drift 1.7 %).
  x_.setZero(n);
  if (b_norm <= tolerance * b_ref || b_norm == 0.0) return stats_;
  const auto apply = [&](const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    halo_walls_.apply_factored(p, ranks, A_, W_, column_particle_, wall_particle_, wall_start_, wall_entries_, y, out);
  };
  auto sum = [&](double* v, int k) {
    if (ranks) ranks->sum(v, k);
  };
  const ConstantModeDeflation<decltype(sum)> precondition(apply, diagonal_.cwiseInverse(), sum);
  const auto r = bicgstab_van_der_vorst_1992(apply, precondition, b_, x_, tolerance * b_ref, max_iterations, sum);
  stats_.iterations = r.iterations;
  stats_.residual = r.residual / b_ref;
  stats_.converged = r.converged;
  return stats_;
}

template <int D>
void PressurePoisson<D>::project(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt,
                                 RankExchange<D>* ranks) {
  std::visit([&](auto shape) { apply_gradient<decltype(shape)>(p, list, m, dt, ranks); }, m.kernel);
}

// dp of every particle: the fluid's solution less the mean of p^{n+1} (the constant a closed domain
// leaves free is held at zero), the walls' extrapolation, the halo's and the images' from their sources.
template <int D>
void PressurePoisson<D>::set_increments(ParticleSet<D>& p, RankExchange<D>* ranks) {
  const std::size_t n_rows = row_particle_.size();
  double sums[2] = {0.0, 0.0};  // mass, mass-weighted pressure
  for (std::size_t q = 0; q < n_rows; ++q) {
    const std::size_t i = row_particle_[q];
    sums[0] += p.mass[i];
    sums[1] += p.mass[i] * (p.pressure[i] + x_[static_cast<Eigen::Index>(q)]);
  }
  if (ranks) ranks->sum(sums, 2);
  const double mean = sums[0] > 0.0 ? sums[1] / sums[0] : 0.0;
  auto& inc = increment_.data();
  inc.assign(p.n_total, 0.0);
  for (std::size_t q = 0; q < n_rows; ++q) inc[row_particle_[q]] = x_[static_cast<Eigen::Index>(q)] - mean;
  if (ranks) ranks->refresh_halo(p, increment_);  // the halo's fluid, which the own walls extrapolate from
  for (std::size_t k = 0; k < wall_particle_.size(); ++k) {
    const auto b = static_cast<std::size_t>(wall_start_[k]), e = static_cast<std::size_t>(wall_start_[k + 1]);
    if (b == e) continue;  // no fluid in reach: its pressure acts on nothing
    double dp = wall_offset_[k];
    for (std::size_t s = b; s < e; ++s)
      dp += wall_entries_[s].c * inc[column_particle_[static_cast<std::size_t>(wall_entries_[s].row)]];
    inc[wall_particle_[k]] = dp;
  }
  if (ranks) {
    p.refresh_images(increment_);  // the halo (its walls now) and the images from it
  } else {
    for (std::size_t k = p.n_real; k < p.n_total; ++k) inc[k] = inc[p.image_source[k - p.n_real]];
  }
}

template <int D>
template <class Shape>
void PressurePoisson<D>::apply_gradient(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt,
                                        RankExchange<D>* ranks) {
  const std::size_t n_rows = row_particle_.size();
  set_increments(p, ranks);

  // The difference form over the kernel pairs. A fluid particle: -1/rho_i sum_j V_j (dp_j - dp_i) grad_i W_ij.
  // A boundary particle w: the symmetric form, -sum_f m_f / (rho_f rho_w) (dp_w + dp_f) grad_w W_wf: the
  // reaction of its pairs' difference-form forces plus the fluid pairs' residual those pairs stand for
  // (see the momentum note below and the header).
  const Kernel<Shape, D> W(m.h);
  const auto n = static_cast<std::int64_t>(p.n_real);
  // The coupling ledger's fluid side (Model::track_boundary_force): the wall pairs in the symmetric
  // form, the opposite of what the walls take (pair_terms/boundary_ledger.hpp).
  const bool ledger = p.boundary_acceleration.active();
  choose_pair_schedule();
#pragma omp parallel for schedule(runtime) if (parallel_pair_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const bool fluid_i = p.is_fluid(i);
    const double dp_i = increment_[i];
    Vec<D> acc = Vec<D>::Zero(), from_walls = Vec<D>::Zero();
    list.for_each_neighbour(p, i, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
      if (j == i || (!fluid_i && !p.is_fluid(j))) return;
      const double V_j = p.mass[j] / p.density[j];
      const double c = fluid_i ? V_j * (increment_[j] - dp_i) : V_j * (dp_i + increment_[j]);
      const Vec<D> g = W.gradient_factor(std::sqrt(r2)) * r;
      acc -= c * g;
      if (ledger && fluid_i && !p.is_fluid(j)) from_walls -= (V_j * (dp_i + increment_[j])) * g;
    });
    acc /= p.density[i];
    p.acceleration[i] += acc;
    if (ledger && fluid_i) p.boundary_acceleration[i] += from_walls / p.density[i];
    if (fluid_i) p.velocity[i] += dt * acc;
  }
  // Momentum. The fluid pairs' difference-form forces of the step's pressure (p^n in the rates, dp
  // here) sum to 2 sum_i V_i p_i g_i, g_i = sum_{j fluid} V_j grad_i W_ij, not to zero. Where the
  // support is complete (walls included), g_i = -sum_w V_w grad_i W_iw, so that sum is what the walls'
  // pairs stand for: the walls take it in their symmetric-form reaction above (the pressure itself
  // pushing on a wall, p n A, which the difference form does not carry). What is left,
  // F = 2 sum_i V_i p_i c_i with c_i = sum_{all j} V_j grad_i W_ij (the disorder of the support), is
  // removed uniformly from the fluid: a uniform field has no divergence, so the projection is
  // untouched, and momentum is then conserved exactly. Measured without the two: the walls of the 75 %
  // stenosis carried 43 % of the driving force at steady state, and a periodic box at rest on
  // jittered particles drifted as a whole at up to 8e-4 m/s in 200 steps.
  double F[D + 1] = {};  // the residual force, then the fluid's mass
  for (std::size_t q = 0; q < n_rows; ++q) {
    const std::size_t i = row_particle_[q];
    const Vec<D> f = (2.0 * p.mass[i] / p.density[i] * (p.pressure[i] + increment_[i])) * support_gradient_[q];
    for (int a = 0; a < D; ++a) F[a] += f[a];
    F[D] += p.mass[i];
  }
  if (ranks) ranks->sum(F, D + 1);
  if (F[D] > 0.0) {
    const Vec<D> a = Eigen::Map<const Vec<D>>(F) / F[D];
    for (std::size_t q = 0; q < n_rows; ++q) {
      const std::size_t i = row_particle_[q];
      p.acceleration[i] -= a;
      p.velocity[i] -= dt * a;
    }
  }
  for (std::size_t i = 0; i < p.n_real; ++i) p.pressure[i] += increment_[i];
  p.refresh_images(p.pressure);
}

template class PressurePoisson<2>;
template class PressurePoisson<3>;

}  // namespace hemosph::fluid::pressure

// SPDX-License-Identifier: MIT
// Implicit (backward-Euler) laminar viscosity: the operator of Morris, Fox & Zhu (1997),
// dissertation Eq. 3-11, taken at the end of the (sub)step instead of its start,
//   m_i v_i + dt sum_j m_i k_ij (v_i - v_j) = m_i v*_i,
//   k_ij = -m_j (mu_i + mu_j) (r_ij . grad_i W_ij) / (rho_i rho_j (r_ij^2 + eta^2)) >= 0,
// where v* is the velocity the other forces give. It removes the explicit viscous limit
// dt <= 0.125 h^2 / nu, so that the step is bounded by the acoustic and force limits only, as in
// Weiler et al. (2018), "A physically consistent implicit viscosity solver for SPH fluids"
// (Comput. Graph. Forum 37(2)), who solve their own strain-rate discretisation by CG; the Morris
// operator is kept here so that explicit and implicit runs discretise the same equations.
//
// m_i k_ij is symmetric in i and j, so over fluid pairs the matrix M + dt L is symmetric positive
// definite and every column of L sums to zero (momentum is conserved). Walls:
//   dynamic boundary particles carry their prescribed velocity, with the no-slip factor beta of
//     Morris et al. (1997): diagonal and right-hand side only, the matrix stays SPD (conjugate
//     gradients, the D components in lockstep);
//   Adami et al. (2012) walls carry v~_w = 2 v_w - sum_f c_wf v_f, c_wf = W_wf / sum_f W_wf, which
//     is implicit in the fluid velocities: A_if += dt m_i k_iw c_wf. The matrix is then not
//     symmetric but strictly diagonally dominant (sum_f c_wf = 1); Eigen's BiCGSTAB solves it.
// The matrix is scalar (one row per fluid particle) and serves all D velocity components. Rows
// are gathered per particle, each thread over a contiguous range, so the result does not depend
// on the thread count. The solver uses it for an implicit midpoint (Crank-Nicolson) step, see
// Solver::advance; bodies take their share of the viscous force through wall_reaction().
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>

#include "fluid/decomposition/rank_exchange.hpp"
#include "fluid/halo_walls.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/particles.hpp"
#include "fluid/sparse_rows.hpp"

namespace hemosph::fluid::viscosity {

struct ImplicitSolveStats {
  int iterations = 0;     // Krylov iterations of the component that needed most
  double residual = 0.0;  // largest |A v - b| / max_d |b_d| over the components
  bool converged = true;
};

template <int D>
class ImplicitMorris {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

  // Builds A = M + dt L and the wall part of the right-hand side from the current evaluation:
  // neighbour lists current, density and images up to date.
  void assemble(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt);

  // Replaces the fluid velocities v* by the solution of A v = M v* + wall terms, warm-started from
  // v* + dt a_visc with the viscous acceleration of the previous solve (p.viscous_acceleration),
  // which it then updates.
  // Across ranks (`ranks` given): the rows are this rank's fluid, the columns also the halo's
  // (ghosts). Dynamic walls: a Jacobi-preconditioned conjugate gradient exchanges the ghosts of its
  // search direction every iteration and reduces its dot products over the ranks. Adami walls: a
  // halo wall's sum_f c_wf v_f is its owner's (halo_walls.hpp), one BiCGSTAB per component.
  ImplicitSolveStats solve(ParticleSet<D>& p, double tolerance, int max_iterations, RankExchange<D>* ranks = nullptr);

  // Sets each boundary particle's viscous_acceleration to the force per unit of its mass that the
  // fluid, at its current (solved) velocities, exerts on it through the operator: the reaction of
  // the wall terms (momentum balance with the fluid to the solver's tolerance).
  void wall_reaction(ParticleSet<D>& p) const;

  // The viscous acceleration of the assembled operator at the current fluid velocities,
  // -(A v - M v - wall terms) / (dt m_i), per row: the explicit half of a Crank-Nicolson step.
  std::vector<Vec<D>> acceleration(const ParticleSet<D>& p) const;

  const Matrix& matrix() const { return A_; }
  const std::vector<std::uint32_t>& rows() const { return row_particle_; }  // particle of each row
  bool symmetric() const { return !adami_; }

 private:
  struct WallEntry {
    int row;   // fluid unknown
    double c;  // Adami weight c_wf
    double g;  // m_f k_wf (times beta on dynamic walls): the reaction per unit wall mass
  };
  using RowBuffers = sparse_rows::RowBuffers;
  using Block = Eigen::Matrix<double, Eigen::Dynamic, D>;
  using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, D, Eigen::RowMajor>;
  ImplicitSolveStats solve_in_lockstep(ParticleSet<D>& p, const Block& b, Block& x, double tolerance,
                                       int max_iterations, RankExchange<D>* ranks);
  ImplicitSolveStats solve_adami_across_ranks(ParticleSet<D>& p, const Block& b, Block& x, double tolerance,
                                              int max_iterations, RankExchange<D>& ranks);
  template <class Rows>
  void exchange_ghosts(ParticleSet<D>& p, Rows& v, RankExchange<D>& ranks);
  void multiply_rows(const RowBlock& in, RowBlock& out) const;  // out = A in
  void number_unknowns(const ParticleSet<D>& p);
  // Pass 1, walls: the fluid each wall particle sees (the Adami weights and the reaction coefficients).
  template <class Shape>
  void assemble_walls(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, int threads);
  // Pass 2, fluid rows: each row's entries into the threads' buffers, and the walls' right-hand side.
  template <class Shape>
  void assemble_rows(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt, int threads,
                     RowBuffers& rows, std::vector<int>& row_count, RowBuffers& wall_rows,
                     std::vector<int>& wall_row_count);

  Matrix A_;
  Matrix B_;  // Adami walls across ranks: the rows' coupling to the halo's walls, dt m_i k_iw
  Eigen::Matrix<double, Eigen::Dynamic, D> wall_rhs_;  // dt m_i sum_w k_iw (beta or 2) v_w
  std::vector<std::uint32_t> row_particle_;
  std::vector<int> row_of_;                     // fluid row (or ghost column) of each particle, -1 for walls
  std::vector<std::uint32_t> ghost_particle_;   // across ranks: the halo particle of each ghost column
  std::vector<std::uint32_t> column_particle_;  // the particle of each column (rows, then ghosts)
  HaloWalls<D> halo_walls_;                     // Adami walls across ranks: the halo's walls
  Field<Vec<D>> ghost_scratch_{"implicit_ghosts", "m/s", 0};  // a vector's rows by particle, for the exchange
  std::vector<std::uint32_t> wall_particle_;                  // real boundary particles
  std::vector<int> wall_of_;                                  // wall slot of each real particle, -1 for fluid
  std::vector<std::int64_t> wall_start_;                      // CSR of the walls' fluid neighbours
  std::vector<WallEntry> wall_entries_;
  double dt_ = 0.0;
  bool adami_ = false;
};

}  // namespace hemosph::fluid::viscosity

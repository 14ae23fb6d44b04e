// SPDX-License-Identifier: MIT
// The pressure Poisson equation of incompressible SPH by projection (Cummins & Rudman 1999,
// J. Comput. Phys. 152:584-607; the Laplacian of Shao & Lo 2003, Adv. Water Resour. 26:787-800), in
// incremental form (Goda 1979; van Kan 1986): the increment dp that makes the intermediate velocity
// v* (every force, the last step's pressure p^n included) divergence-free,
//   div(grad(dp) / rho)_i = div(v*)_i / dt,      p^{n+1} = p^n + dp,
// with the SPH Laplacian (Shao & Lo 2003, their Eq. 14; dissertation Eq. 3-11 is the same form for
// the viscous term)
//   div(grad(p) / rho)_i = sum_j m_j 8 / (rho_i + rho_j)^2 (p_i - p_j) r_ij . grad_i W_ij / (r_ij^2 + eta^2)
// and the divergence div(v)_i = -1/rho_i sum_j m_j (v_i - v_j) . grad_i W_ij (Eq. 2-43 over rho);
// boundary particles enter with their own motion (position_rate), so a wall's normal velocity is the
// fluid's boundary condition. The pressure acts, here and in the rates (pair_terms/pressure_gradient),
// through the gradient in the difference form, exact for a constant pressure,
//   grad(p)_i / rho_i = 1/rho_i sum_j (m_j / rho_j) (p_j - p_i) grad_i W_ij,
// while each boundary particle feels the symmetric form (p_w + p_f), the reaction of its pairs plus
// the share of the fluid pairs' residual that its missing support stands for (the pressure itself
// pushing on the wall, which the difference form does not carry); what residual the disorder of
// the particles leaves is removed uniformly from the fluid (apply_gradient), so that momentum is
// conserved exactly and the walls carry the driving force at steady state (tested: the 75 %
// stenosis to 3e-5; with the plain reaction its walls carried 43 %). Variants measured and dropped:
//  - the symmetric form of Eq. 2-47, whose divergence differs from the Laplacian by
//    -2 p_i grad(sum_j V_j W_ij): on particles jittered by 0.1 dp repeated projections of a sine
//    mode grew 1.35x per step (tests/validation/test_isph.cpp); with the difference form they converge;
//  - the whole pressure per step instead of the increment: what each approximate projection leaves
//    of the wall-normal velocity is then never corrected, and the fluid crept into the 75 %
//    stenosis's walls (flow rate 19-23 % above the Stokes value, against 3.4 % incremental).
//
// Walls take the pressure of Adami, Hu & Adams (2012), their Eq. 27, extrapolated from the fluid,
//   p_w = sum_f c_wf p_f + (g - a_w) . sum_f c_wf rho_f (x_w - x_f),   c_wf = W_wf / sum_f W_wf,
// a Neumann condition consistent with the momentum equation, imposed on p^{n+1}. The unknowns are
// the fluid particles' increments; a wall's, sum_f c_wf dp_f + r_w, enters the fluid rows as a
// factor, A dp + W (C dp + r) (halo_walls.hpp, apply_factored): substituted, it would fill each row
// next to a wall with the fluid that its walls see, and gathering those products was the larger
// part of the assembly (the immersed-cell stenosis: 13.0 -> 11.6 s a simulated ms on one thread,
// bench_case_variants). The operator is not symmetric: BiCGSTAB
// (bicgstab_van_der_vorst_1992.hpp) solves it from dp = 0. A domain closed by walls and periodic
// sides fixes the pressure only up to a constant: the diagonal is raised by a relative 1e-10 (a
// compressibility far below any physical one) and the mean fluid pressure is held at zero (the
// difference form does not see the constant); wall pressures are relative to it. The
// preconditioner is the operator's diagonal with a coarse correction on that constant mode
// (deflation_nicolaides_1987.hpp), which a right-hand side the closed domain cannot satisfy fills
// with 1e10 times the mismatch: 11.7 iterations a step on the immersed-cell stenosis against 48
// with the diagonal alone.
//
// Rows are gathered per particle over contiguous ranges of rows (fluid/sparse_rows.hpp): the matrix
// and the solution do not depend on the thread count.
//
// Across ranks (`ranks` given): the rows are this rank's fluid, the columns also the halo's fluid
// (ghosts); a wall of the halo stays its owner's, its increment sum_f c_wf dp_f computed there and
// exchanged into W's last columns: no wider halo is needed. The solve is the same BiCGSTAB with the
// reductions over the ranks; the mean pressure, the momentum correction and the reported errors
// are summed over the ranks.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/SparseCore>

#include "fluid/decomposition/rank_exchange.hpp"
#include "fluid/halo_walls.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/particles.hpp"
#include "fluid/sparse_rows.hpp"

namespace hemosph::fluid::pressure {

struct PressureSolveStats {
  int iterations = 0;
  double residual = 0.0;  // |A dp - b| / max(|b|, the b of a velocity varying by itself over h)
  bool converged = true;
  // The state the equation was assembled on: the largest |div v*| dt (the volume change per step
  // the projection removes) and the summation density's largest and mean |rho / rho0 - 1|.
  double divergence_dt = 0.0;
  double density_error_max = 0.0;
  double density_error_mean = 0.0;
};

template <int D>
class PressurePoisson {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

  // Builds the equation on the current positions (neighbour lists and images current) and velocities (v* of
  // the fluid, the walls' prescribed motion), with the body acceleration at time t in the wall
  // condition.
  void assemble(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt, double t,
                RankExchange<D>* ranks = nullptr);
  // Solves for the fluid increments from 0 (stats of the assembly included).
  PressureSolveStats solve(ParticleSet<D>& p, double tolerance, int max_iterations, RankExchange<D>* ranks = nullptr);
  // p += dp on every particle (fluid: less the mean of p^{n+1}; walls: the extrapolation); every
  // real particle's acceleration gains -grad(dp)/rho, and the fluid's velocity dt times that:
  // v^{n+1} = v* - dt grad(dp)/rho.
  void project(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt,
               RankExchange<D>* ranks = nullptr);

  // The operator with the own walls' extrapolation folded in, A + W C (one process: every wall its own).
  Matrix matrix() const;
  const Eigen::VectorXd& rhs() const { return b_; }
  const std::vector<std::uint32_t>& rows() const { return row_particle_; }  // particle of each row

 private:
  struct WallEntry {
    int row;   // fluid unknown
    double c;  // Adami weight c_wf
  };
  template <class Shape>
  void assemble_walls(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double t, int threads);
  template <class Shape>
  void assemble_rows(const ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt, int threads,
                     sparse_rows::RowBuffers& rows, std::vector<int>& row_count, sparse_rows::RowBuffers& wall_rows,
                     std::vector<int>& wall_row_count);
  template <class Shape>
  void apply_gradient(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& m, double dt,
                      RankExchange<D>* ranks);
  void set_stats(const std::vector<double>& div_dt, const std::vector<double>& rho_err,
                 const std::vector<double>& scale);
  // Across ranks: the reported errors over every rank.
  void reduce_stats(RankExchange<D>& ranks);
  void set_increments(ParticleSet<D>& p, RankExchange<D>* ranks);

  Matrix A_;  // fluid columns: the rows, then the halo's fluid (ghosts)
  Matrix W_;  // the rows' coupling to the walls' increments, -dt m_i k_iw: own walls, then the halo's
  Eigen::VectorXd b_, x_, diagonal_;  // diagonal_: of the whole operator, A + W C
  double b_scale_ = 0.0;
  std::vector<std::uint32_t> row_particle_;
  std::vector<std::uint32_t> column_particle_;  // the particle of each column of A_ (rows, then ghosts)
  std::vector<int> row_of_;                     // fluid row or ghost column of each particle, -1 for walls
  std::vector<std::uint32_t> wall_particle_;    // real boundary particles
  HaloWalls<D> halo_walls_;                     // the halo's boundary particles: the last columns of W_
  std::vector<int> wall_of_;  // wall slot of each real particle (-1 for fluid), ghost wall slot of a halo one
  std::vector<double> ghost_wall_offset_;  // r_w of the halo's walls, from their owners
  std::vector<std::int64_t> wall_start_;   // CSR of the walls' fluid neighbours
  std::vector<WallEntry> wall_entries_;
  std::vector<double> wall_offset_;                    // r_w: the wall's increment is sum_f c_wf dp_f + r_w
  Field<double> increment_{"ppe_increment", "Pa", 0};  // dp of every particle, halo and images included
  std::vector<Vec<D>> support_gradient_;               // c_i = sum_j V_j grad_i W_ij (fluid and walls) per fluid row
  PressureSolveStats stats_;
};

}  // namespace hemosph::fluid::pressure

// SPDX-License-Identifier: MIT
#include "app/output/probe_writer.hpp"

#include "app/output/csv_resume.hpp"
#include "app/output/rank_sums.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/errors.hpp"
#include "coupling/rigid_body_markers.hpp"

namespace hemosph::app {

template <int D>
ProbeWriter<D>::ProbeWriter(const std::string& path, const Scene<D>& scene, std::optional<double> resume_time)
    : path_(path), writes_(RankSums<D>(*scene.solver).writes()) {
  if (!writes_) return;
  if (resume_time) {
    reopen_csv_after(out_, path, *resume_time);
    return;
  }
  out_.open(path);
  if (!out_) throw OutputError("cannot write " + path);
  const char* ax = "xyz";
  const std::string per_depth = D == 2 ? "_per_m" : "";  // 2D quantities are per unit depth
  out_ << "# hemosph probes of case " << scene.run.name << "; 2D extensive quantities are per metre of depth\n";
  out_ << "time_s,step,dt_s,dt_limit,kinetic_energy_J" << per_depth;
  if (scene.run.time_compression != 1.0) out_ << ",physical_time_s,cycle_phase_deg";
  for (int a = 0; a < D; ++a) out_ << ",momentum_" << ax[a] << "_kg_m_s" << per_depth;
  out_ << ",max_speed_m_s,density_min_kg_m3,density_max_kg_m3";
  if (scene.solver->model().implicit_viscosity) out_ << ",krylov_iterations";
  if (scene.solver->model().integrator == fluid::IntegratorKind::isph)
    out_ << ",pressure_iterations,density_error_max,density_error_mean,divergence_dt_max";
  for (const auto& b : scene.coupling.bodies())
    for (int a = 0; a < D; ++a) out_ << ",force_" << b->name() << "_" << ax[a] << "_N" << per_depth;
  // Free rigid bodies: centre, velocity, angular velocity, torque; then the ledger.
  for (const auto& b : scene.coupling.bodies())
    if (dynamic_cast<const coupling::RigidBodyMarkers<D>*>(b.get())) {
      for (int a = 0; a < D; ++a) out_ << "," << b->name() << "_" << ax[a] << "_m";
      for (int a = 0; a < D; ++a) out_ << "," << b->name() << "_v" << ax[a] << "_m_s";
      if (D == 2)
        out_ << "," << b->name() << "_omega_z_rad_s," << b->name() << "_torque_z_N_m" << per_depth;
      else
        out_ << "," << b->name() << "_omega_x_rad_s," << b->name() << "_omega_y_rad_s," << b->name()
             << "_omega_z_rad_s";
    }
  if (scene.coupling.has_dynamic_bodies()) {
    for (int a = 0; a < D; ++a) out_ << ",total_momentum_" << ax[a] << "_kg_m_s" << per_depth;
    out_ << ",ledger_residual";
  }
  out_ << "\n";
  out_.flush();
}

template <int D>
void ProbeWriter<D>::write(const Scene<D>& scene, double dt, const std::string& dt_limit) {
  const auto& p = scene.solver->particles();
  double ke = 0.0, vmax = 0.0, rmin = std::numeric_limits<double>::infinity(), rmax = 0.0;
  fluid::Vec<D> mom = fluid::Vec<D>::Zero();
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (!p.is_fluid(i)) continue;
    const double v2 = p.velocity[i].squaredNorm();
    ke += 0.5 * p.mass[i] * v2;
    mom += p.mass[i] * p.velocity[i];
    vmax = std::max(vmax, v2);
    rmin = std::min(rmin, p.density[i]);
    rmax = std::max(rmax, p.density[i]);
  }
  // Over every rank's particles (one process: as they are), and the bodies' forces from every
  // rank's markers.
  const RankSums<D> ranks(*scene.solver);
  std::vector<double> sums{ke};
  for (int a = 0; a < D; ++a) sums.push_back(mom[a]);
  // (A free body holds every rank's marker forces already: CouplingLayer::collect.)
  const auto& bodies = scene.coupling.bodies();
  const std::size_t first_force = sums.size();
  for (const auto& b : bodies)
    for (int a = 0; a < D; ++a) sums.push_back(b->dynamic() ? 0.0 : b->force()[a]);
  ranks.sum(sums);
  for (std::size_t k = 0; k < bodies.size(); ++k)
    if (bodies[k]->dynamic())
      for (int a = 0; a < D; ++a) sums[first_force + k * D + static_cast<std::size_t>(a)] = bodies[k]->force()[a];
  double extremes[3] = {vmax, rmax, -rmin};
  ranks.max(extremes, 3);
  if (!writes_) return;
  ke = sums[0];
  for (int a = 0; a < D; ++a) mom[a] = sums[static_cast<std::size_t>(1 + a)];
  vmax = extremes[0], rmax = extremes[1], rmin = -extremes[2];
  out_ << fmt::format("{:.9g},{},{:.6g},{},{:.9g}", scene.solver->time(), scene.solver->step_count(), dt, dt_limit, ke);
  if (const double K = scene.run.time_compression; K != 1.0) {
    const double t_phys = K * scene.solver->time(), T = scene.run.physical_period;
    out_ << fmt::format(",{:.9g},{:.6g}", t_phys, 360.0 * (t_phys / T - std::floor(t_phys / T)));
  }
  for (int a = 0; a < D; ++a) out_ << fmt::format(",{:.9g}", mom[a]);
  out_ << fmt::format(",{:.9g},{:.9g},{:.9g}", std::sqrt(vmax), rmin, rmax);
  if (scene.solver->model().implicit_viscosity) out_ << "," << scene.solver->last_step_iterations();
  if (scene.solver->model().integrator == fluid::IntegratorKind::isph) {
    const auto& ps = scene.solver->last_pressure_solve();
    out_ << fmt::format(",{},{:.6g},{:.6g},{:.6g}", ps.iterations, ps.density_error_max, ps.density_error_mean,
                        ps.divergence_dt);
  }
  for (std::size_t k = 1 + D; k < sums.size(); ++k) out_ << fmt::format(",{:.9g}", sums[k]);
  for (const auto& b : scene.coupling.bodies())
    if (const auto* r = dynamic_cast<const coupling::RigidBodyMarkers<D>*>(b.get())) {
      for (int a = 0; a < D; ++a) out_ << fmt::format(",{:.9g}", r->position()[a]);
      for (int a = 0; a < D; ++a) out_ << fmt::format(",{:.9g}", r->velocity()[a]);
      if (D == 2)
        out_ << fmt::format(",{:.9g},{:.9g}", r->angular_velocity().z(), r->torque_z());
      else
        for (int a = 0; a < 3; ++a) out_ << fmt::format(",{:.9g}", r->angular_velocity()[a]);
    }
  if (scene.coupling.has_dynamic_bodies()) {
    fluid::Vec<D> P = mom;  // the fluid's over every rank and each body's (replicated) once
    for (const auto& b : bodies) P += b->momentum();
    for (int a = 0; a < D; ++a) out_ << fmt::format(",{:.9g}", P[a]);
    out_ << fmt::format(",{:.3g}", scene.coupling.ledger().residual());
  }
  out_ << "\n";
  out_.flush();
  if (!out_) throw OutputError("cannot write to " + path_ + " (disk full?)");
}

template class ProbeWriter<2>;
template class ProbeWriter<3>;

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// An obstacle with `motion: free`: a Bullet rigid body (bodies/rigid) in the coupling layer, its
// markers the obstacle's shell of wall particles, its external force the applied acceleration,
// gravity and the driving pressure gradient on its volume.
#pragma once
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/case/vectors.hpp"
#include "app/scene.hpp"
#include "coupling/rigid_body_markers.hpp"

namespace hemosph::app {

// A free obstacle: a Bullet rigid body whose markers are the obstacle's shell of wall particles,
// held in the body frame (offsets from the centre by the nearest periodic image).
template <int D>
inline int add_free_obstacle(const CaseReader& r, Scene<D>& S, const bodies::Wall<D>& w, std::size_t k,
                             const fluid::Model<D>& m, double mu, double volume) {
  const std::string base = fmt::format("obstacles[{}]", k);
  const fluid::Vec<D> c = to_vec<D>(r.vector(base + ".center"));
  const double R = r.quantity(base + ".radius"), rho = r.quantity(base + ".density");
  const auto& dom = S.solver->domain();
  std::vector<coupling::MarkerSeed<D>> local, placed;
  for (const auto& q : w.particles) {
    fluid::Vec<D> d = q.position - c;
    for (int a = 0; a < D; ++a)
      if (dom.periodic[static_cast<std::size_t>(a)])
        d[a] -= (dom.hi[a] - dom.lo[a]) * std::round(d[a] / (dom.hi[a] - dom.lo[a]));
    local.push_back({d, q.normal, q.depth});
    placed.push_back({q.position, q.normal, q.depth});
  }
  const double body_volume = D == 2 ? std::numbers::pi * R * R : 4.0 / 3.0 * std::numbers::pi * R * R * R;
  bodies::RigidBodySpec spec;
  spec.mass = rho * body_volume;
  spec.inertia = Eigen::Vector3d::Constant((D == 2 ? 0.5 : 0.4) * spec.mass * R * R);  // disc about z; sphere
  for (int a = 0; a < D; ++a) {
    spec.position[a] = c[a];
    spec.velocity[a] = r.vector(base + ".velocity")[static_cast<std::size_t>(a)];
  }
  spec.planar = D == 2;
  const fluid::Vec<D> applied = spec.mass * to_vec<D>(r.vector(base + ".acceleration")) + spec.mass * m.gravity;
  const double displaced = m.rho0 * body_volume;
  const fluid::Solver<D>* solver = S.solver.get();
  // Weight and applied force, and the driving body force on the body's volume (the pressure gradient
  // it stands for acts on the body as on the fluid it displaces).
  auto external = [applied, displaced, solver](double t) -> fluid::Vec<D> {
    return applied + displaced * solver->model().body_force.at(t);
  };
  auto body = std::make_unique<coupling::RigidBodyMarkers<D>>(w.name, spec, std::move(local), external);
  S.notes.push_back(fmt::format("{}: free rigid body (Bullet), {} markers, mass {:.4g} kg{}, density ratio {:.3g}",
                                w.name, w.particles.size(), spec.mass, D == 2 ? "/m" : "", rho / m.rho0));
  return S.coupling.add_body(std::move(body), placed, S.solver->particles(), m.rho0, mu, volume);
}

}  // namespace hemosph::app

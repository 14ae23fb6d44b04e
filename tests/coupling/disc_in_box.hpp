// SPDX-License-Identifier: MIT
// Test scene of the coupling tests: a fully periodic 2D box of fluid on the lattice (optionally
// jittered, with random velocities) around a Bullet rigid disc whose markers are the lattice points
// within `layers` spacings inside its surface, plus optionally a fixed wall disc. Everything in
// SI-like units of order one (dp = 0.1 m) so the tolerances read as relative.
#pragma once
#include <cmath>
#include <memory>
#include <random>

#include "coupling/coupled_step.hpp"
#include "coupling/coupling_layer.hpp"
#include "coupling/rigid_body_markers.hpp"
#include "fluid/solver.hpp"

namespace hemosph::test {

struct DiscBoxSpec {
  int n = 32;            // box of n x n spacings
  double radius = 0.45;  // disc radius (m), 4.5 spacings
  fluid::Vec<2> centre = fluid::Vec<2>(1.6, 1.6);
  double density_ratio = 1.0;                     // disc / fluid
  double jitter = 0.0;                            // of the fluid lattice, in spacings
  double speed = 0.0;                             // scale of random fluid velocities (m/s)
  fluid::Vec<2> uniform = fluid::Vec<2>::Zero();  // velocity of everything (fluid and disc)
  double disc_angular_velocity = 0.0;
  fluid::ViscosityModel viscosity = fluid::ViscosityModel::morris_1997;
  fluid::WallModel wall_model = fluid::WallModel::dynamic;
  fluid::IntegratorKind integrator = fluid::IntegratorKind::symplectic;  // isph: no density diffusion
  double background_pressure = 0.0;                                      // Pa, added to the Tait pressure
  unsigned seed = 3;
};

struct DiscBox {
  std::unique_ptr<fluid::Solver<2>> solver;
  coupling::CouplingLayer<2> layer;
  const coupling::RigidBodyMarkers<2>* disc = nullptr;
  double disc_mass = 0.0;
};

inline std::unique_ptr<DiscBox> make_disc_box(const DiscBoxSpec& s) {
  using namespace hemosph::fluid;
  Model<2> m;
  m.dp = 0.1;
  m.h = 1.3 * m.dp;
  m.rho0 = 1000.0;
  m.c0 = 10.0;
  m.eos = eos::Tait{m.rho0, m.c0, 7.0, s.background_pressure};
  m.viscosity = s.viscosity;
  m.artificial_alpha = 0.1;
  m.wall_model = s.wall_model;
  m.lj_strength = m.c0 * m.c0 / 40.0;  // the case default (Monaghan 1994)
  m.integrator = s.integrator;
  m.diffusion =
      s.integrator == IntegratorKind::isph ? DensityDiffusion::none : DensityDiffusion::molteni_colagrossi_2009;
  m.track_boundary_force = true;
  const double mu = 1.0;  // Pa s: nu = 1e-3 m^2/s, Re = U 2R / nu ~ 1 at U = 1 m/s
  Domain<2> d;
  d.lo = Vec<2>::Zero();
  d.hi = Vec<2>::Constant(s.n * m.dp);
  d.periodic.fill(true);
  auto out = std::make_unique<DiscBox>();
  out->solver = std::make_unique<Solver<2>>(m, d);
  auto& p = out->solver->particles();
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const int layers = 3;  // support 2 h = 2.6 dp
  std::vector<coupling::MarkerSeed<2>> seeds;
  for (int i = 0; i < s.n; ++i)
    for (int j = 0; j < s.n; ++j) {
      const Vec<2> x((i + 0.5) * m.dp, (j + 0.5) * m.dp);
      const Vec<2> r = x - s.centre;
      const double dist = r.norm();
      if (dist < s.radius) {
        if (dist > s.radius - layers * m.dp) seeds.push_back({r, r / dist, s.radius - dist});
        continue;
      }
      Vec<2> xj = x;
      for (int a = 0; a < 2; ++a) xj[a] += s.jitter * m.dp * g(rng);
      if ((xj - s.centre).norm() < s.radius + 0.5 * m.dp) xj = x;
      const auto k = p.add(Kind::fluid, xj, m.rho0 * m.dp * m.dp, m.rho0, mu);
      p.velocity[k] = s.uniform;
      for (int a = 0; a < 2; ++a) p.velocity[k][a] += s.speed * g(rng);
    }
  bodies::RigidBodySpec spec;
  out->disc_mass = s.density_ratio * m.rho0 * M_PI * s.radius * s.radius;
  spec.mass = out->disc_mass;
  spec.inertia = Eigen::Vector3d::Constant(0.5 * spec.mass * s.radius * s.radius);
  spec.position = Eigen::Vector3d(s.centre.x(), s.centre.y(), 0.0);
  spec.velocity = Eigen::Vector3d(s.uniform.x(), s.uniform.y(), 0.0);
  spec.angular_velocity = Eigen::Vector3d(0, 0, s.disc_angular_velocity);
  spec.planar = true;
  std::vector<coupling::MarkerSeed<2>> placed = seeds;
  for (auto& q : placed) q.position += s.centre;
  auto body = std::make_unique<coupling::RigidBodyMarkers<2>>("disc", spec, seeds, nullptr);
  out->disc = body.get();
  out->layer.add_body(std::move(body), placed, p, m.rho0, mu, m.dp * m.dp);
  out->solver->initialize();
  out->layer.collect(p);
  return out;
}

// One coupled step: fluid, forces, body, kinematics back to the markers.
inline double coupled_step(DiscBox& b) { return coupling::coupled_step(*b.solver, b.layer, 1e9); }

}  // namespace hemosph::test

// SPDX-License-Identifier: MIT
// Test scenes: a water-like model at dp = 0.1 m (h = 1.3 dp, c0 = 10 m/s, Tait); n^D fluid particles on a lattice of
// spacing dp jittered by 0.1 dp, density within 0.2 % of rho0, random velocities of scale v_scale and per-particle
// viscosities from mu(rng); and the total momentum of a particle set.
#pragma once
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "fluid/solver.hpp"

template <int D>
hemosph::fluid::Model<D> water_like_model(hemosph::fluid::ViscosityModel visc) {
  hemosph::fluid::Model<D> m;
  m.dp = 0.1;
  m.h = 1.3 * m.dp;
  m.rho0 = 1000.0;
  m.c0 = 10.0;
  m.eos = hemosph::fluid::eos::Tait{m.rho0, m.c0, 7.0, 0.0};
  m.viscosity = visc;
  return m;
}

template <int D, class Viscosity>
void add_jittered_lattice(hemosph::fluid::Solver<D>& s, int n, double v_scale, std::mt19937_64& rng, Viscosity&& mu) {
  using namespace hemosph::fluid;
  const double dp = s.model().dp, rho0 = s.model().rho0, V = std::pow(dp, D);
  std::normal_distribution<double> g(0.0, 1.0);
  std::array<int, D> k{};
  for (bool more = true; more;) {
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = (k[a] + 0.5 + 0.1 * g(rng)) * dp;
    const double rho = rho0 * (1.0 + 0.002 * g(rng));
    const auto i = s.particles().add(Kind::fluid, x, rho0 * V, rho, mu(rng));
    for (int a = 0; a < D; ++a) s.particles().velocity[i][a] = v_scale * g(rng);
    more = false;
    for (int a = 0; a < D; ++a) {
      if (++k[a] < n) {
        more = true;
        break;
      }
      k[a] = 0;
    }
  }
}

// Positions, velocities and densities of the particles of the run in id order (the solver re-sorts
// them at each list build): the state two runs are compared by.
template <int D>
std::vector<double> state_by_id(const hemosph::fluid::ParticleSet<D>& p) {
  std::vector<std::size_t> by_id(p.n_real);
  for (std::size_t i = 0; i < p.n_real; ++i) by_id[p.id[i]] = i;
  std::vector<double> state;
  for (std::size_t i : by_id) {
    for (int a = 0; a < D; ++a) state.push_back(p.position[i][a]);
    for (int a = 0; a < D; ++a) state.push_back(p.velocity[i][a]);
    state.push_back(p.density[i]);
  }
  return state;
}

template <int D>
hemosph::fluid::Vec<D> total_momentum(const hemosph::fluid::ParticleSet<D>& p) {
  hemosph::fluid::Vec<D> P = hemosph::fluid::Vec<D>::Zero();
  for (std::size_t i = 0; i < p.n_real; ++i) P += p.mass[i] * p.velocity[i];
  return P;
}

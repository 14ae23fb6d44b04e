// SPDX-License-Identifier: MIT
// The scene while it is being built: what one section reader hands to the next (the fluid model as
// far as it is known, the geometry, the viscosity, the cells before they join the coupling layer).
// build_scene (app/scene.cpp) is the recipe that calls the readers below in order; each reader owns
// its keys, writes its part of the scene and adds its notes (in the order the recipe calls them).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "app/case/reader.hpp"
#include "app/cells/cells_in_flow.hpp"
#include "app/geometry.hpp"
#include "app/scene.hpp"
#include "fluid/model.hpp"

namespace hemosph::app::scene {

template <int D>
struct Draft {
  fluid::Model<D> model;
  Geometry<D> geometry;
  double nu = 0.0;                   // kinematic viscosity as run (m^2/s, over fluid.inertia_scale)
  double background = 0.0;           // fluid.background_pressure (Pa)
  std::vector<char> free_obstacle;   // by obstacle: motion: free
  std::optional<CellsInFlow> cells;  // 3D: placed before the fluid, whose lattice they displace
  // The hydrostatic start (fluid.hydrostatic_start under gravity): pressure rho0 g (surface - x . up).
  bool hydrostatic = false;
  double surface = 0.0;
  fluid::Vec<D> up = fluid::Vec<D>::Zero();
  // The density a particle starts with at x: rho0, or the hydrostatic one (walls floored at rho0
  // where methods.boundary_density_floor asks).
  double start_density(const fluid::Vec<D>& x, bool wall) const {
    if (!hydrostatic) return model.rho0;
    const double p_h = model.rho0 * model.gravity.norm() * (surface - x.dot(up)) + background;
    const double rho = fluid::eos_density(model.eos, p_h);
    return wall && model.clamp_boundary_density ? std::max(rho, model.rho0 - model.boundary_density_slack) : rho;
  }
  double mu() const { return nu * model.rho0; }
  double particle_volume() const { return std::pow(model.dp, D); }  // dp^D
};

// Section readers, in the order build_scene calls them.
RunSettings read_run_settings(const CaseReader& r);  // run_settings.cpp
template <int D>
void read_resolution(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // resolution.cpp
template <int D>
void read_open_boundaries(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // open_boundaries_section.cpp
template <int D>
void read_fluid(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // fluid_section.cpp
template <int D>
void read_forcing(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // forcing.cpp
// The pulse run K times faster (time_compression_section.cpp): the open inlet's (called by
// read_open_boundaries before its profiles are tabulated) or the body force's (by read_forcing).
template <int D>
void compress_inlet(const CaseReader& r, const Draft<D>& d, fluid::OpenBoundary<D>& ob, Scene<D>& S);
template <int D>
void compress_body_force(const CaseReader& r, Draft<D>& d, Scene<D>& S);
template <int D>
void estimate_scales(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // flow_scales.cpp
template <int D>
void choose_sound_speed(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // sound_speed.cpp
template <int D>
void read_methods(const CaseReader& r, Draft<D>& d);  // methods_section.cpp
// Rules where one key constrains another across sections, run once all sections are read.
template <int D>
void check_cross_section_rules(const CaseReader& r, const Draft<D>& d);  // rules.cpp
template <int D>
void read_bodies(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // bodies_section.cpp
template <int D>
void place_fluid(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // fluid_placement.cpp
template <int D>
void place_buffers(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // open_boundaries_section.cpp
template <int D>
void place_solute(const CaseReader& r, Draft<D>& d, Scene<D>& S);  // solute_start.cpp
template <int D>
void add_bodies(const CaseReader& r, Draft<D>& d, Scene<D>& S);      // bodies_section.cpp
std::optional<ValidationSpec> read_validation(const CaseReader& r);  // run_settings.cpp

// The lowest and highest value of x . direction over the corners of the box [lo, hi].
template <int D>
std::pair<double, double> extent_along(const fluid::Vec<D>& lo, const fluid::Vec<D>& hi,
                                       const fluid::Vec<D>& direction) {
  double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < (1 << D); ++c) {
    fluid::Vec<D> corner;
    for (int a = 0; a < D; ++a) corner[a] = (c >> a) & 1 ? hi[a] : lo[a];
    low = std::min(low, corner.dot(direction));
    high = std::max(high, corner.dot(direction));
  }
  return {low, high};
}

}  // namespace hemosph::app::scene

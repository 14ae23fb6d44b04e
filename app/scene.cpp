// SPDX-License-Identifier: MIT
// build_scene: the recipe. Each step is a section reader of app/scene/ that owns its keys and its
// part of the scene; the cross-section rules run once every section is read, before anything is
// placed; the validation monitor is made last, from the finished scene.
#include "app/scene.hpp"

#include "app/errors.hpp"
#include "app/scene/draft.hpp"
#include "app/validation/monitor.hpp"

namespace hemosph::app {

template <int D>
std::unique_ptr<Scene<D>> build_scene(const CaseReader& r) {
  auto scene = std::make_unique<Scene<D>>();
  Scene<D>& S = *scene;
  scene::Draft<D> d;
  S.run = scene::read_run_settings(r);
  S.record = record_of(r);
  scene::read_resolution(r, d, S);       // particles, then the geometry at that spacing
  scene::read_fluid(r, d, S);            // density, viscosity and its model
  scene::read_open_boundaries(r, d, S);  // the inlet's profile and pulse, the outlet's pressure
  scene::read_forcing(r, d, S);          // gravity, body force, time compression, flow-rate target
  scene::estimate_scales(r, d, S);       // U, L, H; the inertia-scaling bound
  scene::choose_sound_speed(r, d, S);    // c0 (Eq. 3-19 and its raises), the equation of state
  scene::read_methods(r, d);             // methods, porous medium, step factors
  scene::check_cross_section_rules(r, d);
  scene::read_bodies(r, d, S);    // cells first: they displace fluid lattice points
  scene::place_fluid(r, d, S);    // the solver, the fluid particles
  scene::place_buffers(r, d, S);  // the open boundaries' buffer particles
  scene::place_solute(r, d, S);   // the solute's start
  scene::add_bodies(r, d, S);     // walls, obstacles, matrix, free bodies, the cells' markers
  S.validation = scene::read_validation(r);
  if (S.validation) {
    // The monitor checks that the case fits its validation type: a misfit is an error of the case.
    try {
      S.monitor = make_monitor(S);
    } catch (const InputError& e) {
      const std::string what = e.what();
      r.fail("validation.type", what.starts_with("validation: ") ? what.substr(12) : what);
    }
  }
  return scene;
}

template std::unique_ptr<Scene<2>> build_scene<2>(const CaseReader&);
template std::unique_ptr<Scene<3>> build_scene<3>(const CaseReader&);

}  // namespace hemosph::app

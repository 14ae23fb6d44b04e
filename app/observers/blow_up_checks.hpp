// SPDX-License-Identifier: MIT
// The checks after every step that stop a run which has blown up, with a message saying when,
// where and which term (fluid::SimulationError): the coupling ledger out of balance, a density
// outside the allowed band, fluid through a vessel wall, and the geometric growth of the top speed
// that marks a numerical instability (naming a time-step factor above its measured stable value).
#pragma once
#include "app/observers/observer.hpp"

namespace hemosph::app {

template <int D>
std::unique_ptr<Observer<D>> make_ledger_check();  // with dynamic bodies
template <int D>
std::unique_ptr<Observer<D>> make_density_band_check();
template <int D>
std::unique_ptr<Observer<D>> make_vessel_wall_check();  // in vessels
template <int D>
std::unique_ptr<Observer<D>> make_growth_check();

// "x, y[, z]" of a position, for located messages.
template <int D>
std::string position_text(const fluid::Vec<D>& x);

}  // namespace hemosph::app

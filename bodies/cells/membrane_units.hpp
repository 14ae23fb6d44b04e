// SPDX-License-Identifier: MIT
// Units inside the cell module: micrometre, microsecond, picogram. Derived: force nN, stiffness
// nN/um (= mN/m), energy nN um (= 1e-15 J), velocity um/us (= m/s), pressure nN/um^2 (= 1 kPa),
// surface viscosity nN us/um (= 1e-9 N s/m). Bullet's tolerances (its epsilons, contact margins)
// are meaningful at these scales for a 8 um cell (notes/bullet-soft-body.md); the conversions
// below are applied once, where SI values enter or leave bodies/cells.
#pragma once

namespace hemosph::bodies::cell_units {

inline constexpr double length = 1e6;             // m -> um
inline constexpr double time = 1e6;               // s -> us
inline constexpr double mass = 1e15;              // kg -> pg
inline constexpr double force = 1e9;              // N -> nN
inline constexpr double stiffness = 1e3;          // N/m -> nN/um
inline constexpr double energy = 1e15;            // J -> nN um
inline constexpr double pressure = 1e-3;          // Pa -> nN/um^2
inline constexpr double surface_viscosity = 1e9;  // N s/m -> nN us/um
inline constexpr double velocity = 1.0;           // m/s -> um/us

}  // namespace hemosph::bodies::cell_units

// SPDX-License-Identifier: MIT
// When a particle loop is worth a parallel region. Opening one costs a few microseconds (the
// threads wake up and meet at a barrier); for small scenes that is more than the loop: a 2D channel
// of 552 particles (15k pairs) ran in 10 s on one thread and 15 s on two, a 3D one of 936 particles
// (106k pairs) in 26 s on one and 16 s on two. Pair loops go parallel above 50k pairs, light
// per-particle loops above 20k particles.
#pragma once
#include <cstdint>

namespace hemosph::fluid {

inline constexpr double kParallelPairs = 5e4;
inline constexpr std::int64_t kParallelParticleLoop = 20000;

}  // namespace hemosph::fluid

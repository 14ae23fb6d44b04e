// SPDX-License-Identifier: MIT
// The vector pair loop (fluid/pair_loop.hpp with SIMD lanes), compiled once per instruction set
// from fluid/vector_pair_loop_isa.cpp with that set's flags, and
// chosen at run time from what the CPU reports (the installed binary is built for baseline x86-64).
// It runs the plain term sets (PlainTerms, LedgerTerms: fluid/pair_terms/term_set.hpp); every other
// term set, and a CPU without AVX2, takes the scalar loop.
#pragma once
#include <optional>
#include <string>

#include "fluid/kernels/kernel.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/pair_terms/body_force.hpp"
#include "fluid/pair_terms/term_set.hpp"
#include "fluid/particles.hpp"
#include "fluid/rates.hpp"

namespace hemosph::fluid {

enum class VectorIsa { avx2, avx512 };

// The widest vector loop this CPU runs, or none.
std::optional<VectorIsa> best_vector_isa();

// The loop a model's methods.pair_loop asks for on this CPU: none for the scalar one. Throws
// std::invalid_argument naming the key where it asks for an instruction set the CPU lacks.
std::optional<VectorIsa> chosen_vector_isa(PairLoop requested);

// Set: pair_terms::PlainTerms<D> or pair_terms::LedgerTerms<D>.
template <VectorIsa I, class Set, int D, class Shape>
RatesStats vector_pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model,
                            const Kernel<Shape, D>& W, const Set& set, const pair_terms::BodyForce<D>& body_force,
                            const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws, bool parallel);

}  // namespace hemosph::fluid

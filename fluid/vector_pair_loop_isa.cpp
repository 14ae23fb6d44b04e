// SPDX-License-Identifier: MIT
// The vector pair loop for one instruction set: compiled twice (fluid/CMakeLists.txt), with
// -mavx2 -mfma and HEMOSPH_VECTOR_ISA_AVX2 (4 doubles a register), and with -mavx512f -mavx512dq
// -mavx512bw -mavx512vl -mavx512cd and HEMOSPH_VECTOR_ISA_AVX512 (8); each runs only where the CPU
// reports its set (fluid/vector_pair_loop.cpp).
#include "fluid/pair_terms/simd_lanes.hpp"
#include "fluid/vector_pair_loop.hpp"

namespace hemosph::fluid {
namespace {
#if defined(HEMOSPH_VECTOR_ISA_AVX512)
using Arch = xsimd::avx512bw;
constexpr VectorIsa kIsa = VectorIsa::avx512;
#elif defined(HEMOSPH_VECTOR_ISA_AVX2)
using Arch = xsimd::avx2;
constexpr VectorIsa kIsa = VectorIsa::avx2;
#else
#error "compile with HEMOSPH_VECTOR_ISA_AVX2 or HEMOSPH_VECTOR_ISA_AVX512 (fluid/CMakeLists.txt)"
#endif
}  // namespace

template <VectorIsa I, class Set, int D, class Shape>
RatesStats vector_pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model,
                            const Kernel<Shape, D>& W, const Set& set, const pair_terms::BodyForce<D>& body_force,
                            const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws, bool parallel) {
  static_assert(I == kIsa);
  if constexpr (pair_terms::kPairsOnce<Set>) {
    if (list.once())
      return pairs_once_loop<pair_terms::SimdLanes<Arch>>(p, list, model, W, set, body_force, viscous_velocity, ws,
                                                          parallel);
  }
  return pair_loop<pair_terms::SimdLanes<Arch>>(p, list, model, W, set, body_force, viscous_velocity, ws, parallel);
}

// Both plain sets, every kernel, 2D and 3D.
#define HEMOSPH_VECTOR_PAIR_LOOP(SET, D, SHAPE)                                                                   \
  template RatesStats vector_pair_loop<kIsa, pair_terms::SET<D>, D, SHAPE>(                                       \
      ParticleSet<D>&, const VerletList<D>&, const Model<D>&, const Kernel<SHAPE, D>&, const pair_terms::SET<D>&, \
      const pair_terms::BodyForce<D>&, const Field<Vec<D>>&, RatesWorkspace&, bool);
#define HEMOSPH_VECTOR_PAIR_LOOPS(SHAPE)          \
  HEMOSPH_VECTOR_PAIR_LOOP(PlainTerms, 2, SHAPE)  \
  HEMOSPH_VECTOR_PAIR_LOOP(PlainTerms, 3, SHAPE)  \
  HEMOSPH_VECTOR_PAIR_LOOP(LedgerTerms, 2, SHAPE) \
  HEMOSPH_VECTOR_PAIR_LOOP(LedgerTerms, 3, SHAPE)
HEMOSPH_VECTOR_PAIR_LOOPS(kernels::CubicSpline)
HEMOSPH_VECTOR_PAIR_LOOPS(kernels::Quartic)
HEMOSPH_VECTOR_PAIR_LOOPS(kernels::Quintic)
HEMOSPH_VECTOR_PAIR_LOOPS(kernels::Lucy)
HEMOSPH_VECTOR_PAIR_LOOPS(kernels::Gaussian)
HEMOSPH_VECTOR_PAIR_LOOPS(kernels::WendlandC2)
#undef HEMOSPH_VECTOR_PAIR_LOOPS
#undef HEMOSPH_VECTOR_PAIR_LOOP

}  // namespace hemosph::fluid

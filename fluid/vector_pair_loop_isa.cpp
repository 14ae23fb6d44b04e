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

template <VectorIsa I, int D, class Shape>
RatesStats vector_pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model,
                            const Kernel<Shape, D>& W, const pair_terms::PlainTerms<D>& set,
                            const pair_terms::BodyForce<D>& body_force, const Field<Vec<D>>& viscous_velocity,
                            const RatesWorkspace& ws, bool parallel) {
  static_assert(I == kIsa);
  return pair_loop<pair_terms::SimdLanes<Arch>>(p, list, model, W, set, body_force, viscous_velocity, ws, parallel);
}

// Every kernel, in 2D and 3D.
#define HEMOSPH_VECTOR_PAIR_LOOP(D, SHAPE)                                                                        \
  template RatesStats vector_pair_loop<kIsa, D, SHAPE>(ParticleSet<D>&, const VerletList<D>&, const Model<D>&,    \
                                                       const Kernel<SHAPE, D>&, const pair_terms::PlainTerms<D>&, \
                                                       const pair_terms::BodyForce<D>&, const Field<Vec<D>>&,     \
                                                       const RatesWorkspace&, bool);                              \
  template RatesStats vector_pair_loop<kIsa, D + 1, SHAPE>(                                                       \
      ParticleSet<D + 1>&, const VerletList<D + 1>&, const Model<D + 1>&, const Kernel<SHAPE, D + 1>&,            \
      const pair_terms::PlainTerms<D + 1>&, const pair_terms::BodyForce<D + 1>&, const Field<Vec<D + 1>>&,        \
      const RatesWorkspace&, bool);
HEMOSPH_VECTOR_PAIR_LOOP(2, kernels::CubicSpline)
HEMOSPH_VECTOR_PAIR_LOOP(2, kernels::Quartic)
HEMOSPH_VECTOR_PAIR_LOOP(2, kernels::Quintic)
HEMOSPH_VECTOR_PAIR_LOOP(2, kernels::Lucy)
HEMOSPH_VECTOR_PAIR_LOOP(2, kernels::Gaussian)
HEMOSPH_VECTOR_PAIR_LOOP(2, kernels::WendlandC2)
#undef HEMOSPH_VECTOR_PAIR_LOOP

}  // namespace hemosph::fluid

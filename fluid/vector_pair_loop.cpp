// SPDX-License-Identifier: MIT
// Which vector pair loop runs: the CPU's instruction sets as xsimd reads them (CPUID), compiled for
// baseline x86-64 like the rest of the solver.
#include "fluid/vector_pair_loop.hpp"

#include <stdexcept>
#include <xsimd/xsimd.hpp>

namespace hemosph::fluid {

std::optional<VectorIsa> best_vector_isa() {
  const auto cpu = xsimd::available_architectures();
  if (cpu.avx512f && cpu.avx512dq && cpu.avx512bw && cpu.avx512cd) return VectorIsa::avx512;
  if (cpu.avx2 && cpu.fma3_avx2) return VectorIsa::avx2;
  return std::nullopt;
}

std::optional<VectorIsa> chosen_vector_isa(PairLoop requested) {
  const auto best = best_vector_isa();
  const char* has = !best ? "neither" : *best == VectorIsa::avx512 ? "AVX-512 and AVX2" : "AVX2 only";
  switch (requested) {
    case PairLoop::scalar: return std::nullopt;
    case PairLoop::automatic: return best;
    case PairLoop::avx2:
      if (!best)
        throw std::invalid_argument("asks for the AVX2 loop, which this CPU does not run (use auto or scalar)");
      return VectorIsa::avx2;
    case PairLoop::avx512:
      if (best != VectorIsa::avx512)
        throw std::invalid_argument(std::string("asks for the AVX-512 loop; this CPU has ") + has +
                                    " (use auto, scalar or avx2)");
      return VectorIsa::avx512;
  }
  return std::nullopt;
}

}  // namespace hemosph::fluid

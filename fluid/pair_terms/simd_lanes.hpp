// SPDX-License-Identifier: MIT
// The lanes of the vector pair loop (fluid/pair_loop.hpp): one SIMD register of doubles per real
// value (xsimd batches: 4 lanes with AVX2, 8 with AVX-512), a pair's j-side fields gathered from the
// particle fields with 32-bit indices (the lists' own), the lane forms of fluid/lanes.hpp's
// operations, and lane_neighbours: one particle's candidates, width at a time.
//
// Included only by the files that compile the vector loop for one instruction set
// (fluid/vector_pair_loop_isa.cpp), each with that set's compiler flags; everything here that does not
// depend on the architecture has internal linkage (see fluid/pair_loop.hpp).
#pragma once
#include <immintrin.h>

#include <array>
#include <cstdint>
#include <type_traits>
#include <xsimd/xsimd.hpp>

#include "fluid/pair_loop.hpp"
#include "fluid/pair_terms/pair.hpp"
#include "fluid/pairs_once_loop.hpp"

// The lane forms of fluid/lanes.hpp's operations, found by argument-dependent lookup on the batch.
namespace xsimd {
template <class A>
batch<double, A> when(const batch_bool<double, A>& m, const batch<double, A>& a) {
  return select(m, a, batch<double, A>(0.0));
}
template <class A>
bool any_lane(const batch_bool<double, A>& m) {
  return any(m);
}
template <class A>
batch<double, A> lane_max(const batch<double, A>& a, const batch<double, A>& b) {
  return max(a, b);
}
template <class A>
batch<double, A> lane_min(const batch<double, A>& a, const batch<double, A>& b) {
  return min(a, b);
}
template <class A>
batch<double, A> lane_abs(const batch<double, A>& a) {
  return abs(a);
}
template <class A>
batch<double, A> lane_sqrt(const batch<double, A>& a) {
  return sqrt(a);
}
}  // namespace xsimd

namespace hemosph::fluid {

// A D-vector of lanes: component k of every lane's vector in one register.
template <int D, class R>
struct LaneVec {
  std::array<R, D> c;
  static LaneVec Zero() { return splat(Vec<D>::Zero()); }
  static LaneVec splat(const Vec<D>& x) {
    LaneVec v;
    for (int k = 0; k < D; ++k) v.c[k] = R(x[k]);
    return v;
  }
  LaneVec& operator+=(const LaneVec& o) {
    for (int k = 0; k < D; ++k) c[k] += o.c[k];
    return *this;
  }
  LaneVec& operator-=(const LaneVec& o) {
    for (int k = 0; k < D; ++k) c[k] -= o.c[k];
    return *this;
  }
  friend LaneVec operator+(LaneVec a, const LaneVec& b) { return a += b; }
  friend LaneVec operator-(LaneVec a, const LaneVec& b) { return a -= b; }
  friend LaneVec operator-(const LaneVec& a) {
    LaneVec v;
    for (int k = 0; k < D; ++k) v.c[k] = -a.c[k];
    return v;
  }
  friend LaneVec operator*(const R& s, const LaneVec& a) {
    LaneVec v;
    for (int k = 0; k < D; ++k) v.c[k] = s * a.c[k];
    return v;
  }
  // The order of Eigen's dot product (x0 y0 + x1 y1, then + x2 y2).
  friend R dot(const LaneVec& a, const LaneVec& b) {
    R s = a.c[0] * b.c[0];
    for (int k = 1; k < D; ++k) s += a.c[k] * b.c[k];
    return s;
  }
  friend R dot(const Vec<D>& a, const LaneVec& b) {
    R s = a[0] * b.c[0];
    for (int k = 1; k < D; ++k) s += a[k] * b.c[k];
    return s;
  }
  template <class M>
  friend LaneVec select(const M& m, const LaneVec& a, const LaneVec& b) {
    LaneVec v;
    for (int k = 0; k < D; ++k) v.c[k] = xsimd::select(m, a.c[k], b.c[k]);
    return v;
  }
};

namespace pair_terms {

// 32-bit particle indices, one per lane.
template <int W>
struct LaneIndex;
template <>
struct LaneIndex<8> {
  __m256i reg;
};
template <>
struct LaneIndex<4> {
  __m128i reg;
};

template <class A>
struct SimdLanes {
  using Real = xsimd::batch<double, A>;
  using Mask = xsimd::batch_bool<double, A>;
  using Active = Mask;
  static constexpr int width = static_cast<int>(Real::size);
  static_assert(width == 4 || width == 8, "the gathers below are AVX2's (4 lanes) and AVX-512's (8)");
  using Index = LaneIndex<width>;
  template <int D>
  using Vector = LaneVec<D, Real>;

  static Index load(const std::uint32_t* j) {
    if constexpr (width == 8)
      return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(j))};
    else
      return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(j))};
  }
  static Index times(Index j, int D) {
    if constexpr (width == 8)
      return {_mm256_mullo_epi32(j.reg, _mm256_set1_epi32(D))};
    else
      return {_mm_mullo_epi32(j.reg, _mm_set1_epi32(D))};
  }
  static Real gather(const double* base, Index j) {
    // The masked forms with a zero source: the unmasked ones start from an undefined register,
    // which GCC 12 reports as used uninitialised.
    if constexpr (width == 8)
      return Real(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, j.reg, base, 8));
    else
      return Real(
          _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, j.reg, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8));
  }
  static void store(Index j, std::uint32_t* out) {
    if constexpr (width == 8)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), j.reg);
    else
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out), j.reg);
  }
  // The set lanes as bits (lane k: bit k).
  static unsigned bits(const Mask& m) {
    if constexpr (width == 8)
      return static_cast<unsigned>(static_cast<__mmask8>(m));
    else
      return static_cast<unsigned>(_mm256_movemask_pd(m));
  }
  static int count(const Mask& m) { return __builtin_popcount(bits(m)); }
  // Lanes [0, n).
  static Mask first(int n) {
    alignas(64) std::array<double, width> lane{};
    for (int k = 0; k < width; ++k) lane[static_cast<std::size_t>(k)] = k;
    return Real::load_aligned(lane.data()) < static_cast<double>(n);
  }
  // The lanes added up by halves (the upper half onto the lower, down to one lane), the same
  // order on every call.
  static double sum(const Real& x) {
    __m256d four;
    if constexpr (width == 8)
      four = _mm256_add_pd(_mm512_castpd512_pd256(x), _mm512_extractf64x4_pd(x, 1));
    else
      four = x;
    const __m128d two = _mm_add_pd(_mm256_castpd256_pd128(four), _mm256_extractf128_pd(four, 1));
    return _mm_cvtsd_f64(_mm_add_sd(two, _mm_unpackhi_pd(two, two)));
  }
  static double largest(const Real& x) {
    alignas(64) std::array<double, width> v;
    x.store_aligned(v.data());
    double m = v[0];
    for (int k = 1; k < width; ++k) m = std::max(m, v[static_cast<std::size_t>(k)]);
    return m;
  }
};

template <int D, class A>
typename SimdLanes<A>::Real gather(const Field<double>& f, const Pair<D, SimdLanes<A>>& b) {
  return SimdLanes<A>::gather(f.data().data(), b.j);
}
template <int D, class A>
typename SimdLanes<A>::Real gather(const double* f, const Pair<D, SimdLanes<A>>& b) {
  return SimdLanes<A>::gather(f, b.j);
}
template <int D, class A>
LaneVec<D, typename SimdLanes<A>::Real> gather(const Field<Vec<D>>& f, const Pair<D, SimdLanes<A>>& b) {
  const double* base = f.data().data()->data();
  LaneVec<D, typename SimdLanes<A>::Real> v;
  for (int k = 0; k < D; ++k) v.c[k] = SimdLanes<A>::gather(base + k, b.jD);
  return v;
}
template <int D, class A>
typename SimdLanes<A>::Real broadcast(const Pair<D, SimdLanes<A>>&, double x) {
  return typename SimdLanes<A>::Real(x);
}
template <int D, class A>
LaneVec<D, typename SimdLanes<A>::Real> broadcast(const Pair<D, SimdLanes<A>>&, const Vec<D>& x) {
  return LaneVec<D, typename SimdLanes<A>::Real>::splat(x);
}

}  // namespace pair_terms

namespace {

// Particle i's state in every lane.
template <class L, int D>
pair_terms::Self<D, L> lanes_of(const pair_terms::Self<D>& a) {
  using V = typename L::template Vector<D>;
  pair_terms::Self<D, L> l;
  l.i = a.i;
  l.fluid = a.fluid;
  l.x = V::splat(a.x);
  l.v = V::splat(a.v);
  l.vv = V::splat(a.vv);
  l.rho = a.rho;
  l.mu = a.mu;
  l.p_over_rho2 = a.p_over_rho2;
  l.inv_rho = a.inv_rho;
  l.m = a.m;
  return l;
}

// s += the lanes' sums (each added up over its lanes). Inlined, so that the sums no term of the
// set writes fold away.
template <class L, int D>
[[gnu::always_inline]] inline void add_lanes(const pair_terms::Sums<D, L>& l, pair_terms::Sums<D>& s) {
  for (int k = 0; k < D; ++k) {
    s.acc[k] += L::sum(l.acc.c[k]);
    s.xsph[k] += L::sum(l.xsph.c[k]);
    s.grad_c[k] += L::sum(l.grad_c.c[k]);
    s.acc_boundary[k] += L::sum(l.acc_boundary.c[k]);
  }
  s.drho += L::sum(l.drho);
  s.divergence += L::sum(l.divergence);
  s.conc += L::sum(l.conc);
  s.dsolute += L::sum(l.dsolute);
  s.mu_max = std::max(s.mu_max, L::largest(l.mu_max));
}

// Candidates [k, k + width) of particle i's row of n into b (the row's last lanes: i itself in the
// unused ones, r = 0: finite, masked out), their indices also into j: b.j, b.jD, b.r, b.r2 and
// b.active (within the support). False where no lane is.
template <class L, int D>
[[gnu::always_inline]] inline bool load_lanes(const ParticleSet<D>& p, const std::uint32_t* row, int n, int k,
                                              const pair_terms::Self<D, L>& al, double r2max, pair_terms::Pair<D, L>& b,
                                              std::uint32_t* j) {
  constexpr int W_lanes = L::width;
  if (k + W_lanes <= n) {
    b.j = L::load(row + k);
    b.active = typename L::Mask(true);
  } else {
    std::fill(j, j + W_lanes, static_cast<std::uint32_t>(al.i));
    std::copy(row + k, row + n, j);
    b.j = L::load(j);
    b.active = L::first(n - k);
  }
  b.jD = L::times(b.j, D);
  b.r = al.x - gather(p.position, b);
  b.r2 = dot(b.r, b.r);
  b.active = b.active && (b.r2 < r2max);
  return xsimd::any(b.active);
}

template <class L, class Filter, class... Terms, class Shape, int D, class E>
std::uint64_t lane_neighbours(const E& env, const VerletList<D>& list, const Kernel<Shape, D>& W, double h,
                              const pair_terms::TermSet<Filter, Terms...>& set, const double* fluid_flag,
                              const pair_terms::Self<D>& a, pair_terms::Sums<D>& s) {
  static_assert(std::is_same_v<Filter, pair_terms::EveryPair>, "the vector loop filters no pairs");
  const ParticleSet<D>& p = env.p;
  const double eta2_monaghan = 0.01 * h * h;  // Eq. 3-10, also the guard of the density diffusion
  const double r2max = W.radius() * W.radius();
  const pair_terms::Self<D, L> al = lanes_of<L>(a);
  pair_terms::Sums<D, L> sl;
  const std::uint32_t* row = list.begin(a.i);
  const int n = static_cast<int>(list.end(a.i) - row);
  alignas(64) std::array<std::uint32_t, L::width> last;
  std::uint64_t pairs = 0;
  for (int k = 0; k < n; k += L::width) {
    pair_terms::Pair<D, L> b;
    if (!load_lanes(p, row, n, k, al, r2max, b, last.data())) continue;
    pairs += static_cast<std::uint64_t>(L::count(b.active));
    b.fluid = L::gather(fluid_flag, b.j) > 0.5;
    b.wall = a.fluid ? !b.fluid : b.fluid;
    b.kernel = b.active;
    complete_pair(env, al, W, h, eta2_monaghan, b);
    sl.mu_max = lane_max(sl.mu_max, when(b.kernel, lane_abs(b.mu_ij)));
    std::apply([&](const auto&... t) { (before_pair(t, sl), ...); }, set.terms);
    std::apply([&](const auto&... t) { (t.pair(env, al, b, sl), ...); }, set.terms);
  }
  add_lanes(sl, s);
  return pairs;
}

// Each pair of particle i's half row once, a register's width at a time: i's shares summed over
// the lanes into s, each lane's j share added to its fields (lane by lane, in lane order; a row lists
// each j once).
template <class L, class Filter, class... Terms, class Shape, int D, class E>
std::uint64_t lane_pairs_once(const E& env, const VerletList<D>& list, const Kernel<Shape, D>& W, double h,
                              const pair_terms::TermSet<Filter, Terms...>& set, const double* fluid_flag,
                              const pair_terms::Self<D>& a, pair_terms::Sums<D>& s, const PairSums<D>& out) {
  static_assert(std::is_same_v<Filter, pair_terms::EveryPair>, "the vector loop filters no pairs");
  constexpr int W_lanes = L::width;
  const ParticleSet<D>& p = env.p;
  const double eta2_monaghan = 0.01 * h * h;  // Eq. 3-10
  const double r2max = W.radius() * W.radius();
  const pair_terms::Self<D, L> al = lanes_of<L>(a);
  pair_terms::Sums<D, L> sl;
  const std::uint32_t* row = list.begin(a.i);
  const int n = static_cast<int>(list.end(a.i) - row);
  alignas(64) std::array<std::uint32_t, W_lanes> j;
  alignas(64) std::array<std::array<double, W_lanes>, D> acc;
  alignas(64) std::array<std::array<double, W_lanes>, D> grad_c;
  alignas(64) std::array<double, W_lanes> drho, divergence, conc;
  // Lane l's share as PairSums::add reads it.
  struct LaneShare {
    const std::array<std::array<double, L::width>, D>&acc_, &grad_c_;
    const std::array<double, L::width>&drho_, &divergence_, &conc_;
    std::size_t l;
    double acc(int c) const { return acc_[static_cast<std::size_t>(c)][l]; }
    double drho() const { return drho_[l]; }
    double grad_c(int c) const { return grad_c_[static_cast<std::size_t>(c)][l]; }
    double divergence() const { return divergence_[l]; }
    double conc() const { return conc_[l]; }
  };
  const std::uint32_t slab_i = out.slab[a.i];
  std::uint64_t pairs = 0;
  for (int k = 0; k < n; k += W_lanes) {
    pair_terms::Pair<D, L> b;
    if (!load_lanes(p, row, n, k, al, r2max, b, j.data())) continue;
    b.fluid = L::gather(fluid_flag, b.j) > 0.5;
    b.wall = a.fluid ? !b.fluid : b.fluid;
    b.kernel = b.active;
    complete_pair(env, al, W, h, eta2_monaghan, b);
    sl.mu_max = lane_max(sl.mu_max, when(b.kernel, lane_abs(b.mu_ij)));
    pair_terms::Sums<D, L> r;
    std::apply([&](const auto&... t) { (t.pair_once(env, al, b, sl, r), ...); }, set.terms);
    L::store(b.j, j.data());
    for (int c = 0; c < D; ++c) r.acc.c[c].store_aligned(acc[static_cast<std::size_t>(c)].data());
    r.drho.store_aligned(drho.data());
    if (out.grad_c)
      for (int c = 0; c < D; ++c) r.grad_c.c[c].store_aligned(grad_c[static_cast<std::size_t>(c)].data());
    if (out.divergence) r.divergence.store_aligned(divergence.data());
    if (out.conc) r.conc.store_aligned(conc.data());
    for (unsigned live = L::bits(b.active); live != 0; live &= live - 1) {
      const auto l = static_cast<std::size_t>(__builtin_ctz(live));
      const std::size_t jl = j[l];
      ++pairs;
      if (jl >= out.n_real) continue;  // an image's share is its source's own pair
      ++pairs;
      out.add(jl, out.slab[jl] != slab_i, LaneShare{acc, grad_c, drho, divergence, conc, l});
    }
  }
  add_lanes(sl, s);
  return pairs;
}

}  // namespace
}  // namespace hemosph::fluid

// SPDX-License-Identifier: MIT
// The term sets the rates' pair loop (fluid/rates.cpp) is compiled for, and which one a model runs.
// A term set is a pair filter (which pairs interact, and which of them enter the kernel sums) and
// the pair terms in the order they add up (fluid/pair_terms/pair.hpp says what a term is).
//   PlainTerms: continuity or summation, pressure, artificial or Morris viscosity, density
//     diffusion, dynamic walls, the coupling ledger, the shifting and void diagnostics. The
//     benchmark scenes and the vessel cases take it, and as LedgerTerms (with the coupling ledger)
//     the cells with empty interiors; its loop has every other branch
//     compiled out, and it has the vector loop (fluid/vector_pair_loop.hpp): its terms are written over lanes.
//   AllTerms: every term, each switched by the model at run time.
#pragma once
#include <tuple>

#include "fluid/model.hpp"
#include "fluid/pair_terms/artificial_viscosity.hpp"
#include "fluid/pair_terms/boundary_ledger.hpp"
#include "fluid/pair_terms/continuity.hpp"
#include "fluid/pair_terms/density_diffusion.hpp"
#include "fluid/pair_terms/laminar_viscosity.hpp"
#include "fluid/pair_terms/pressure_gradient.hpp"
#include "fluid/pair_terms/repulsive_wall.hpp"
#include "fluid/pair_terms/shifting_diagnostics.hpp"
#include "fluid/pair_terms/solute_diffusion.hpp"
#include "fluid/pair_terms/sps_stress.hpp"
#include "fluid/pair_terms/xsph_correction.hpp"

namespace hemosph::fluid::pair_terms {

// Every pair with a fluid particle interacts and enters the kernel sums (dynamic walls).
struct EveryPair {
  template <int D>
  explicit EveryPair(const Model<D>&) {}
  template <int D>
  bool skip(const ParticleSet<D>&, std::size_t, std::size_t, bool, bool) const {
    return false;
  }
  bool kernel(bool) const { return true; }
};

// The model's walls and compartments: repulsive walls' pairs stay out of the kernel sums (they act
// through RepulsiveWall and the viscosity only); with compartments (cytoplasm) fluid pairs of
// different compartments do not interact.
struct ModelPairs {
  bool walls_in_kernel, compartments;
  template <int D>
  explicit ModelPairs(const Model<D>& m) : walls_in_kernel(kernel_walls(m.wall_model)), compartments(m.compartments) {}
  template <int D>
  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.compartment.set_active(m.compartments);
  }
  template <int D>
  bool skip(const ParticleSet<D>& p, std::size_t i, std::size_t j, bool fi, bool fj) const {
    return compartments && fi && fj && p.compartment[i] != p.compartment[j];
  }
  bool kernel(bool wall) const { return !wall || walls_in_kernel; }
};

template <class Filter, class... Terms>
struct TermSet {
  Filter filter;
  std::tuple<Terms...> terms;
};

// Each term is built from the model; the laminar viscosity also from whether it is explicit here
// (laminar = false for the implicit viscosity's first stage).
template <class T, int D>
T make_term(const Model<D>& m, bool laminar) {
  if constexpr (std::is_constructible_v<T, const Model<D>&, bool>)
    return T(m, laminar);
  else if constexpr (std::is_constructible_v<T, const Model<D>&>)
    return T(m);
  else
    return T{};
}

template <class Set, int D>
struct MakeSet;
template <class Filter, class... Terms, int D>
struct MakeSet<TermSet<Filter, Terms...>, D> {
  static TermSet<Filter, Terms...> make(const Model<D>& m, bool laminar) {
    return {Filter(m), std::tuple<Terms...>(make_term<Terms>(m, laminar)...)};
  }
  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    if constexpr (requires { Filter::activate(m, p); }) Filter::activate(m, p);
    (
        [&] {
          if constexpr (requires { Terms::activate(m, p); }) Terms::activate(m, p);
        }(),
        ...);
  }
};

template <int D>
using PlainTerms = TermSet<EveryPair, Continuity<D>, DensityDiffusionTerm<D>, PressureGradient<D>,
                           ArtificialViscosity<D>, LaminarViscosity<D, false>, ShiftingDiagnostics<D>>;
// The plain terms and the coupling ledger (marker-coupled bodies: Model::track_boundary_force), a
// set of its own: the ledger's per-lane snapshots held registers that cost the plain set's vector
// loop 4 % where no ledger is kept.
template <int D>
using LedgerTerms =
    TermSet<EveryPair, Continuity<D>, DensityDiffusionTerm<D>, PressureGradient<D>, ArtificialViscosity<D>,
            LaminarViscosity<D, false>, BoundaryLedger<D>, ShiftingDiagnostics<D>>;
template <int D>
using AllTerms = TermSet<ModelPairs, Continuity<D>, DensityDiffusionTerm<D>, PressureGradient<D>,
                         ArtificialViscosity<D>, RepulsiveWall<D>, LaminarViscosity<D, true>, SpsStress<D>,
                         SoluteDiffusion<D>, BoundaryLedger<D>, XsphCorrection<D>, ShiftingDiagnostics<D>>;

// Whether a model needs only the plain set's terms.
template <int D>
bool plain_terms_suffice(const Model<D>& m) {
  const bool plain_viscosity = m.viscosity == ViscosityModel::artificial || m.viscosity == ViscosityModel::morris_1997;
  return m.wall_model == WallModel::dynamic && plain_viscosity && m.xsph_epsilon == 0.0 && !m.solute && !m.compartments;
}

// The term sets whose every term has a pair_once (fluid/pairs_once_loop.hpp).
template <class Set>
inline constexpr bool kPairsOnce = false;
template <int D>
inline constexpr bool kPairsOnce<PlainTerms<D>> = true;
static_assert(kPairsOnce<PlainTerms<3>> && !kPairsOnce<LedgerTerms<3>>);

// Whether a model's pairs can be evaluated once: the plain set without the coupling ledger, the
// pressure of Eq. 2-47 (not incompressible SPH's difference form) and the viscosity explicit (the
// implicit solve and the pressure projection read full lists).
template <int D>
bool pairs_once_applies(const Model<D>& m) {
  return plain_terms_suffice(m) && !m.track_boundary_force && m.integrator != IntegratorKind::isph &&
         !m.implicit_viscosity;
}
// How many slabs the half lists ask for (fluid/neighbours/verlet_list.hpp): 0 for full lists;
// once: 1 (any number); automatic: 3D only, and at least kPairsOnceSlabs slabs (else the lists are
// full). Measured (same binary, docs/performance.md): 3D scenes of 11-64 slabs gain 1.10-1.24x on two
// threads; the 3D Poiseuille case, whose periodic depth makes too few slabs to share between the
// threads, ran 1.63x slower, and every 2D case tried 1.05-1.3x slower (half rows of 10-14 pairs
// leave 8-lane chunks half empty, and the per-particle passes weigh more).
inline constexpr std::size_t kPairsOnceSlabs = 8;
template <int D>
std::size_t pairs_once_slabs(const Model<D>& m) {
  if (m.pairs == PairEvaluation::both || !pairs_once_applies(m)) return 0;
  if (m.pairs == PairEvaluation::once) return 1;
  return D == 3 ? kPairsOnceSlabs : 0;
}

// Switches on the optional particle fields the model's terms use (the solver calls it once).
template <int D>
void activate_fields(const Model<D>& m, ParticleSet<D>& p) {
  MakeSet<AllTerms<D>, D>::activate(m, p);
}

}  // namespace hemosph::fluid::pair_terms

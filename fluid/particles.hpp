// SPDX-License-Identifier: MIT
// Particle storage: one array per field (structure of arrays), registered in a FieldRegistry.
// Indices [0, n_real) are the particles of the run; [n_real, n_total) are ghosts rebuilt at every
// neighbour update: first the halo of other ranks' particles (n_halo of them, each its own source,
// filled by the rank exchange: fluid/decomposition/rank_exchange.hpp), then the periodic images,
// each a shifted copy of image_source[k - n_real] (a particle of the run or a halo particle).
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "fluid/field_registry.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid {

enum class Kind : std::uint8_t { fluid = 0, boundary = 1 };

template <int D>
class ParticleSet {
 public:
  ParticleSet() {
    for (FieldBase* f : std::initializer_list<FieldBase*>{&position,
                                                          &velocity,
                                                          &density,
                                                          &pressure,
                                                          &mass,
                                                          &viscosity,
                                                          &kind,
                                                          &id,
                                                          &body,
                                                          &wall_normal,
                                                          &wall_distance,
                                                          &noslip_velocity,
                                                          &acceleration,
                                                          &density_rate,
                                                          &position_rate,
                                                          &position0,
                                                          &velocity0,
                                                          &density0,
                                                          &concentration_gradient,
                                                          &position_divergence,
                                                          &concentration,
                                                          &sps_stress,
                                                          &viscous_acceleration,
                                                          &solute,
                                                          &solute_rate,
                                                          &solute0,
                                                          &boundary_acceleration,
                                                          &compartment,
                                                          &membrane_normal,
                                                          &listed_position,
                                                          &twin})
      registry.add(*f);
    sps_stress.set_active(false);
    viscous_acceleration.set_active(false);
    noslip_velocity.set_active(false);
    concentration_gradient.set_active(false);
    position_divergence.set_active(false);
    concentration.set_active(false);
    solute.set_active(false);
    solute_rate.set_active(false);
    solute0.set_active(false);
    boundary_acceleration.set_active(false);
    compartment.set_active(false);
    membrane_normal.set_active(false);
    twin.set_active(false);
  }
  ParticleSet(const ParticleSet&) = delete;
  ParticleSet& operator=(const ParticleSet&) = delete;

  static constexpr unsigned kState = kSorted | kOutput | kCheckpoint | kImaged;
  Field<Vec<D>> position{"position", "m", kState};
  Field<Vec<D>> velocity{"velocity", "m/s", kState};
  Field<double> density{"density", "kg/m^3", kState};
  Field<double> pressure{"pressure", "Pa", kSorted | kOutput | kImaged};
  Field<double> mass{"mass", "kg", kSorted | kCheckpoint | kImaged};
  Field<double> viscosity{"dynamic_viscosity", "Pa*s", kSorted | kCheckpoint | kImaged};  // not with artificial
  Field<std::uint8_t> kind{"kind", "", kState};
  Field<std::uint32_t> id{"id", "", kState};
  Field<std::int32_t> body{"body", "", kState};  // owning body for boundary particles, -1 for fluid
  // Boundary particles: unit normal of the wall surface they sit behind (pointing into the fluid) and
  // their distance behind it; used by the no-slip velocity extrapolation of Morris et al. (1997),
  // the repulsive walls and the wall probes, and held only for them (hold_wall_geometry).
  Field<Vec<D>> wall_normal{"wall_normal", "", kSorted | kCheckpoint | kImaged};
  Field<double> wall_distance{"wall_distance", "m", kSorted | kCheckpoint | kImaged};
  // Wall velocity seen by the viscous term under the Adami et al. (2012) wall model.
  Field<Vec<D>> noslip_velocity{"noslip_velocity", "m/s", kImaged};
  // Rates of the last evaluation. For boundary particles `acceleration` is the force the fluid exerts
  // on them per unit of their mass (they do not move by it).
  Field<Vec<D>> acceleration{"acceleration", "m/s^2", kSorted};
  Field<double> density_rate{"density_rate", "kg/(m^3*s)", kSorted};
  // dx/dt: of fluid incl. XSPH (Eq. 3-8), from the last evaluation; of boundary particles their
  // motion, set by the body that owns them (zero for a surface that slides in place). Held only
  // where some particle moves otherwise than a fluid particle by its velocity and a boundary
  // particle not at all (XSPH, a body that moves its markers: hold_position_rate); motion() reads it.
  Field<Vec<D>> position_rate{"position_rate", "m/s", kSorted | kCheckpoint | kImaged};
  // Integrator state at the start of the step (symplectic) or the previous step (Verlet). The
  // symplectic corrector needs the start position only with position_rate (start_position_with_rate).
  Field<Vec<D>> position0{"position_start", "m", kSorted | kCheckpoint};
  Field<Vec<D>> velocity0{"velocity_start", "m/s", kSorted | kCheckpoint | kImaged};
  Field<double> density0{"density_start", "kg/m^3", kSorted | kCheckpoint};
  // Particle shifting (Lind et al. 2012): concentration gradient and divergence of position of the
  // last evaluation; the kernel sum C (1 inside uniform fluid, lower in voids and at free surfaces).
  Field<Vec<D>> concentration_gradient{"concentration_gradient", "1/m", kSorted};
  Field<double> position_divergence{"position_divergence", "", kSorted};
  Field<double> concentration{"concentration", "", kSorted | kOutput};
  // Sub-particle-scale stress (laminar_sps only).
  Field<Mat<D>> sps_stress{"sps_stress", "Pa", kImaged};
  // Implicit viscosity only: the viscous acceleration of the last solve, the next solve's warm start.
  Field<Vec<D>> viscous_acceleration{"viscous_acceleration", "m/s^2", kSorted | kCheckpoint};
  // A solute carried by the fluid particles (a drug: fluid/solute_diffusion.hpp), its rate of the
  // last evaluation and its value at the start of the step.
  Field<double> solute{"solute", "mol/m^3", kState};
  Field<double> solute_rate{"solute_rate", "mol/(m^3*s)", kSorted};
  Field<double> solute0{"solute_start", "mol/m^3", kSorted | kCheckpoint};
  // Fluid particles: the part of the last evaluation's acceleration that boundary particles (the
  // bodies' markers) exerted; the coupling ledger's fluid side (Model::track_boundary_force).
  Field<Vec<D>> boundary_acceleration{"boundary_acceleration", "m/s^2", kSorted};
  // Model::compartments: the fluid region a particle belongs to (0 outside every cell, c + 1 inside
  // cell c's membrane). Fluid particles of different compartments do not interact.
  Field<std::uint32_t> compartment{"compartment", "", kState};
  // Immersed membranes (coupling/immersed_boundary_peskin_2002.hpp): the normal of the membrane
  // node that weighs a fluid particle most, zero away from membranes; the particle shift is kept
  // tangential to it, so that shifting does not carry fluid through a membrane.
  Field<Vec<D>> membrane_normal{"membrane_normal", "", kSorted};

  // Where each particle was when the neighbour lists were last built (fluid/neighbours/verlet_list.hpp):
  // the lists hold while no particle has moved half their skin from here. In the checkpoint, so
  // that a restart builds the lists the stopped run had.
  Field<Vec<D>> listed_position{"listed_position", "m", kCheckpoint | kOptional};

  // Open boundaries (fluid/boundary/buffer_zones_tafuni_2018.hpp): the id of the copy a particle
  // left behind when it crossed a plane (kNoTwin: none); it goes if the particle crosses back.
  Field<std::uint32_t> twin{"twin", "", kSorted | kCheckpoint};

  FieldRegistry registry;
  std::size_t n_real = 0;
  std::size_t n_total = 0;
  std::vector<std::uint32_t> image_source;  // source index of each periodic image
  std::vector<Vec<D>> image_shift;          // and its position minus the source's
  // Several ranks: the first n_halo images are the halo (image_source[k] = n_real + k, shift 0),
  // and halo_refresh brings one field of theirs from the owners (refresh_images calls it first).
  std::size_t n_halo = 0;
  std::function<void(FieldBase&)> halo_refresh;

  bool is_fluid(std::size_t i) const { return kind[i] == static_cast<std::uint8_t>(Kind::fluid); }

  // How particle i moves (dx/dt): its position_rate where held, else a fluid particle's velocity and
  // a boundary particle's zero.
  Vec<D> motion(std::size_t i) const {
    if (position_rate.active()) return position_rate[i];
    return is_fluid(i) ? velocity[i] : Vec<D>::Zero();
  }
  // Holds position_rate from now on (a body that moves its markers was added), filled with the
  // motion so far, and the start position where the integrator then needs it.
  void hold_position_rate() {
    if (position_rate.active()) return;
    position_rate.set_active(true);
    position_rate.resize(n_total);
    for (std::size_t i = 0; i < n_total; ++i) position_rate[i] = is_fluid(i) ? velocity[i] : Vec<D>::Zero();
    if (start_position_with_rate && !position0.active()) {
      position0.set_active(true);
      position0.resize(n_total);
      for (std::size_t i = 0; i < n_total; ++i) position0[i] = position[i];
    }
  }
  bool start_position_with_rate = false;  // set by the solver (the symplectic scheme)
  // Holds wall_normal and wall_distance (zero until the bodies' seeds set them): asked by the
  // solver before any particle is added, for the terms and the probes that read them.
  void hold_wall_geometry() {
    if (wall_normal.active()) return;
    wall_normal.set_active(true);
    wall_distance.set_active(true);
    wall_normal.resize(n_total);
    wall_distance.resize(n_total);
    for (std::size_t i = 0; i < n_total; ++i) wall_normal[i] = Vec<D>::Zero(), wall_distance[i] = 0.0;
  }

  // Appends one particle of the run (not an image); returns its index.
  std::size_t add(Kind k, const Vec<D>& x, double m, double rho, double mu, std::int32_t body_id = -1) {
    const std::size_t i = n_real;
    set_real_count(n_real + 1);
    position[i] = x;
    velocity[i] = Vec<D>::Zero();
    density[i] = rho;
    pressure[i] = 0.0;
    mass[i] = m;
    if (viscosity.active()) viscosity[i] = mu;
    kind[i] = static_cast<std::uint8_t>(k);
    id[i] = static_cast<std::uint32_t>(i);
    body[i] = body_id;
    if (twin.active()) twin[i] = 0xffffffffu;  // none (kNoTwin)
    if (wall_normal.active()) {
      wall_normal[i] = Vec<D>::Zero();
      wall_distance[i] = 0.0;
    }
    acceleration[i] = Vec<D>::Zero();
    density_rate[i] = 0.0;
    if (position_rate.active()) position_rate[i] = Vec<D>::Zero();
    // The integrator's start-of-step state (not always held: Solver).
    if (position0.active()) position0[i] = x;
    velocity0[i] = Vec<D>::Zero();
    density0[i] = rho;
    return i;
  }

  // Appends a copy of particle src of the run (every field; the caller gives it its id and place);
  // returns its index. The images are dropped: the next neighbour rebuild makes them again.
  std::size_t append_copy(std::size_t src) {
    const std::size_t i = n_real;
    set_real_count(n_real + 1);
    registry.copy_row(i, src);
    return i;
  }
  // Keeps only the particles `kept` (ascending indices of the run), dropping the others and the images.
  void keep(const std::vector<std::uint32_t>& kept) {
    n_halo = 0;
    image_source.clear();
    image_shift.clear();
    registry.keep_rows(kept);
    n_real = n_total = kept.size();
  }

  void set_real_count(std::size_t n) {
    n_real = n;
    n_total = n;
    n_halo = 0;
    image_source.clear();
    image_shift.clear();
    registry.resize(n);
  }

  // Bytes of the images' bookkeeping (their sources, shifts and the copy's index scratch).
  std::size_t image_bytes() const {
    return (image_source.capacity() + image_scratch_.capacity() + image_scratch_source_.capacity()) *
               sizeof(std::uint32_t) +
           image_shift.capacity() * sizeof(Vec<D>);
  }

  // Drops the images and appends a new set; the caller fills their fields through copy_images().
  void resize_images(std::size_t n_images) {
    n_total = n_real + n_images;
    n_halo = std::min(n_halo, n_images);
    image_source.resize(n_images);
    image_shift.resize(n_images);
    registry.resize(n_total);
  }
  // Copies one field from the sources to their images (after a pass that changed it): the halo's
  // from the other ranks first.
  template <class T>
  void refresh_images(Field<T>& f) {
    if (n_halo > 0 && halo_refresh) halo_refresh(f);
    for (std::size_t k = n_halo; k < image_source.size(); ++k) f[n_real + k] = f[image_source[k]];
  }
  // Fills images [first, first + sources.size()) from their sources: every imaged field copied,
  // the position shifted.
  void copy_images(std::size_t first, const std::vector<std::uint32_t>& sources, const std::vector<Vec<D>>& shifts) {
    std::vector<std::uint32_t>& dst = image_scratch_;
    dst.resize(sources.size());
    for (std::size_t k = 0; k < sources.size(); ++k) {
      dst[k] = static_cast<std::uint32_t>(n_real + first + k);
      image_source[first + k] = sources[k];
      image_shift[first + k] = shifts[k];
    }
    registry.copy_imaged(dst, sources);
    for (std::size_t k = 0; k < sources.size(); ++k) position[dst[k]] = position[sources[k]] + shifts[k];
  }
  // Every image again from its source (the sources moved and changed; the images stay as they are
  // listed): every imaged field copied, the position shifted. The halo is the exchange's (it comes
  // first: the images of halo particles copy it).
  void refresh_all_images() {
    std::vector<std::uint32_t>& dst = image_scratch_;
    const std::size_t m = image_source.size() - n_halo;
    if (n_halo > 0)
      image_scratch_source_.assign(image_source.begin() + static_cast<std::ptrdiff_t>(n_halo), image_source.end());
    const std::vector<std::uint32_t>& src = n_halo > 0 ? image_scratch_source_ : image_source;
    dst.resize(m);
    for (std::size_t k = 0; k < m; ++k) dst[k] = static_cast<std::uint32_t>(n_real + n_halo + k);
    registry.copy_imaged(dst, src);
    const auto n = static_cast<std::int64_t>(m);
// An image's position (read, shift, write) costs about what eight scalar field copies do.
#pragma omp parallel for schedule(static) if (parallel_light_loop(n * 8))
    for (std::int64_t k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      position[dst[i]] = position[src[i]] + image_shift[n_halo + i];
    }
  }

 private:
  std::vector<std::uint32_t> image_scratch_;
  std::vector<std::uint32_t> image_scratch_source_;  // refresh_all_images: the sources past the halo
};

}  // namespace hemosph::fluid

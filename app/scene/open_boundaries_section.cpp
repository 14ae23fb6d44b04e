// SPDX-License-Identifier: MIT
// `open_boundaries`: the inlet and the outlet of an open axis (fluid/boundary/open_boundary.hpp) and
// their buffer zones' particles, placed as copies of the fluid's first and last lattice layer
// repeated outward, one spacing apart, over the buffer thickness (the kernel support). The buffers'
// values are then the method's (fluid/boundary/buffer_zones_tafuni_2018.hpp).
#include <fmt/format.h>

#include <cmath>

#include "app/case/vectors.hpp"
#include "app/scene/draft.hpp"

namespace hemosph::app::scene {

template <int D>
void read_open_boundaries(const CaseReader& r, Draft<D>& d) {
  const Geometry<D>& geo = d.geometry;
  if (geo.open_axis < 0) return;
  fluid::OpenBoundary<D> ob;
  const int axis = geo.open_axis;
  ob.axis = axis;
  ob.inlet = geo.domain.lo[axis];
  ob.outlet = geo.domain.hi[axis];
  ob.buffer = geo.open_buffer;
  ob.mean_speed = r.quantity("open_boundaries.inlet.mean_speed");
  ob.amplitude = r.quantity("open_boundaries.inlet.amplitude");
  ob.period = r.quantity("open_boundaries.inlet.period");
  ob.phase = r.quantity("open_boundaries.inlet.phase");
  if (std::abs(ob.amplitude) > ob.mean_speed)
    r.fail("open_boundaries.inlet.amplitude",
           fmt::format("|{:g}| m/s exceeds the mean speed {:g} m/s: the inlet would draw fluid out (backflow through "
                       "an inlet is not modelled)",
                       ob.amplitude, ob.mean_speed));
  if (!(ob.mean_speed > 0.0)) r.fail("open_boundaries.inlet.mean_speed", "must be positive: nothing would enter");
  // Gauge here; choose_sound_speed adds the background pressure once it is read.
  ob.outlet_pressure = r.quantity("open_boundaries.outlet.pressure");
  if (r.choice("open_boundaries.inlet.profile") == "parabolic") {
    ob.profile = fluid::InletProfile::parabolic;
    // A channel: walls on both sides of exactly one cross axis, the others periodic.
    int walled = -1, count = 0;
    for (int a = 0; a < D; ++a) {
      if (a == axis) continue;
      if (geo.walled_both[static_cast<std::size_t>(a)])
        walled = a, ++count;
      else if (!geo.domain.periodic[static_cast<std::size_t>(a)])
        r.fail("open_boundaries.inlet.profile",
               fmt::format("parabolic needs walls on both sides of the cross axis {} or that axis periodic; give "
                           "profile: uniform",
                           axis_name(a)));
    }
    if (count != 1)
      r.fail("open_boundaries.inlet.profile",
             fmt::format("parabolic is the profile of a channel, walls on both sides of exactly one cross axis (here "
                         "{}); give profile: uniform",
                         count));
    ob.across = walled;
    ob.centre = 0.5 * (geo.domain.lo + geo.domain.hi);
    ob.half_width = 0.5 * (geo.domain.hi[walled] - geo.domain.lo[walled]);
  }
  d.model.open_boundary = ob;
}

template <int D>
void place_buffers(const CaseReader&, Draft<D>& d, Scene<D>& S) {
  const auto& ob = d.model.open_boundary;
  if (!ob) return;
  fluid::ParticleSet<D>& p = S.solver->particles();
  const double dp = d.model.dp;
  const int layers = static_cast<int>(std::lround(ob->buffer / dp));
  const double rho_out = fluid::eos_density(d.model.eos, ob->outlet_pressure);
  const std::size_t n_fluid = p.n_real;
  for (std::size_t i = 0; i < n_fluid; ++i) {
    const double x = p.position[i][ob->axis];
    const bool first = x<ob->inlet + dp, last = x> ob->outlet - dp;
    for (int k = 1; k <= layers; ++k) {
      if (first) {
        fluid::Vec<D> y = p.position[i];
        y[ob->axis] -= k * dp;
        const std::size_t j = p.add(fluid::Kind::boundary, y, p.mass[i], p.density[i], d.mu(), fluid::kInletBuffer);
        p.velocity[j] = ob->inlet_velocity(y, 0.0);
      }
      if (last) {
        fluid::Vec<D> y = p.position[i];
        y[ob->axis] += k * dp;
        const std::size_t j = p.add(fluid::Kind::boundary, y, p.mass[i], rho_out, d.mu(), fluid::kOutletBuffer);
        p.velocity[j] = p.velocity[i];
      }
    }
  }
  for (std::size_t i = n_fluid; i < p.n_real; ++i) {
    if (p.position_rate.active()) p.position_rate[i] = p.velocity[i];
    p.velocity0[i] = p.velocity[i];
  }
  S.notes.push_back(
      fmt::format("open boundaries along {}: inlet and outlet buffers of {} layers ({:g} m), {} particles",
                  axis_name(ob->axis), layers, ob->buffer, p.n_real - n_fluid));
}

template void read_open_boundaries<2>(const CaseReader&, Draft<2>&);
template void read_open_boundaries<3>(const CaseReader&, Draft<3>&);
template void place_buffers<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void place_buffers<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene

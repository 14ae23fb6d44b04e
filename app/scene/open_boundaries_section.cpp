// SPDX-License-Identifier: MIT
// `open_boundaries`: the inlet and the outlet of an open axis of a box, or of a vessel along x
// (fluid/boundary/open_boundary.hpp), and
// their buffer zones' particles, placed as copies of the fluid's first and last lattice layer
// repeated outward, one spacing apart, over the buffer thickness (the kernel support). The buffers'
// values are then the method's (fluid/boundary/buffer_zones_tafuni_2018.hpp).
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <optional>

#include "app/case/vectors.hpp"
#include "app/case/waveform.hpp"
#include "app/scene/draft.hpp"
#include "app/validation/womersley.hpp"

namespace hemosph::app::scene {
namespace {

// Harmonics kept of a tabulated inlet waveform (the heartbeat's shape needs about ten).
constexpr int kWaveformHarmonics = 24;

// The inlet's cross-section: a vessel's (pi R0^2 in 3D; 2 R0 per unit depth in 2D) or the box's
// extent across the open axis (per unit depth in 2D).
template <int D>
double inlet_area(const Geometry<D>& geo, int axis) {
  if (geo.vessel) return D == 3 ? std::numbers::pi * geo.vessel->radius * geo.vessel->radius : 2.0 * geo.vessel->radius;
  double area = 1.0;
  for (int a = 0; a < D; ++a)
    if (a != axis) area *= geo.domain.hi[a] - geo.domain.lo[a];
  return area;
}

// A mean flow rate given instead of the mean speed: open_boundaries.inlet.flow_rate (m^3/s) in 3D,
// flow_rate_per_depth (m^2/s) in 2D, the mean speed then being the rate over the inlet's area.
template <int D>
std::optional<double> inlet_flow_rate(const CaseReader& r) {
  const char* key = D == 3 ? "open_boundaries.inlet.flow_rate" : "open_boundaries.inlet.flow_rate_per_depth";
  const char* other = D == 3 ? "open_boundaries.inlet.flow_rate_per_depth" : "open_boundaries.inlet.flow_rate";
  if (r.has(other)) r.fail(other, fmt::format("is the {}D key; in this {}D case give {}", D == 3 ? 2 : 3, D, key));
  if (!r.has(key)) return std::nullopt;
  if (r.has("open_boundaries.inlet.mean_speed"))
    r.fail(key, "contradicts open_boundaries.inlet.mean_speed: give the flow rate or the mean speed (rate / area)");
  return r.quantity(key);
}

// The inflow's mean speed over time: a tabulated waveform (its mean and first harmonics, of the
// piecewise-linear table) or the mean speed with a sine.
template <int D>
void read_inflow(const CaseReader& r, fluid::OpenBoundary<D>& ob, double area) {
  ob.period = r.quantity("open_boundaries.inlet.period");
  if (auto file = r.optional_text("open_boundaries.inlet.waveform")) {
    for (const char* other : {"open_boundaries.inlet.mean_speed", "open_boundaries.inlet.amplitude",
                              "open_boundaries.inlet.flow_rate", "open_boundaries.inlet.flow_rate_per_depth"})
      if (r.has(other)) r.fail(other, "contradicts open_boundaries.inlet.waveform: give either the waveform or it");
    fluid::Forcing<D> table;  // its linear interpolation, wrapping around the period
    table.period = ob.period;
    read_table(r, "open_boundaries.inlet.waveform", (std::filesystem::path(r.directory()) / *file).string(), ob.period,
               "s, m/s", table.table_time, table.table_value);
    const int samples = 4096;
    ob.harmonics.assign(kWaveformHarmonics, 0.0);
    ob.mean_speed = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double t = (k + 0.5) * ob.period / samples, u = table.shape(t)[0];
      ob.mean_speed += u / samples;
      for (int n = 1; n <= kWaveformHarmonics; ++n)
        ob.harmonics[static_cast<std::size_t>(n - 1)] += 2.0 * u / samples * std::polar(1.0, -n * ob.omega() * t);
    }
  } else {
    ob.mean_speed = r.quantity("open_boundaries.inlet.mean_speed");
    if (auto q = inlet_flow_rate<D>(r)) ob.mean_speed = *q / area;
    ob.set_sine(r.quantity("open_boundaries.inlet.amplitude"), r.quantity("open_boundaries.inlet.phase"));
  }
  if (ob.mean_speed == 0.0 && ob.harmonics.empty())
    r.fail("open_boundaries.inlet.mean_speed", "and open_boundaries.inlet.amplitude are both zero: nothing would flow");
}

// The parabola's cross-section: a vessel's (the channel of half-width R0 about y = 0 in 2D, the
// tube of radius R0 about the x axis in 3D), or a box's channel, walled on both sides of exactly one
// cross axis, the others periodic.
template <int D>
void read_cross_section(const CaseReader& r, const Geometry<D>& geo, fluid::OpenBoundary<D>& ob) {
  ob.profile = fluid::InletProfile::parabolic;
  if (geo.vessel) {
    ob.tube = D == 3;
    ob.across = 1;
    ob.centre = fluid::Vec<D>::Zero();
    ob.half_width = geo.vessel->radius;
    return;
  }
  int walled = -1, count = 0;
  for (int a = 0; a < D; ++a) {
    if (a == ob.axis) continue;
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

// Womersley's profile per harmonic n, at alpha sqrt(n), alpha = R sqrt(omega / nu), per unit mean
// speed (its cross-section mean is 1), over 257 points across the radius.
template <int D>
void tabulate_womersley(fluid::OpenBoundary<D>& ob, double nu) {
  ob.profile = fluid::InletProfile::womersley;
  const auto g = ob.tube ? womersley::Geometry::pipe : womersley::Geometry::channel;
  for (std::size_t n = 1; n <= ob.harmonics.size(); ++n) {
    const double alpha = ob.half_width * std::sqrt(static_cast<double>(n) * ob.omega() / nu);
    const std::complex<double> q = womersley::flow_rate(g, alpha);
    std::vector<std::complex<double>> Z;
    const int m = 257;
    for (int k = 0; k < m; ++k) Z.push_back((ob.tube ? 2.0 : 1.5) * womersley::velocity(g, alpha, k / (m - 1.0)) / q);
    ob.oscillation_shapes.push_back(std::move(Z));
  }
}

}  // namespace

template <int D>
void read_open_boundaries(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  const Geometry<D>& geo = d.geometry;
  if (geo.open_axis < 0) return;
  fluid::OpenBoundary<D> ob;
  ob.axis = geo.open_axis;
  if (r.choice("open_boundaries.inlet.side") == "max") {
    if (geo.vessel)
      r.fail("open_boundaries.inlet.side",
             "a vessel's inlet is at x = 0 (side: min); flip the vessel's stenosis instead");
    ob.direction = -1.0;
  }
  // Along the flow: the inlet plane is the side the fluid enters through.
  ob.inlet = ob.direction > 0.0 ? geo.domain.lo[ob.axis] : -geo.domain.hi[ob.axis];
  ob.outlet = ob.direction > 0.0 ? geo.domain.hi[ob.axis] : -geo.domain.lo[ob.axis];
  ob.buffer = geo.open_buffer;
  read_inflow(r, ob, inlet_area(geo, ob.axis));
  compress_inlet(r, d, ob, S);
  // Gauge here; choose_sound_speed adds the background pressure once it is read.
  ob.outlet_pressure = r.quantity("open_boundaries.outlet.pressure");
  ob.non_reflecting = r.boolean("open_boundaries.outlet.non_reflecting");
  const std::string profile = r.choice("open_boundaries.inlet.profile");
  if (profile != "uniform") read_cross_section(r, geo, ob);
  if (profile == "womersley") tabulate_womersley(ob, d.nu);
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
    const double x = ob->along(p.position[i]);
    const bool first = x<ob->inlet + dp, last = x> ob->outlet - dp;
    for (int k = 1; k <= layers; ++k) {
      if (first) {
        fluid::Vec<D> y = p.position[i];
        y[ob->axis] -= ob->direction * k * dp;
        const std::size_t j = p.add(fluid::Kind::boundary, y, p.mass[i], p.density[i], d.mu(), fluid::kInletBuffer);
        p.velocity[j] = ob->inlet_velocity(y, 0.0);
      }
      if (last) {
        fluid::Vec<D> y = p.position[i];
        y[ob->axis] += ob->direction * k * dp;
        const std::size_t j = p.add(fluid::Kind::boundary, y, p.mass[i], rho_out, d.mu(), fluid::kOutletBuffer);
        p.velocity[j] = p.velocity[i];
      }
    }
  }
  for (std::size_t i = n_fluid; i < p.n_real; ++i) {
    if (p.position_rate.active()) p.position_rate[i] = p.velocity[i];
    p.velocity0[i] = p.velocity[i];
  }
  S.notes.push_back(fmt::format(
      "open boundaries along {}: inlet at {}_{}, inlet and outlet buffers of {} layers ({:g} m), {} particles",
      axis_name(ob->axis), axis_name(ob->axis), ob->direction > 0.0 ? "min" : "max", layers, ob->buffer,
      p.n_real - n_fluid));
}

template void read_open_boundaries<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void read_open_boundaries<3>(const CaseReader&, Draft<3>&, Scene<3>&);
template void place_buffers<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void place_buffers<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene

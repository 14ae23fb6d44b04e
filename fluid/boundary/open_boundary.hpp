// SPDX-License-Identifier: MIT
// An open flow axis: an inlet at its lower side where a velocity profile enters and an outlet at its
// upper side held at a pressure, each a buffer zone of particles outside the domain
// (fluid/boundary/buffer_zones_tafuni_2018.hpp moves them, converts and extrapolates). This is the
// description the scene sets in Model::open_boundary; plain data, no particles.
#pragma once
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <vector>

#include "fluid/vec.hpp"

namespace hemosph::fluid {

// Body ids of the buffers' particles (boundary kind; walls and obstacles have ids >= 0, fluid -1).
inline constexpr std::int32_t kInletBuffer = -2;
inline constexpr std::int32_t kOutletBuffer = -3;
inline bool is_buffer(std::int32_t body) { return body == kInletBuffer || body == kOutletBuffer; }

enum class InletProfile : std::uint8_t {
  uniform,    // the mean speed everywhere across the inlet
  parabolic,  // fully developed laminar flow of that mean: 3/2 U (1 - s^2) in a channel, 2 U (1 - s^2) in a tube
  womersley,  // the parabola for the steady part, Womersley's (1955) profile for the oscillating part
};

template <int D>
struct OpenBoundary {
  int axis = 0;                      // the flow axis; inlet at the domain's lower side, outlet at its upper
  double inlet = 0.0, outlet = 0.0;  // the planes (m)
  double buffer = 0.0;               // thickness of each buffer zone (m): at least the kernel support
  double margin = 0.0;               // how far past a plane a particle may go before it is converted (m)

  InletProfile profile = InletProfile::uniform;
  // The profile's cross-section: walls at centre +- half_width along `across` (a channel), or a tube
  // of that radius around the line through `centre` along the axis (tube).
  bool tube = false;
  int across = 1;
  Vec<D> centre = Vec<D>::Zero();
  double half_width = 1.0;
  // Mean speed through the inlet, U(t) = mean + amplitude sin(2 pi t / period + phase) (m/s).
  double mean_speed = 0.0, amplitude = 0.0, period = 0.8, phase = 0.0;
  // womersley: the oscillating part's profile per unit mean speed, as a complex amplitude Z(s) at
  // s = k / (n - 1), k = 0..n-1 (the mean of Z over the cross-section is 1): the velocity of that
  // part is Re{Z(s) (-i amplitude) e^{i (omega t + phase)}} = amplitude sin(omega t + phase) for a
  // flat Z = 1. Tabulated by the scene (app/validation/womersley.hpp computes it).
  std::vector<std::complex<double>> oscillation_shape;
  // The outlet's pressure as the pressure field reads it (fluid.background_pressure included), Pa.
  double outlet_pressure = 0.0;

  double mean_speed_at(double t) const {
    return mean_speed + amplitude * std::sin(2.0 * std::numbers::pi * t / period + phase);
  }
  // The normalised distance from the profile's centre line, 0 on it and 1 at the wall.
  double radial(const Vec<D>& x) const {
    if (!tube) return std::abs(x[across] - centre[across]) / half_width;
    double r2 = 0.0;
    for (int a = 0; a < D; ++a)
      if (a != axis) r2 += (x[a] - centre[a]) * (x[a] - centre[a]);
    return std::sqrt(r2) / half_width;
  }
  // The prescribed inlet velocity at x and time t.
  Vec<D> inlet_velocity(const Vec<D>& x, double t) const {
    double u = mean_speed_at(t);
    if (profile == InletProfile::parabolic) {
      const double s = std::min(radial(x), 1.0);
      u *= (tube ? 2.0 : 1.5) * (1.0 - s * s);
    } else if (profile == InletProfile::womersley) {
      const double s = std::min(radial(x), 1.0);
      const auto n = oscillation_shape.size();
      const double f = s * static_cast<double>(n - 1);
      const std::size_t k = std::min(static_cast<std::size_t>(f), n - 2);
      const double w = f - static_cast<double>(k);
      const std::complex<double> Z = (1.0 - w) * oscillation_shape[k] + w * oscillation_shape[k + 1];
      const std::complex<double> e = std::polar(1.0, 2.0 * std::numbers::pi * t / period + phase);
      u = mean_speed * (tube ? 2.0 : 1.5) * (1.0 - s * s) +
          amplitude * std::real(std::complex<double>(0.0, -1.0) * Z * e);
    }
    Vec<D> v = Vec<D>::Zero();
    v[axis] = u;
    return v;
  }
};

// What crossed the planes so far: the fluid mass that entered at the inlet (net of backflow) and
// left at the outlet (net of what came back), and the particles the buffers made and removed.
struct OpenBoundaryLedger {
  double mass_in = 0.0, mass_out = 0.0;  // kg (per unit depth in 2D: mass is per unit depth there)
  std::uint64_t entered = 0, left = 0, created = 0, removed = 0;
  std::uint32_t next_id = 0;    // the id the next created particle gets (ids stay unique)
  std::uint64_t transfers = 0;  // how often particles were converted (each forces a list rebuild)
};

}  // namespace hemosph::fluid

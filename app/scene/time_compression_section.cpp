// SPDX-License-Identifier: MIT
// Time compression of a quasi-steady pulse (docs/time_compression.md): the body force's pulse
// (body_force.time_compression) or the open inlet's inflow (open_boundaries.inlet.time_compression)
// runs with period T / K. Allowed only while the flow still follows it quasi-steadily: the
// compressed Womersley number R sqrt(K omega / nu) under its bound, and cells, where there are any,
// responding within a tenth of the compressed period. Probes add the physical time K t.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "app/scene/draft.hpp"

namespace hemosph::app::scene {
namespace {

// Cells must follow the compressed pulse: their slowest response, the membrane's viscous relaxation
// eta_m / mu_s or the elastic response of the cell in the fluid mu D / mu_s (D = 7.8 um), at most a
// tenth of the compressed period.
template <int D>
void check_cells_follow(const CaseReader& r, const Draft<D>& d, const std::string& key, double period, double K) {
  const double mu_s = r.quantity("cell.shear_modulus") * r.quantity("cell.modulus_scale");
  const double t_viscous = r.quantity("cell.membrane_viscosity") / mu_s;
  const double t_elastic = d.nu * d.model.rho0 * 7.8e-6 / mu_s;
  const double t_cell = std::max(t_viscous, t_elastic);
  if (K > period / (10.0 * t_cell))
    r.fail(key,
           fmt::format("= {:g} runs the pulse with period {:.3g} s, under 10 times the cells' response time {:.3g} s "
                       "({}): the cells could not follow it; the largest factor is {:.4g}",
                       K, period / K, t_cell,
                       t_viscous >= t_elastic ? "membrane viscosity / shear modulus"
                                              : "plasma viscosity x cell diameter / shear modulus",
                       period / (10.0 * t_cell)));
}

// The factor K of `key` for a pulse (`pulse` names what it needs) of `period`, checked against the Womersley bound
// `bound_key` and the cells; 1 where the case gives none. A factor other than 1 is recorded in the
// scene (K, the physical period, a note) for the probes' physical time.
template <int D>
double compression_factor(const CaseReader& r, const Draft<D>& d, Scene<D>& S, const std::string& key,
                          const std::string& bound_key, const char* pulse, bool pulsatile, double period) {
  const double K = r.quantity(key);
  if (K == 1.0) return 1.0;
  if (!pulsatile) r.fail(key, fmt::format("needs {} to compress", pulse));
  const Geometry<D>& geo = d.geometry;
  const double R = geo.vessel ? geo.vessel->radius : 0.5 * geo.gap;
  if (!std::isfinite(R) || !(d.nu > 0.0))
    r.fail(key,
           "needs a channel or pipe (a vessel, or walls on both sides of one axis) and "
           "a viscosity: its error is that of the Womersley response");
  const double alpha = R * std::sqrt(2.0 * std::numbers::pi / period / d.nu);
  const double bound = r.quantity(bound_key);
  if (alpha * std::sqrt(K) > bound)
    r.fail(key,
           fmt::format("= {:g} raises the Womersley number from {:.3g} to {:.3g}, above {} = {:g}: the flow "
                       "would no longer be quasi-steady; {}",
                       K, alpha, alpha * std::sqrt(K), bound_key, bound,
                       alpha < bound ? fmt::format("the largest factor allowed is {:.4g}", std::pow(bound / alpha, 2))
                                     : std::string("this flow is not quasi-steady even uncompressed: no "
                                                   "compression is allowed")));
  if (r.has("cells")) check_cells_follow(r, d, key, period, K);
  S.run.time_compression = K;
  S.run.physical_period = period;
  S.notes.push_back(
      fmt::format("time compression {:g}: the {:g} s pulse runs with period {:.4g} s (Womersley {:.3g} "
                  "-> {:.3g})",
                  K, period, period / K, alpha, alpha * std::sqrt(K)));
  return K;
}

}  // namespace

template <int D>
void compress_body_force(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  fluid::Model<D>& m = d.model;
  if (S.run.time_compression != 1.0) {
    if (r.quantity("body_force.time_compression") != 1.0)
      r.fail("body_force.time_compression",
             "contradicts open_boundaries.inlet.time_compression: compress the inflow or the body force, not both");
    return;  // the inlet's pulse is compressed, the physical period is its
  }
  S.run.physical_period = m.body_force.period;
  const double K = compression_factor(r, d, S, "body_force.time_compression", "body_force.max_compressed_womersley",
                                      "a pulsatile forcing (body_force.amplitude or a waveform)",
                                      m.body_force.periodic(), m.body_force.period);
  if (K == 1.0) return;
  m.body_force.period /= K;
  for (double& t : m.body_force.table_time) t /= K;
}

template <int D>
void compress_inlet(const CaseReader& r, const Draft<D>& d, fluid::OpenBoundary<D>& ob, Scene<D>& S) {
  const double K = compression_factor(
      r, d, S, "open_boundaries.inlet.time_compression", "open_boundaries.inlet.max_compressed_womersley",
      "an oscillating inflow (open_boundaries.inlet.amplitude or a waveform)", !ob.harmonics.empty(), ob.period);
  if (K == 1.0) return;
  ob.period /= K;  // the harmonics are the waveform's Fourier coefficients over the period: unchanged
}

template void compress_body_force<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void compress_body_force<3>(const CaseReader&, Draft<3>&, Scene<3>&);
template void compress_inlet<2>(const CaseReader&, const Draft<2>&, fluid::OpenBoundary<2>&, Scene<2>&);
template void compress_inlet<3>(const CaseReader&, const Draft<3>&, fluid::OpenBoundary<3>&, Scene<3>&);

}  // namespace hemosph::app::scene

// SPDX-License-Identifier: MIT
#include "app/output/vessel_probe.hpp"

#include "app/output/csv_resume.hpp"
#include "app/output/rank_sums.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "app/errors.hpp"

namespace hemosph::app {

template <int D>
VesselProbe<D>::VesselProbe(const std::string& dir, const Scene<D>& s, int bins, std::optional<double> reference,
                            std::optional<double> resume_series, std::optional<double> resume_profile)
    : bins_(bins), reference_(reference), writes_(RankSums<D>(*s.solver).writes()) {
  const auto& v = *s.layout.vessel;
  length_ = v.length;
  dx_ = length_ / bins_;
  auto bin_of = [&](double x) {
    const double u = x - length_ * std::floor(x / length_);
    return std::min(bins_ - 1, static_cast<int>(u / dx_));
  };
  if (v.s0 > 0.0) {
    up_bin_ = bin_of(v.center - 0.5 * v.stenosis_length);
    down_bin_ = bin_of(v.center + 0.5 * v.stenosis_length - 1e-12 * length_);
  } else {
    up_bin_ = bin_of(0.25 * length_);
    down_bin_ = bin_of(0.75 * length_);
  }
  namespace fs = std::filesystem;
  if (!writes_) return;
  if (resume_series) {
    reopen_csv_after(series_, (fs::path(dir) / "vessel.csv").string(), *resume_series);
    reopen_csv_after(profile_, (fs::path(dir) / "wall_profile.csv").string(), resume_profile.value_or(*resume_series));
    return;
  }
  series_.open(fs::path(dir) / "vessel.csv");
  profile_.open(fs::path(dir) / "wall_profile.csv");
  if (!series_ || !profile_) throw OutputError("cannot write vessel.csv / wall_profile.csv in " + dir);
  const char* per = D == 2 ? " per m of depth" : "";
  series_ << "# hemosph vessel probes of " << s.run.name << "; flow rate in m^" << (D == 2 ? "2" : "3") << "/s" << per
          << "; pressures in Pa"
          << (reference_ ? fmt::format(", outlet bin at {:g} Pa", *reference_) : ", relative (WCSPH)")
          << "; pressure drop between the bins at x = " << (up_bin_ + 0.5) * dx_ << " and " << (down_bin_ + 0.5) * dx_
          << " m\n";
  series_ << "time_s,flow_rate,mean_velocity_m_s,pressure_drop_Pa,peak_wall_pressure_Pa,peak_wall_pressure_x_m,"
             "max_wall_shear_stress_Pa,driving_force_m_s2,pressure_noise_Pa,void_fraction,inlet_mean_speed_m_s,"
             "peak_bin_wall_pressure_Pa\n";
  profile_ << "# hemosph wall profile of " << s.run.name << ": " << bins_ << " axial bins of " << dx_ << " m\n";
  profile_ << "time_s,x_m,wall_pressure_mean_Pa,wall_pressure_peak_Pa,wall_normal_stress_Pa,wall_shear_stress_Pa,"
              "fluid_pressure_mean_Pa,flow_rate\n";
}

// The bins of every rank's particles (each rank its own: the halo is not counted), their means and
// stresses, the pressures shifted to the reference.
template <int D>
void VesselProbe<D>::finish(Bins& b, const Scene<D>& s) const {
  const auto& m = s.solver->model();
  const double gradient = m.body_force.slab ? 0.0 : m.rho0 * m.body_force.at(s.solver->time())[0];
  const bool open = m.open_boundary.has_value();
  const RankSums<D> ranks(*s.solver);
  for (auto* vec : {&b.p_sum, &b.n_first, &b.normal, &b.shear, &b.fluid_p, &b.fluid_n, &b.flux}) ranks.sum(*vec);
  ranks.max(b.p_peak);
  // The reference is the outlet's absolute pressure: with open ends the prescribed outlet pressure
  // (the fluid is held there), else the mean of the last bin (the periodic segment's outlet).
  const std::size_t last = static_cast<std::size_t>(bins_ - 1);
  double shift = 0.0;
  if (reference_ && open)
    shift = *reference_ - m.open_boundary->outlet_pressure;
  else if (reference_ && b.fluid_n[last] > 0)
    shift = *reference_ - b.fluid_p[last] / b.fluid_n[last];
  for (std::size_t k = 0; k < static_cast<std::size_t>(bins_); ++k) {
    b.p_sum[k] = b.n_first[k] > 0 ? b.p_sum[k] / b.n_first[k] + shift : std::nan("");
    b.p_peak[k] = b.p_peak[k] > -1e299 ? b.p_peak[k] + shift : std::nan("");  // nan: no wall, or corners only
    b.normal[k] = b.normal[k] / b.area[k] + gradient * (length_ - b.x[k]) + shift;
    b.shear[k] /= b.area[k];
    b.fluid_p[k] = b.fluid_n[k] > 0 ? b.fluid_p[k] / b.fluid_n[k] + shift : std::nan("");
    b.flux[k] /= dx_;
  }
}

template <int D>
typename VesselProbe<D>::Bins VesselProbe<D>::measure(const Scene<D>& s) const {
  const auto& v = *s.layout.vessel;
  const auto& p = s.solver->particles();
  const double dp = s.solver->model().dp;
  Bins b;
  for (auto* vec : {&b.x, &b.area, &b.p_sum, &b.n_first, &b.normal, &b.shear, &b.fluid_p, &b.fluid_n, &b.flux})
    vec->assign(static_cast<std::size_t>(bins_), 0.0);
  b.p_peak.assign(static_cast<std::size_t>(bins_), -1e300);
  // Wall area of each bin: integral of (2 or 2 pi R) sqrt(1 + R'^2) dx (per unit depth in 2D).
  for (int k = 0; k < bins_; ++k) {
    const int m = 50;
    for (int q = 0; q < m; ++q) {
      const double x = (k + (q + 0.5) / m) * dx_;
      const double perimeter = D == 2 ? 2.0 : 2.0 * std::numbers::pi * v.R(x);
      b.area[static_cast<std::size_t>(k)] += perimeter * std::sqrt(1.0 + v.dR(x) * v.dR(x)) * dx_ / m;
    }
    b.x[static_cast<std::size_t>(k)] = (k + 0.5) * dx_;
  }
  auto bin_of = [&](double x) {
    const double u = x - length_ * std::floor(x / length_);
    return static_cast<std::size_t>(std::min(bins_ - 1, static_cast<int>(u / dx_)));
  };
  const fluid::Vec<D> axis = fluid::Vec<D>::Unit(0);
  // A driving force on all fluid stands for the mean pressure gradient of the long vessel the
  // segment belongs to: the physical pressure is the SPH pressure plus rho0 F (L - x), falling
  // towards the outlet x = L. (With an inlet slab the SPH pressure carries the drop itself.)
  const auto& m = s.solver->model();
  const double gradient = m.body_force.slab ? 0.0 : m.rho0 * m.body_force.at(s.solver->time())[0];
  auto physical = [&](double p_sph, double x) {
    const double u = x - length_ * std::floor(x / length_);
    return p_sph + gradient * (length_ - u);
  };
  // With open ends the segment is [0, L): the buffers, the wall over them and the fluid past a
  // plane (not yet converted) are not the vessel's.
  const bool open = m.open_boundary.has_value();
  const double support = m.support_radius();
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (open && (fluid::is_buffer(p.body[i]) || p.position[i][0] < 0.0 || p.position[i][0] >= length_)) continue;
    const std::size_t k = bin_of(p.position[i][0]);
    if (p.is_fluid(i)) {
      b.fluid_p[k] += physical(p.pressure[i], p.position[i][0]);
      b.fluid_n[k] += 1.0;
      b.flux[k] += p.mass[i] / p.density[i] * p.velocity[i][0];
      continue;
    }
    const fluid::Vec<D>& n = p.wall_normal[i];
    const fluid::Vec<D> force = p.mass[i] * p.acceleration[i];  // on the wall, from the fluid
    fluid::Vec<D> t = axis - axis.dot(n) * n;
    if (t.norm() > 0.0) t.normalize();
    b.normal[k] -= force.dot(n);  // n points into the fluid: the fluid pushes along -n
    b.shear[k] += force.dot(t);
    if (p.wall_distance[i] < 0.5 * dp * 1.000001) {
      const double pw = physical(p.pressure[i], p.position[i][0]);
      b.p_sum[k] += pw;
      b.n_first[k] += 1.0;
      // With open ends the wall within a kernel support of a plane sees the buffers' extrapolated
      // state, not the vessel's (the 40 um open tube's inlet corner read 25 Pa above the drop of
      // 11 Pa): it is left out of the peak, not of the bin's mean.
      const bool corner = open && (p.position[i][0] < support || p.position[i][0] > length_ - support);
      if (!corner) b.p_peak[k] = std::max(b.p_peak[k], pw);
    }
  }
  finish(b, s);
  return b;
}

// Particle disorder: the RMS deviation of the fluid pressure from its mean over slices one spacing
// thick (the cross-section pressure is uniform in this slow flow, so the deviation is noise, plus at
// most the axial change across a slice), and the fraction of fluid particles at least one kernel
// support from the wall whose kernel sum C = sum V W falls under 0.9 (voids).
template <int D>
std::pair<double, double> disorder(const Scene<D>& s, double length) {
  const auto& p = s.solver->particles();
  const auto& v = *s.layout.vessel;
  const double dp = s.solver->model().dp, support = s.solver->model().support_radius();
  const auto slices = static_cast<std::size_t>(std::max(1L, std::lround(length / dp)));
  std::vector<double> sum(slices, 0.0), count(slices, 0.0);
  auto slice_of = [&](std::size_t i) {
    const double x = p.position[i][0] - length * std::floor(p.position[i][0] / length);
    return std::min(slices - 1, static_cast<std::size_t>(x / length * static_cast<double>(slices)));
  };
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) sum[slice_of(i)] += p.pressure[i], count[slice_of(i)] += 1.0;
  const RankSums<D> ranks(*s.solver);  // the slices of every rank's particles
  ranks.sum(sum);
  ranks.sum(count);
  double sq = 0.0, n = 0.0, voids = 0.0, interior = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (!p.is_fluid(i)) continue;
    const std::size_t k = slice_of(i);
    const double dev = p.pressure[i] - sum[k] / count[k];
    sq += dev * dev;
    n += 1.0;
    const double x = p.position[i][0] - length * std::floor(p.position[i][0] / length);
    const double rho = D == 2 ? std::abs(p.position[i][1]) : p.position[i].tail(D - 1).norm();
    if (p.concentration.active() && v.wall_distance(x, rho) > support) {
      interior += 1.0;
      if (p.concentration[i] < 0.9) voids += 1.0;
    }
  }
  double totals[4] = {sq, n, voids, interior};
  ranks.sum(totals, 4);
  sq = totals[0], n = totals[1], voids = totals[2], interior = totals[3];
  return {n > 0 ? std::sqrt(sq / n) : 0.0, interior > 0 ? voids / interior : 0.0};
}

template <int D>
void VesselProbe<D>::write_series(const Scene<D>& s) {
  const Bins b = measure(s);
  double q = 0.0, shear_max = -1e300, peak = -1e300, peak_x = 0.0, bin_peak = std::nan("");
  // The largest bin mean of the first wall layer: the wall pressure without the single particles'
  // noise (which grows as c0^2 and sets the per-particle peak); with open ends the bins whose centre
  // lies within a kernel support of a plane are left out, as the corners are of the peak.
  const bool open = s.solver->model().open_boundary.has_value();
  const double support = s.solver->model().support_radius();
  for (std::size_t k = 0; k < b.x.size(); ++k) {
    q += b.flux[k] / static_cast<double>(bins_);
    shear_max = std::max(shear_max, b.shear[k]);
    if (b.n_first[k] > 0 && b.p_peak[k] > peak) peak = b.p_peak[k], peak_x = b.x[k];
    const bool corner = open && (b.x[k] < support || b.x[k] > length_ - support);
    if (b.n_first[k] > 0 && !corner && !(b.p_sum[k] <= bin_peak)) bin_peak = b.p_sum[k];
  }
  last_flow_rate_ = q;
  const double R0 = s.layout.vessel->radius;
  const double area0 = D == 2 ? 2.0 * R0 : std::numbers::pi * R0 * R0;
  const double t = s.solver->time();
  if (peak > peak_.pressure) peak_ = {peak, peak_x, t};
  const auto [noise, voids] = disorder(s, length_);
  const auto& ob = s.solver->model().open_boundary;  // the mean speed the inlet prescribes (0: closed)
  if (!writes_) return;
  series_ << fmt::format(
      "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.9g},{:.9g}\n", t, q, q / area0,
      b.fluid_p[static_cast<std::size_t>(up_bin_)] - b.fluid_p[static_cast<std::size_t>(down_bin_)], peak, peak_x,
      shear_max, s.solver->model().body_force.at(t)[0], noise, voids, ob ? ob->mean_speed_at(t) : 0.0, bin_peak);
  series_.flush();
}

template <int D>
void VesselProbe<D>::write_profile(const Scene<D>& s) {
  const Bins b = measure(s);
  const double t = s.solver->time();
  if (!writes_) return;
  for (std::size_t k = 0; k < b.x.size(); ++k)
    profile_ << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", t, b.x[k], b.p_sum[k],
                            b.p_peak[k], b.normal[k], b.shear[k], b.fluid_p[k], b.flux[k]);
  profile_.flush();
}

template class VesselProbe<2>;
template class VesselProbe<3>;

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
#include "app/validation/time_compression.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hemosph::app::compression {
namespace {

using cd = std::complex<double>;
constexpr int kPhases = 180;  // samples of the cycle for the max over phase
constexpr int kRadii = 41;    // profile points over [0, 1]
constexpr double kMaxAlpha = 20.0;

struct Signals {
  std::vector<double> flow, shear;           // [phase]
  std::vector<std::vector<double>> profile;  // [phase][radius]
};

Signals signals(womersley::Geometry g, double alpha, const Waveform& w, double K) {
  const std::size_t N = w.harmonics.size();
  std::vector<cd> zq(N), zt(N);
  std::vector<std::vector<cd>> zu(N, std::vector<cd>(kRadii));
  for (std::size_t n = 0; n < N; ++n) {
    const double a = alpha * std::sqrt(static_cast<double>(n + 1) * K);
    zq[n] = womersley::flow_rate(g, a);
    zt[n] = womersley::wall_shear_stress(g, a);
    for (int k = 0; k < kRadii; ++k) zu[n][static_cast<std::size_t>(k)] = womersley::velocity(g, a, k / (kRadii - 1.0));
  }
  Signals s;
  s.flow.resize(kPhases);
  s.shear.resize(kPhases);
  s.profile.assign(kPhases, std::vector<double>(kRadii));
  for (int p = 0; p < kPhases; ++p) {
    const double wt = 2.0 * std::numbers::pi * p / kPhases;
    double q = w.mean, t = w.mean;
    std::vector<double>& u = s.profile[static_cast<std::size_t>(p)];
    for (int k = 0; k < kRadii; ++k) {
      const double x = k / (kRadii - 1.0);
      u[static_cast<std::size_t>(k)] = w.mean * (1.0 - x * x);  // the steady profile, centre line 1
    }
    for (std::size_t n = 0; n < N; ++n) {
      const cd rot = w.harmonics[n] * std::polar(1.0, static_cast<double>(n + 1) * wt);
      q += std::real(zq[n] * rot);
      t += std::real(zt[n] * rot);
      for (int k = 0; k < kRadii; ++k)
        u[static_cast<std::size_t>(k)] += std::real(zu[n][static_cast<std::size_t>(k)] * rot);
    }
    s.flow[static_cast<std::size_t>(p)] = q;
    s.shear[static_cast<std::size_t>(p)] = t;
  }
  return s;
}

// L2 norm over the cross-section (weight x dx in a pipe), trapezoidal.
double norm(const std::vector<double>& u, womersley::Geometry g) {
  double sum = 0.0;
  for (int k = 0; k < kRadii; ++k) {
    const double x = k / (kRadii - 1.0);
    const double wgt = (k == 0 || k == kRadii - 1 ? 0.5 : 1.0) * (g == womersley::Geometry::pipe ? x : 1.0);
    sum += wgt * u[static_cast<std::size_t>(k)] * u[static_cast<std::size_t>(k)];
  }
  return std::sqrt(sum);
}

double relative_max(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0.0, peak = 0.0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    diff = std::max(diff, std::abs(a[p] - b[p]));
    peak = std::max(peak, std::abs(b[p]));
  }
  return peak > 0.0 ? diff / peak : 0.0;
}

}  // namespace

Waveform waveform_from_samples(const std::vector<double>& samples, int max_harmonic) {
  Waveform w;
  const auto M = static_cast<double>(samples.size());
  for (double v : samples) w.mean += v / M;
  const int N = std::min<int>(max_harmonic, static_cast<int>(samples.size()) / 2 - 1);
  for (int n = 1; n <= N; ++n) {
    cd c = 0.0;
    for (std::size_t k = 0; k < samples.size(); ++k)
      c += samples[k] * std::polar(1.0, -2.0 * std::numbers::pi * n * static_cast<double>(k) / M);
    w.harmonics.push_back(2.0 / M * c);
  }
  return w;
}

double Error::max() const { return std::max({flow_rate, wall_shear, profile}); }

Error compression_error(womersley::Geometry g, double alpha, const Waveform& w, double K) {
  const Signals phys = signals(g, alpha, w, 1.0), comp = signals(g, alpha, w, K);
  Error e;
  e.flow_rate = relative_max(comp.flow, phys.flow);
  e.wall_shear = relative_max(comp.shear, phys.shear);
  double diff = 0.0, peak = 0.0;
  for (int p = 0; p < kPhases; ++p) {
    std::vector<double> d(kRadii);
    for (int k = 0; k < kRadii; ++k)
      d[static_cast<std::size_t>(k)] = comp.profile[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)] -
                                       phys.profile[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)];
    diff = std::max(diff, norm(d, g));
    peak = std::max(peak, norm(phys.profile[static_cast<std::size_t>(p)], g));
  }
  e.profile = peak > 0.0 ? diff / peak : 0.0;
  return e;
}

double largest_factor(womersley::Geometry g, double alpha, const Waveform& w, double target, double K_max) {
  // The Bessel series of womersley.cpp is accurate to alpha ~ 20: compress no further than that
  // for the highest harmonic (far beyond any quasi-steady flow anyway).
  K_max = std::min(K_max,
                   std::pow(kMaxAlpha / alpha, 2) / static_cast<double>(std::max<std::size_t>(1, w.harmonics.size())));
  if (K_max <= 1.0) return 1.0;
  if (compression_error(g, alpha, w, K_max).max() < target) return K_max;
  // The error grows with K (the response drifts from quasi-steady): bisect on log K.
  double lo = 1.0, hi = K_max;
  for (int it = 0; it < 50 && hi / lo > 1.001; ++it) {
    const double mid = std::sqrt(lo * hi);
    (compression_error(g, alpha, w, mid).max() < target ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace hemosph::app::compression

// SPDX-License-Identifier: MIT
// Time compression of a quasi-steady pulse: the pulsatile forcing of period T is run with the
// period T' = T / K. In a conduit of radius (half-width) R the flow answers each harmonic n of the
// forcing through the Womersley response at alpha_n = R sqrt(n omega / nu) (Womersley 1955; see
// womersley.hpp), so compressing by K replaces alpha_n by alpha_n sqrt(K). Where alpha sqrt(K)
// stays small the response is still quasi-steady and the compressed run, read at the same phase
// of the cycle, reproduces the physical one; the error is this change of the response, computed
// here exactly for any periodic waveform (its Fourier harmonics) rather than assumed:
//   flow rate / wall shear stress   max_phase |s_K - s_1| / max_phase |s_1|
//   velocity profile                max_phase ||u_K - u_1||_2 / max_phase ||u_1||_2
// with s_K(t) = m + sum_n Re{c_n Z(alpha sqrt(nK)) e^{i n omega t}} (m, c_n: the waveform's mean
// and harmonics, Z the normalised Womersley response). The SPH runs of
// cases/validation/womersley_channel_compressed_*.yaml measure the same thing.
#pragma once
#include <complex>
#include <vector>

#include "app/validation/womersley.hpp"

namespace hemosph::app::compression {

// A periodic waveform along its direction: f(t) = mean + sum_n Re{harmonic[n-1] e^{i n omega t}}.
struct Waveform {
  double mean = 0.0;
  std::vector<std::complex<double>> harmonics;
};

// From samples of one period at equal spacing (the first sample at t = 0), up to max_harmonic.
Waveform waveform_from_samples(const std::vector<double>& samples, int max_harmonic = 32);

struct Error {
  double flow_rate = 0.0, wall_shear = 0.0, profile = 0.0;
  double max() const;
};

// The error of compressing by K a waveform whose fundamental has Womersley number alpha.
Error compression_error(womersley::Geometry g, double alpha, const Waveform& w, double K);

// The largest K >= 1 whose error (max of the three) stays below `target` (K_max if none reaches
// it, 1 if even the smallest compression exceeds it).
double largest_factor(womersley::Geometry g, double alpha, const Waveform& w, double target, double K_max = 1e6);

}  // namespace hemosph::app::compression

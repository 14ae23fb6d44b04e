// SPDX-License-Identifier: MIT
// The predicted error of time compression (app/validation/time_compression): zero without
// compression, exactly |Z(alpha sqrt K) - Z(alpha)| / |Z(alpha)| for a pure sinusoid, growing with K,
// and the largest factor for a target sits on the target. The waveform's harmonics are recovered
// from samples. The SPH side: the compressed Womersley case passes against the physical alpha.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/validation/time_compression.hpp"
#include "tests/validation/quick_case.hpp"

using namespace hemosph::app;

namespace {
compression::Waveform sampled(double mean, double amp, double phase) {
  std::vector<double> s(256);
  for (std::size_t k = 0; k < s.size(); ++k)
    s[k] = mean + amp * std::sin(2.0 * std::numbers::pi * static_cast<double>(k) / 256.0 + phase);
  return compression::waveform_from_samples(s);
}
}  // namespace

TEST(TimeCompression, WaveformHarmonicsFromSamples) {
  const auto w = sampled(2.0, 1.0, 0.5 * std::numbers::pi);  // 2 + cos: c_1 = 1
  EXPECT_NEAR(w.mean, 2.0, 1e-12);
  ASSERT_FALSE(w.harmonics.empty());
  EXPECT_NEAR(std::abs(w.harmonics[0] - std::complex<double>(1.0, 0.0)), 0.0, 1e-12);
  for (std::size_t n = 1; n < w.harmonics.size(); ++n) EXPECT_LT(std::abs(w.harmonics[n]), 1e-12);
}

TEST(TimeCompression, NoCompressionNoError) {
  for (auto g : {womersley::Geometry::channel, womersley::Geometry::pipe})
    EXPECT_LT(compression::compression_error(g, 0.3, sampled(1.0, 0.5, 0.0), 1.0).max(), 1e-14);
}

TEST(TimeCompression, PureSinusoidIsTheChangeOfTheWomersleyResponse) {
  const double alpha = 0.1, K = 50.0;
  for (auto g : {womersley::Geometry::channel, womersley::Geometry::pipe}) {
    const auto e = compression::compression_error(g, alpha, sampled(0.0, 1.0, 0.3), K);
    const auto q0 = womersley::flow_rate(g, alpha), q1 = womersley::flow_rate(g, alpha * std::sqrt(K));
    const auto t0 = womersley::wall_shear_stress(g, alpha), t1 = womersley::wall_shear_stress(g, alpha * std::sqrt(K));
    // The max over 180 sampled phases of a sinusoid is within 1 - cos(pi/180) = 1.5e-4 of its amplitude.
    EXPECT_NEAR(e.flow_rate, std::abs(q1 - q0) / std::abs(q0), 3e-4 * e.flow_rate);
    EXPECT_NEAR(e.wall_shear, std::abs(t1 - t0) / std::abs(t0), 3e-4 * e.wall_shear);
    EXPECT_GT(e.flow_rate, 1e-3);  // alpha' = 0.71: a real error
  }
}

TEST(TimeCompression, ErrorGrowsWithTheFactorAndTheLargestFactorMeetsTheTarget) {
  const auto w = sampled(1.0, 0.5, 0.5 * std::numbers::pi);
  const auto g = womersley::Geometry::pipe;
  double last = 0.0;
  for (double K : {2.0, 4.0, 16.0, 64.0, 256.0}) {
    const double e = compression::compression_error(g, 0.05, w, K).max();
    EXPECT_GT(e, last) << K;
    last = e;
  }
  const double k1 = compression::largest_factor(g, 0.05, w, 0.01);
  EXPECT_LT(compression::compression_error(g, 0.05, w, k1).max(), 0.01);
  EXPECT_GT(compression::compression_error(g, 0.05, w, 1.01 * k1).max(), 0.01);
  // The stenosis cases' pulse (mean + 50 %) in their 40 um vessel of plasma, alpha = 0.0518:
  // the factor that `hemosph check` prints for 1 % (docs/time_compression.md).
  EXPECT_NEAR(compression::largest_factor(g, 0.0518, w, 0.01), 65.9, 0.5);
}

// The compressed microvessel pulse (K = 16, alpha 0.05 -> 0.2) against the exact flow at the
// physical alpha: amplitudes within 2 %, phases within 2 deg, profile within 4 % (values printed).
TEST(TimeCompression, CompressedWomersleyCasePasses) { expect_quick_case_passes("womersley_channel_compressed_2d", 8); }

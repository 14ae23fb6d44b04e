// SPDX-License-Identifier: MIT
// Measurements along a vessel (channel or tube), in axial bins:
//   vessel.csv (every probe interval): flow rate, mean velocity, the pressure drop across the
//     stenosis (mean fluid pressure in the bin at its upstream end minus the one at its downstream
//     end; a quarter and three quarters of the length without stenosis), the peak wall pressure
//     and where it is, the largest wall shear stress;
//   wall_profile.csv (every output interval): per bin the mean and peak pressure of the first wall
//     layer, the normal and shear stress the fluid exerts on the wall (forces gathered on all wall
//     layers over the bin's wall area), the mean fluid pressure and the flow rate.
// Pressures are reported as the pressure of the long vessel the periodic segment stands for: a
// driving force F on all fluid plays the mean pressure gradient, so rho0 F (L - x) is added to the
// SPH pressure (which is periodic); the pressure drop across the stenosis is then the one a
// pressure-driven vessel would show. WCSPH pressure is relative; with vessel.reference_pressure the
// reported pressures are shifted so that the mean pressure in the last bin (the segment's outlet)
// equals that level, or, with open ends, so that the prescribed outlet pressure does.
// Across ranks every rank constructs it and calls each member: the bins are summed over every
// rank's particles (each rank then holds the whole vessel's bins and peak), rank 0 writes.
#pragma once
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "app/scene.hpp"

namespace hemosph::app {

template <int D>
class VesselProbe {
 public:
  // resume_*: continue the files of a stopped run, keeping their rows up to these times.
  VesselProbe(const std::string& directory, const Scene<D>& scene, int bins, std::optional<double> reference_pressure,
              std::optional<double> resume_series = std::nullopt, std::optional<double> resume_profile = std::nullopt);
  void write_series(const Scene<D>& scene);
  void write_profile(const Scene<D>& scene);

  struct Peak {
    double pressure = -1e300, x = 0.0, t = 0.0;
  };
  const Peak& peak() const { return peak_; }
  double mean_flow_rate() const { return last_flow_rate_; }
  void restore(const Peak& peak, double last_flow_rate) {
    peak_ = peak;
    last_flow_rate_ = last_flow_rate;
  }

  struct Bins {
    std::vector<double> x, area, p_sum, p_peak, n_first, normal, shear, fluid_p, fluid_n, flux;
  };
  // Everything of one instant, with the reference shift applied to the pressures.
  Bins measure(const Scene<D>& scene) const;

 private:
  void finish(Bins& b, const Scene<D>& scene) const;
  int bins_;
  double length_, dx_;
  std::optional<double> reference_;
  int up_bin_ = 0, down_bin_ = 0;
  std::ofstream series_, profile_;
  bool writes_ = true;
  Peak peak_;
  double last_flow_rate_ = 0.0;
};

}  // namespace hemosph::app

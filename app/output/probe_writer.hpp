// SPDX-License-Identifier: MIT
// probes.csv: one row per probe interval with the run's integral quantities (kinetic energy,
// momentum, extreme speed and density, the time step and its limiting term, the Krylov iterations
// of the step with implicit viscosity) and the force the fluid
// exerts on each body. Rows are flushed as written, so a stopped run keeps them. Across ranks every
// rank constructs it and calls write (the sums are taken over every rank's particles, rank 0 writes).
#pragma once
#include <fstream>
#include <optional>
#include <string>

#include "app/scene.hpp"

namespace hemosph::app {

template <int D>
class ProbeWriter {
 public:
  // resume_time: continue the file of a stopped run from a checkpoint at that time.
  ProbeWriter(const std::string& path, const Scene<D>& scene, std::optional<double> resume_time = std::nullopt);
  void write(const Scene<D>& scene, double dt, const std::string& dt_limit);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  bool writes_ = true;
};

}  // namespace hemosph::app

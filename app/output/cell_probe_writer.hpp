// SPDX-License-Identifier: MIT
// Per-cell probes over time, cell_probes.csv: one row per cell and frame with the centroid (m),
// axial and transverse diameters (m), deformation index (L - B)/(L + B), area and volume relative
// to the resting cell and the largest edge strain. Flushed every frame (nothing written is lost).
#pragma once
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "app/errors.hpp"
#include "bodies/cells/red_blood_cell.hpp"

namespace hemosph::app {

class CellProbeWriter {
 public:
  explicit CellProbeWriter(const std::string& directory)
      : out_((std::filesystem::path(directory) / "cell_probes.csv").string()) {
    if (!out_) throw OutputError("cannot write " + (std::filesystem::path(directory) / "cell_probes.csv").string());
    out_ << "# Per-cell probes: SI units; DI = (L - B)/(L + B) of the two longest principal extents\n"
            "time_s,cell,centroid_x_m,centroid_y_m,centroid_z_m,axial_m,transverse_m,deformation_index,area_ratio,"
            "volume_ratio,max_strain\n";
  }
  // m: measures in um (the cell module's units).
  void write(double time, int cell, const bodies::CellMeasures& m) {
    out_ << fmt::format("{:.9g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6f},{:.6f},{:.6f},{:.6f}\n", time, cell,
                        m.centroid.x() * 1e-6, m.centroid.y() * 1e-6, m.centroid.z() * 1e-6, m.axial * 1e-6,
                        m.transverse * 1e-6, m.deformation_index, m.area_ratio, m.volume_ratio, m.max_strain);
    out_.flush();
    if (!out_) throw OutputError("cannot write cell_probes.csv");
  }

 private:
  std::ofstream out_;
};

}  // namespace hemosph::app

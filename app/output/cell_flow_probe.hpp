// SPDX-License-Identifier: MIT
// Red blood cells in a flow run (the `cells` section), written at every probe:
//  cells.csv: per cell its centroid (unwrapped along a periodic x, so displacement over time is
//    continuous), velocity (mass-weighted mean of its nodes), axial extent along x and largest
//    transverse extent, deformation index (L - B)/(L + B) of its two longest principal extents,
//    elongation axial / transverse, area and volume relative to rest, largest edge strain, the
//    fluid's force on it, and the membrane sub-steps of the last fluid step;
//  cell_traffic.csv (vessels): the cells upstream and downstream of the throat (the half-periods
//    before and after it, by centroid), the net number of cells that passed the throat since the
//    start, the mean deformation index, and the congestion index C = (up - down) / (up + down)
//    (0: as many cells before the throat as after it, +1: all before it; docs/coupling.md), whose
//    mean and standard deviation over the probes go to summary.json;
// and the membranes at every snapshot time in cells.h5 / cells.xdmf (each cell shifted by whole
// periods into the domain). CSV rows are flushed as written; a restart continues the CSVs after
// the checkpoint's last probe and cells.h5 / cells.xdmf after its last frame.
#pragma once
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/errors.hpp"
#include "app/output/cell_surface_writer.hpp"
#include "app/output/csv_resume.hpp"
#include "app/scene.hpp"
#include "coupling/cell_markers.hpp"

namespace hemosph::app {

class CellFlowProbe {
 public:
  CellFlowProbe(const std::string& directory, const Scene<3>& s, bool surfaces, std::optional<double> resume,
                std::optional<double> resume_frame)
      : cells_(*s.cells->markers), start_x_(s.cells->start_x) {
    const auto& dom = s.solver->domain();
    period_ = dom.periodic[0] ? dom.hi[0] - dom.lo[0] : 0.0;
    x0_ = dom.lo[0];
    if (s.layout.vessel && s.layout.vessel->s0 > 0.0 && period_ > 0.0) throat_ = s.layout.vessel->center;
    const std::string cells_csv = (std::filesystem::path(directory) / "cells.csv").string();
    const std::string traffic_csv = (std::filesystem::path(directory) / "cell_traffic.csv").string();
    if (resume) {
      reopen_csv_after(out_, cells_csv, *resume);
      if (throat_) reopen_csv_after(traffic_, traffic_csv, *resume);
    } else {
      out_.open(cells_csv);
      out_ << "# red blood cells: SI units; centroid unwrapped along periodic x; DI = (L - B)/(L + B) of the two "
              "longest principal extents\n"
              "time_s,cell,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,axial_m,transverse_m,deformation_index,elongation,"
              "area_ratio,volume_ratio,max_strain,force_x_N,force_y_N,force_z_N,substeps\n";
      if (throat_) {
        traffic_.open(traffic_csv);
        traffic_ << fmt::format(
                        "# cells upstream / downstream of the throat at x = {:.6g} m (half a period each side), net "
                        "cells through the throat since the start, congestion index (up - down) / (up + down)\n",
                        *throat_)
                 << "time_s,cells_upstream,cells_downstream,passed_throat,mean_deformation_index,congestion_index\n";
      }
    }
    if (!out_ || (throat_ && !traffic_)) throw OutputError("cannot write " + cells_csv + " or " + traffic_csv);
    if (surfaces) {
      const auto& pop = cells_.cells();
      surfaces_ = std::make_unique<CellSurfaceWriter>(directory, pop.triangles(), pop.cell_of_node(),
                                                      resume ? resume_frame : std::nullopt);
    }
  }

  void write(const Scene<3>& s) {
    const double t = s.solver->time();
    int up = 0, down = 0;
    long passed = 0;  // net throat crossings of the unwrapped centroids since placement
    double di_sum = 0.0;
    std::size_t listed = 0;
    for (std::size_t c = 0; c < cells_.count(); ++c) {
      if (cells_.cells().mode(c) == bodies::CellMode::parked) continue;  // a spare of cells.inflow
      ++listed;
      const auto& cell = cells_.cell(c);
      const bodies::CellMeasures m = cell.measure(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d u = cells_.cell_velocity(c);
      const Eigen::Vector3d x = m.centroid * 1e-6;
      const Eigen::Vector3d f = cells_.cell_force(c);
      // Largest transverse extent: across x in the y and z directions and the diagonals.
      double transverse = 0.0;
      {
        const auto p = cell.positions();
        for (int k = 0; k < 8; ++k) {
          const double a = M_PI * k / 8.0;
          const Eigen::Vector3d d(0.0, std::cos(a), std::sin(a));
          double lo = 1e300, hi = -1e300;
          for (const auto& q : p) lo = std::min(lo, q.dot(d)), hi = std::max(hi, q.dot(d));
          transverse = std::max(transverse, hi - lo);
        }
      }
      out_ << fmt::format(
          "{:.9g},{},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
          "{:.6g},{:.6g},{:.6g},{}\n",
          t, c, x.x(), x.y(), x.z(), u.x(), u.y(), u.z(), m.axial * 1e-6, transverse * 1e-6, m.deformation_index,
          m.axial / transverse, m.area_ratio, m.volume_ratio, m.max_strain, f.x(), f.y(), f.z(),
          cells_.last_substeps());
      di_sum += m.deformation_index;
      if (throat_) {
        // Position relative to the throat, in (-L/2, L/2]; crossings of the throat by the unwrapped
        // centroid since placement: whole periods between the two.
        const double rel = x.x() - *throat_ - period_ * std::round((x.x() - *throat_) / period_);
        (rel < 0.0 ? up : down) += 1;
        passed += static_cast<long>(std::floor((x.x() - *throat_) / period_) -
                                    std::floor((start_x_[c] - *throat_) / period_));
      }
    }
    out_.flush();
    passed_ = passed;
    mean_di_ = listed > 0 ? di_sum / static_cast<double>(listed) : 0.0;
    if (throat_) {
      const double congestion = static_cast<double>(up - down) / static_cast<double>(up + down);
      // Welford's running mean and sum of squared deviations (no cancellation for a steady index).
      congestion_[0] += 1.0;
      const double delta = congestion - congestion_[1];
      congestion_[1] += delta / congestion_[0];
      congestion_[2] += delta * (congestion - congestion_[1]);
      traffic_ << fmt::format("{:.9g},{},{},{},{:.6f},{:.6f}\n", t, up, down, passed, mean_di_, congestion);
      traffic_.flush();
    }
    if (!out_ || (throat_ && !traffic_)) throw OutputError("cannot write cells.csv / cell_traffic.csv (disk full?)");
  }

  void write_surfaces(double t) {
    if (!surfaces_) return;
    std::vector<Eigen::Vector3d> all;
    for (std::size_t c = 0; c < cells_.count(); ++c) {
      auto p = cells_.cell(c).positions();
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& q : p) centroid += q;
      centroid /= static_cast<double>(p.size());
      const double shift = period_ > 0.0 ? period_ * std::floor((centroid.x() * 1e-6 - x0_) / period_) : 0.0;
      for (auto& q : p) all.push_back(q * 1e-6 - Eigen::Vector3d(shift, 0.0, 0.0));
    }
    surfaces_->write(t, all);
  }

  long passed_throat() const { return passed_; }
  // Probes, mean and summed squared deviations of the congestion index since the start (the
  // checkpoint's state).
  const std::array<double, 3>& congestion() const { return congestion_; }
  void restore_congestion(const std::array<double, 3>& c) { congestion_ = c; }
  double mean_deformation_index() const { return mean_di_; }
  bool has_throat() const { return throat_.has_value(); }

 private:
  const coupling::CellMarkers& cells_;
  std::vector<double> start_x_;  // each cell's centroid x at placement (m)
  double period_ = 0.0, x0_ = 0.0;
  std::optional<double> throat_;
  long passed_ = 0;
  double mean_di_ = 0.0;
  std::array<double, 3> congestion_{};
  std::ofstream out_, traffic_;
  std::unique_ptr<CellSurfaceWriter> surfaces_;
};

}  // namespace hemosph::app

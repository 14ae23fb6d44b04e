// SPDX-License-Identifier: MIT
// The suspension of red cells along a vessel (the thrombus study's measures, issue 21), at every
// frame time: suspension.csv, one row per axial bin (the vessel probe's bins, output.axial_bins):
//   cells          cells whose centroid lies in the bin;
//   haematocrit    the cells' volume in the bin (each cell's current volume shared by the fraction
//                  of its membrane nodes in the bin) over the bin's lumen volume, the integral of
//                  pi R(x)^2 (the local tube haematocrit);
//   velocity       the mean axial velocity of the cells of the bin (mass-weighted over their nodes);
//   DI             their mean deformation index (L - B)/(L + B);
//   cell-free layer  the smallest radial gap R(x) - r between a membrane node of the bin and the
//                  wall at the node's own x (so a converging wall within the bin counts), empty
//                  where no node is (the layer is undefined there).
// Cells are shifted by whole periods into the domain first, as the cell surfaces are. Rows are
// flushed as written; a restart continues after the checkpoint's last frame.
#pragma once
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/errors.hpp"
#include "app/output/csv_resume.hpp"
#include "app/scene.hpp"
#include "coupling/cell_markers.hpp"

namespace hemosph::app {

class SuspensionProbe {
 public:
  SuspensionProbe(const std::string& directory, const Scene<3>& s, std::optional<double> resume)
      : cells_(*s.cells->markers), vessel_(*s.layout.vessel) {
    const auto& dom = s.solver->domain();
    x0_ = dom.lo[0];
    length_ = dom.hi[0] - dom.lo[0];
    periodic_ = dom.periodic[0];
    bins_ = std::max(1, s.run.axial_bins);
    dx_ = length_ / bins_;
    lumen_.assign(static_cast<std::size_t>(bins_), 0.0);
    for (int b = 0; b < bins_; ++b) {  // pi R^2 over the bin, 64-point midpoint rule
      constexpr int n = 64;
      for (int k = 0; k < n; ++k) {
        const double r = vessel_.R(x0_ + (b + (k + 0.5) / n) * dx_);
        lumen_[static_cast<std::size_t>(b)] += std::numbers::pi * r * r * dx_ / n;
      }
    }
    const std::string path = (std::filesystem::path(directory) / "suspension.csv").string();
    if (resume) {
      reopen_csv_after(out_, path, *resume);
    } else {
      out_.open(path);
      out_ << fmt::format(
          "# red cells along the vessel, per axial bin of {:.6g} m: cells by centroid, haematocrit = cell volume "
          "(shared by membrane nodes) / lumen volume, mean axial cell velocity, mean deformation index, cell-free "
          "layer = smallest R(x) - r of a membrane node (empty: no node in the bin)\n"
          "time_s,bin,x_lo_m,x_hi_m,cells,haematocrit,axial_velocity_m_s,deformation_index,cell_free_layer_m,"
          "lumen_radius_m\n",
          dx_);
    }
    if (!out_) throw OutputError("cannot write " + path);
  }

  void write(double t) {
    const std::size_t nb = static_cast<std::size_t>(bins_);
    std::vector<int> count(nb, 0);
    std::vector<double> volume(nb, 0.0), velocity(nb, 0.0), di(nb, 0.0);
    std::vector<double> gap(nb, std::numeric_limits<double>::infinity());  // smallest R(x) - r of a node, m
    double total_volume = 0.0;
    auto outside = [&](double x) { return !periodic_ && (x < x0_ || x > x0_ + length_); };
    for (std::size_t c = 0; c < cells_.count(); ++c) {
      if (cells_.cells().mode(c) == bodies::CellMode::parked) continue;  // a spare of cells.inflow
      const auto& cell = cells_.cell(c);
      const auto p = cell.positions();  // um
      const bodies::CellMeasures m = cell.measure(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
      const double v_cell = cell.rest().volume() * m.volume_ratio * 1e-18;  // m^3
      total_volume += v_cell;
      const double share = v_cell / static_cast<double>(p.size());
      for (const auto& q : p) {
        if (outside(q.x() * 1e-6)) continue;  // open ends: the part of a cell past the inlet or outlet
        const std::size_t b = bin_of(q.x() * 1e-6);
        volume[b] += share;
        gap[b] = std::min(gap[b], vessel_.R(q.x() * 1e-6) - std::hypot(q.y(), q.z()) * 1e-6);
      }
      if (outside(m.centroid.x() * 1e-6)) continue;
      const std::size_t b = bin_of(m.centroid.x() * 1e-6);
      ++count[b];
      velocity[b] += cells_.cell_velocity(c)[0];
      di[b] += m.deformation_index;
    }
    for (std::size_t b = 0; b < nb; ++b) {
      const double lo = x0_ + static_cast<double>(b) * dx_, r = vessel_.R(lo + 0.5 * dx_);
      const double n = std::max(count[b], 1);
      out_ << fmt::format("{:.9g},{},{:.9g},{:.9g},{},{:.6g},{},{},{},{:.9g}\n", t, b, lo, lo + dx_, count[b],
                          volume[b] / lumen_[b], count[b] ? fmt::format("{:.6g}", velocity[b] / n) : "",
                          count[b] ? fmt::format("{:.6f}", di[b] / n) : "",
                          std::isfinite(gap[b]) ? fmt::format("{:.6g}", gap[b]) : "", r);
    }
    out_.flush();
    if (!out_) throw OutputError("cannot write suspension.csv (disk full?)");
    double lumen = 0.0;
    for (double v : lumen_) lumen += v;
    tube_haematocrit_ = total_volume / lumen;
    thinnest_layer_ = *std::min_element(gap.begin(), gap.end());
  }

  nlohmann::json summary() const {
    nlohmann::json j = {{"tube_haematocrit_at_end", tube_haematocrit_}, {"bins", bins_}};
    if (std::isfinite(thinnest_layer_)) j["thinnest_cell_free_layer_at_end_m"] = thinnest_layer_;
    return j;
  }

 private:
  std::size_t bin_of(double x) const {
    double u = x - x0_;
    if (periodic_) u -= length_ * std::floor(u / length_);
    const long b = static_cast<long>(std::floor(u / dx_));
    return static_cast<std::size_t>(std::clamp<long>(b, 0, bins_ - 1));
  }

  const coupling::CellMarkers& cells_;
  bodies::VesselProfile vessel_;
  double x0_ = 0.0, length_ = 0.0, dx_ = 0.0;
  bool periodic_ = false;
  int bins_ = 1;
  std::vector<double> lumen_;
  double tube_haematocrit_ = 0.0, thinnest_layer_ = std::numeric_limits<double>::infinity();
  std::ofstream out_;
};

}  // namespace hemosph::app

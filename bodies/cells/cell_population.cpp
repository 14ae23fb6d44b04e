// SPDX-License-Identifier: MIT
#include "bodies/cells/cell_population.hpp"

#include <omp.h>
#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <tuple>

namespace hemosph::bodies {

double Lumen::volume() const {
  if (!radius_at) return std::numbers::pi * radius * radius * length;
  constexpr int n = 1000;
  double v = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = radius_at(x0 + (k + 0.5) * length / n);
    v += std::numbers::pi * r * r * length / n;
  }
  return v;
}

PlacementResult place_cells(const MembraneMesh& rest, const Lumen& lumen, double haematocrit, unsigned seed, double gap,
                            int attempts) {
  PlacementResult out;
  const double vcell = rest.volume();
  out.wanted = static_cast<int>(std::lround(haematocrit * lumen.volume() / vcell));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  // Placed nodes binned by cells of size `gap` (or more): a candidate node only looks at 27 bins.
  const double bin = std::max(gap, 0.25);
  std::map<std::tuple<int, int, int>, std::vector<Eigen::Vector3d>> placed;
  auto key = [&](const Eigen::Vector3d& p) {
    return std::make_tuple(static_cast<int>(std::floor(p.x() / bin)), static_cast<int>(std::floor(p.y() / bin)),
                           static_cast<int>(std::floor(p.z() / bin)));
  };
  std::vector<Eigen::Vector3d> x(rest.vertices.size());
  for (int c = 0; c < out.wanted; ++c) {
    bool ok = false;
    for (int a = 0; a < attempts && !ok; ++a) {
      const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
      const Eigen::Matrix3d R = q.toRotationMatrix();
      // Centre uniformly in the cross-section disc that can hold the cell's centre at all.
      const double xc = lumen.x0 + u(rng) * lumen.length;
      const double rr = std::max(0.0, lumen.at(xc) - gap) * std::sqrt(u(rng));
      const double th = 2.0 * std::numbers::pi * u(rng);
      const Eigen::Vector3d centre(xc, rr * std::cos(th), rr * std::sin(th));
      ok = true;
      for (std::size_t i = 0; i < x.size() && ok; ++i) {
        x[i] = R * rest.vertices[i] + centre;
        if (std::hypot(x[i].y(), x[i].z()) > lumen.at(x[i].x()) - gap) ok = false;
        if (x[i].x() < lumen.x0 || x[i].x() > lumen.x0 + lumen.length) ok = false;
      }
      for (std::size_t i = 0; i < x.size() && ok; ++i) {
        const auto [bx, by, bz] = key(x[i]);
        for (int dx = -1; dx <= 1 && ok; ++dx)
          for (int dy = -1; dy <= 1 && ok; ++dy)
            for (int dz = -1; dz <= 1 && ok; ++dz) {
              const auto it = placed.find({bx + dx, by + dy, bz + dz});
              if (it == placed.end()) continue;
              for (const auto& p : it->second)
                if ((p - x[i]).squaredNorm() < gap * gap) {
                  ok = false;
                  break;
                }
            }
      }
      if (ok) {
        for (const auto& p : x) placed[key(p)].push_back(p);
        out.cells.push_back({R, centre, {}});
      }
    }
    if (!ok) break;
  }
  out.haematocrit = out.cells.size() * vcell / lumen.volume();
  if (static_cast<int>(out.cells.size()) < out.wanted)
    out.error = "placed " + std::to_string(out.cells.size()) + " of " + std::to_string(out.wanted) +
                " cells (haematocrit " + std::to_string(out.haematocrit) + "): the lumen is too full for random " +
                "placement without overlap; lower the haematocrit or lengthen the vessel";
  return out;
}

CellPopulation::CellPopulation(const MembraneMesh& rest, const MembraneModel& model,
                               const std::vector<CellPlacement>& placements, const CellContact& contact)
    : contact_(contact) {
  for (std::size_t c = 0; c < placements.size(); ++c) {
    cells_.push_back(std::make_unique<RedBloodCell>(rest, model, placements[c].rotation, placements[c].centre));
    if (!placements[c].nodes.empty()) cells_.back()->set_positions(placements[c].nodes);
    external_.emplace_back(rest.vertices.size(), Eigen::Vector3d::Zero());
    cell_of_.insert(cell_of_.end(), rest.vertices.size(), static_cast<int>(c));
  }
  mode_.assign(cells_.size(), CellMode::active);
}

void CellPopulation::set_mode(std::size_t i, CellMode m) {
  mode_[i] = m;
  if (m == CellMode::parked) cells_[i]->set_velocities(Positions(cells_[i]->nodes(), Eigen::Vector3d::Zero()));
}

Positions CellPopulation::positions() const {
  Positions all;
  all.reserve(cell_of_.size());
  for (const auto& c : cells_) {
    const Positions p = c->positions();
    all.insert(all.end(), p.begin(), p.end());
  }
  return all;
}

std::vector<std::array<int, 3>> CellPopulation::triangles() const {
  std::vector<std::array<int, 3>> t;
  int offset = 0;
  for (const auto& c : cells_) {
    for (const auto& tri : c->rest().triangles) t.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    offset += static_cast<int>(c->nodes());
  }
  return t;
}

const Positions& CellPopulation::contact_forces() {
  const long n = static_cast<long>(cells_.size());
  const double t0 = omp_get_wtime();
  // Gather every cell's nodes (in parallel), then contact among the nodes that can touch another
  // cell: those inside another cell's bounding box grown by the contact range. With sparse
  // contact this is a small fraction of all nodes, so the serial contact search stays cheap.
  if (offsets_.size() != cells_.size() + 1) {
    offsets_.assign(1, 0);
    for (const auto& c : cells_) offsets_.push_back(offsets_.back() + c->nodes());
    x_.resize(offsets_.back());
    lo_.resize(cells_.size());
    hi_.resize(cells_.size());
  }
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    const Positions p = cells_[c]->positions();
    Eigen::Vector3d lo = p[0], hi = p[0];
    for (std::size_t i = 0; i < p.size(); ++i) {
      x_[offsets_[c] + i] = p[i];
      lo = lo.cwiseMin(p[i]);
      hi = hi.cwiseMax(p[i]);
    }
    lo_[c] = lo.array() - contact_.range();
    hi_[c] = hi.array() + contact_.range();
  }
  const double t1 = omp_get_wtime();
  candidates_.clear();
  near_.assign(x_.size(), 0);
  auto parked = [&](long c) { return mode_[static_cast<std::size_t>(c)] == CellMode::parked; };
  for (long a = 0; a < n; ++a)
    for (long b = a + 1; b < n; ++b) {
      if (parked(a) || parked(b)) continue;
      if ((lo_[a].array() > hi_[b].array()).any() || (lo_[b].array() > hi_[a].array()).any()) continue;
      for (const long c : {a, b}) {
        const long o = c == a ? b : a;
        for (std::size_t i = offsets_[c]; i < offsets_[c + 1]; ++i)
          if ((x_[i].array() >= lo_[o].array()).all() && (x_[i].array() <= hi_[o].array()).all()) near_[i] = 1;
      }
    }
  // Every node may touch the wall, or an image of another cell across a periodic boundary.
  if (contact_.has_wall() || contact_.period_x() > 0.0) std::fill(near_.begin(), near_.end(), 1);
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (parked(cell_of_[i])) near_[i] = 0;
  std::vector<int> owner;
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (near_[i]) {
      candidates_.push_back(x_[i]);
      owner.push_back(cell_of_[i]);
    }
  cf_.assign(candidates_.size(), Eigen::Vector3d::Zero());
  contact_pairs_ = contact_.add_forces(candidates_, owner, cf_);
  f_.assign(x_.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0, k = 0; i < x_.size(); ++i)
    if (near_[i]) f_[i] = cf_[k++];
  const double t2 = omp_get_wtime();
  stages_.gather += t1 - t0;
  stages_.contact += t2 - t1;
  return f_;
}

void CellPopulation::step(double dt, int substeps) {
  const long n = static_cast<long>(cells_.size());
  contact_forces();
  const double t2 = omp_get_wtime();
#pragma omp parallel for schedule(dynamic, 1)
  for (long c = 0; c < n; ++c) {
    if (mode_[c] == CellMode::parked) continue;
    if (!stepped_.empty() && !stepped_[static_cast<std::size_t>(c)]) continue;
    Positions& load = cells_[c]->load();
    for (std::size_t i = 0; i < load.size(); ++i) load[i] = external_[c][i] + f_[offsets_[c] + i];
    cells_[c]->step(dt, substeps);
  }
  stages_.cells += omp_get_wtime() - t2;
}

double CellPopulation::stable_time_step() const {
  double dt = 1e300;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const auto& c = cells_[k];
    // Only active cells step by their dynamics (a parked one rests).
    if (mode_[k] == CellMode::active) dt = std::min(dt, c->stable_time_step());
    double mmin = 1e300;
    for (std::size_t i = 0; i < c->nodes(); ++i) mmin = std::min(mmin, c->node_mass(i));
    // A node pressed by a few neighbours' contact springs: omega^2 <= 6 k / m.
    dt = std::min(dt, 0.5 * 2.0 / std::sqrt(6.0 * contact_.stiffness() / mmin));
  }
  return dt;
}

}  // namespace hemosph::bodies

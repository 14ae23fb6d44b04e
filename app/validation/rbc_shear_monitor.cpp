// SPDX-License-Identifier: MIT
// One red blood cell in plane Couette flow (walls on y sliding along x, shear rate gamma): is it
// tumbling or tank-treading, and how fast does its membrane turn? At every probe it records
//  - the inclination theta of the cell's longest principal axis in the shear plane (x-y), unwrapped
//    over half turns (the axis has no sign);
//  - the phase phi of each membrane node about the centroid in the shear plane, unwrapped, of the
//    nodes that lie near the shear plane (|z - z_c| < a quarter of the extent along z).
// Over the last 60 % of the run (cell_rotation.hpp): tumbling when the membrane turns with the
// shape (a body rotation), tank-treading when the shape holds its inclination while the membrane
// turns. Rows (reported; the regime row passes when it is the one validation.regime names):
//  - regime; tumbling: the period against Jeffery's (1922) for an oblate spheroid of the cell's
//    measured aspect ratio r (thickness / diameter) with its axis in the shear plane,
//    T = 2 pi (r + 1/r) / gamma (a rigid-body reference: a cell at low capillary number is
//    nearly rigid), the measured period from the Jeffery orbit fitted over the window;
//  - the membrane rotation frequency f = <d phi / dt> / (2 pi) and f / gamma, the measure of
//    tank-treading (Fischer 2007 measures f / gamma ~ 0.03-0.1 in viscous suspending media);
//  - the capillary number mu gamma a / mu_s (a = 3.91 um) of the run.
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "app/errors.hpp"
#include "app/validation/cell_rotation.hpp"
#include "app/validation/monitor.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/wall_body.hpp"

namespace hemosph::app {
namespace {

class RbcShear final : public Monitor<3> {
 public:
  RbcShear(const Scene<3>& s, std::string regime, double modulus_scale)
      : regime_(std::move(regime)), modulus_scale_(modulus_scale) {
    double top = -1e300, bottom = 1e300;
    for (const auto& b : s.coupling.bodies())
      if (const auto* w = dynamic_cast<const coupling::WallBody<3>*>(b.get())) {
        top = std::max(top, w->velocity()[0]);
        bottom = std::min(bottom, w->velocity()[0]);
      }
    if (s.layout.conduit != Conduit::channel || !(s.layout.gap > 0.0))
      throw InputError("validation: rbc_shear needs walls on y_min and y_max (a plane Couette cell)");
    gamma_ = (top - bottom) / s.layout.gap;
    if (gamma_ == 0.0) throw InputError("validation: rbc_shear needs the walls to slide (walls[].velocity along x)");
    if (!s.cells) throw InputError("validation: rbc_shear needs one cell (cells.at)");
    cells_ = s.cells->markers;
    if (cells_->count() != 1) throw InputError("validation: rbc_shear needs exactly one cell");
    end_ = s.run.end_time;
    mu_ = s.scales.kinematic_viscosity * s.solver->model().rho0;
    shear_modulus_ = s.cells->shear_modulus;
  }

  void sample(double t, Scene<3>&) override {
    if (t == last_) return;
    last_ = t;
    const auto x = cells_->cell(0).positions();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& q : x) c += q;
    c /= static_cast<double>(x.size());
    Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
    for (const auto& q : x) g += (q - c) * (q - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(g);
    // Extents along the principal axes: thickness (smallest) and diameter (largest).
    auto extent = [&](const Eigen::Vector3d& d) {
      double lo = 1e300, hi = -1e300;
      for (const auto& q : x) lo = std::min(lo, (q - c).dot(d)), hi = std::max(hi, (q - c).dot(d));
      return hi - lo;
    };
    aspect_ = extent(eig.eigenvectors().col(0)) / extent(eig.eigenvectors().col(2));
    // Inclination of the longest axis in the shear plane, modulo pi, unwrapped.
    const Eigen::Vector3d a = eig.eigenvectors().col(2);
    double th = std::atan2(a.y(), a.x());
    if (!theta_.empty()) th += std::numbers::pi * std::round((theta_.back() - th) / std::numbers::pi);
    // Membrane phase: mean over the nodes near the shear plane through the centroid.
    if (nodes_.empty()) {
      const double depth = extent(Eigen::Vector3d::UnitZ());
      for (std::size_t k = 0; k < x.size(); ++k)
        if (std::abs(x[k].z() - c.z()) < 0.25 * depth) nodes_.push_back(k);
      phase_.assign(nodes_.size(), 0.0);
    }
    double dphi = 0.0;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      const Eigen::Vector3d r = x[nodes_[n]] - c;
      double ph = std::atan2(r.y(), r.x());
      if (!times_.empty()) ph += 2.0 * std::numbers::pi * std::round((phase_[n] - ph) / (2.0 * std::numbers::pi));
      if (!times_.empty()) dphi += ph - phase_[n];
      phase_[n] = ph;
    }
    phi_.push_back((phi_.empty() ? 0.0 : phi_.back()) + (nodes_.empty() ? 0.0 : dphi / nodes_.size()));
    theta_.push_back(th);
    times_.push_back(t);
  }

  std::vector<MetricRow> results() const override {
    std::size_t k0 = 0;
    while (k0 < times_.size() && times_[k0] < 0.4 * end_) ++k0;
    if (times_.size() < k0 + 3)
      return {{"rbc_shear", std::nan(""), "too few samples in the last 60 % of the run", 0.0, false}};
    const double dt = times_.back() - times_[k0];
    double lo = 1e300, hi = -1e300;
    for (std::size_t k = k0; k < theta_.size(); ++k) lo = std::min(lo, theta_[k]), hi = std::max(hi, theta_[k]);
    const double membrane_turn = std::abs(phi_.back() - phi_[k0]);
    const std::string observed = rotation_regime(hi - lo, membrane_turn);
    const bool tumbling = observed == "tumbling";
    const double f = membrane_turn / dt / (2.0 * std::numbers::pi);
    const double ca = mu_ * std::abs(gamma_) * 3.91e-6 / shear_modulus_;
    std::vector<MetricRow> rows;
    rows.push_back(
        {fmt::format("regime: {} (over the last 60 %: inclination swept {:.0f} deg, membrane turned {:.0f} deg; "
                     "shear rate {:.4g} 1/s{})",
                     observed, (hi - lo) * 180.0 / std::numbers::pi, membrane_turn * 180.0 / std::numbers::pi, gamma_,
                     modulus_scale_ != 1.0 ? fmt::format(", moduli x {:g}: as {:.4g} 1/s physically", modulus_scale_,
                                                         gamma_ / modulus_scale_)
                                           : std::string()),
         tumbling ? 1.0 : 0.0, "validation.regime: " + regime_, 0.0, regime_.empty() || regime_ == observed});
    if (tumbling) {
      // The Jeffery orbit from the window's first inclination, at the rate that turns it as far as
      // the cell turned (cell_rotation.hpp): the measured period is Jeffery's over that factor.
      const double jeffery = 2.0 * std::numbers::pi * (aspect_ + 1.0 / aspect_) / std::abs(gamma_);
      const double k = jeffery_rate_factor(theta_[k0], theta_.back() - theta_[k0], dt, gamma_, aspect_);
      const double period = jeffery / k;
      MetricRow r{fmt::format("tumbling period {:.4g} s = {:.3g} / gamma (Jeffery orbit fitted over the window)",
                              period, period * std::abs(gamma_)),
                  period / jeffery, fmt::format("Jeffery 1922, oblate r = {:.3f}: {:.4g} s (ratio)", aspect_, jeffery),
                  0.0, true};
      r.informational = true;
      rows.push_back(r);
    }
    MetricRow fm{fmt::format("membrane rotation frequency {:.4g} Hz, f / gamma", f), f / std::abs(gamma_),
                 "tank-treading ~0.03-0.1 (Fischer 2007); a rigid body: its tumbling rate", 0.0, true};
    fm.informational = true;
    rows.push_back(fm);
    MetricRow c{fmt::format("capillary number mu gamma a / mu_s (a = 3.91 um, mu_s = {:.4g} N/m)", shear_modulus_), ca,
                "-", 0.0, true};
    c.informational = true;
    rows.push_back(c);
    return rows;
  }

 private:
  const coupling::CellMarkers* cells_ = nullptr;
  std::string regime_;
  double modulus_scale_ = 1.0, shear_modulus_ = 0, gamma_ = 0, end_ = 0, mu_ = 0, last_ = -1, aspect_ = 0;
  std::vector<std::size_t> nodes_;
  std::vector<double> phase_, times_, theta_, phi_;
};

}  // namespace

template <int D>
std::unique_ptr<Monitor<D>> make_rbc_shear_monitor(const Scene<D>& scene, const std::string& regime,
                                                   double modulus_scale) {
  if constexpr (D == 3)
    return std::make_unique<RbcShear>(scene, regime, modulus_scale);
  else
    throw InputError("validation: rbc_shear is a 3D case (cells are 3D bodies)");
}

template std::unique_ptr<Monitor<2>> make_rbc_shear_monitor<2>(const Scene<2>&, const std::string&, double);
template std::unique_ptr<Monitor<3>> make_rbc_shear_monitor<3>(const Scene<3>&, const std::string&, double);

}  // namespace hemosph::app

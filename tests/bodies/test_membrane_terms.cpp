// SPDX-License-Identifier: MIT
// The membrane's conservative terms: forces are minus the gradient of the energy (checked by
// central differences), they sum to zero net force and torque on any configuration, and the
// resting cell is free of force. Plus the resting mesh itself against the Evans-Fung formula.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <memory>
#include <random>

#include "bodies/cells/area_conservation.hpp"
#include "bodies/cells/dihedral_bending.hpp"
#include "bodies/cells/evans_fung_1972.hpp"
#include "bodies/cells/volume_conservation.hpp"
#include "bodies/cells/wlc_pow_spring.hpp"

namespace hb = hemosph::bodies;

namespace {

const hb::MembraneMesh& mesh252() {
  static const hb::MembraneMesh m = hb::make_evans_fung_mesh(5);
  return m;
}

// Moduli in the module's units (nN/um, nN um, nN/um^2), of the size used for real cells.
std::vector<std::unique_ptr<hb::MembraneTerm>> all_terms(const hb::MembraneMesh& m) {
  std::vector<std::unique_ptr<hb::MembraneTerm>> t;
  t.push_back(std::make_unique<hb::WlcPowSpring>(m, 6.3e-3, 1.0 / 2.2, 2.0));
  t.push_back(std::make_unique<hb::DihedralBending>(m, 2e-4));
  t.push_back(std::make_unique<hb::AreaConservation>(m, 5.0, 0.1));
  t.push_back(std::make_unique<hb::VolumeConservation>(m, 5.0));
  return t;
}

hb::Positions perturbed(const hb::MembraneMesh& m, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  hb::Positions x = m.vertices;
  for (auto& p : x) p += Eigen::Vector3d(u(rng), u(rng), u(rng));
  // and a stretch along x, as in the tweezers test
  for (auto& p : x) p.x() *= 1.2;
  return x;
}

}  // namespace

TEST(EvansFungMesh, ResolutionsAreaVolumeAndEdges) {
  // Formula values (validation CSV header): area 134.09 um^2, volume 94.09 um^3. A polygonal
  // surface inscribed in a convex-ish one is smaller; the deficit falls as edge^2, so at ~500
  // vertices 1.5 % in area and 2.5 % in volume, at ~2000 under 0.5 % and 0.7 %.
  const int want[] = {252, 492, 1002, 1962};
  const double area_tol[] = {0.03, 0.015, 0.008, 0.005};
  const double vol_tol[] = {0.05, 0.025, 0.012, 0.007};
  for (int k = 0; k < 4; ++k) {
    const hb::MembraneMesh m = hb::make_evans_fung_mesh(hb::geodesic_frequency_for(want[k]));
    EXPECT_EQ(static_cast<int>(m.vertices.size()), want[k]);
    EXPECT_EQ(m.triangles.size(), 2 * m.vertices.size() - 4);  // closed genus-0 surface (Euler)
    EXPECT_NEAR(m.area(), 134.09, area_tol[k] * 134.09);
    EXPECT_NEAR(m.volume(), 94.09, vol_tol[k] * 94.09);
    EXPECT_LT(m.area(), 134.09);
    const auto e = m.edge_lengths();
    EXPECT_LT(e.max / e.min, 1.6) << "near-uniform edges";
    double dmax = 0.0;
    for (const auto& v : m.vertices) dmax = std::max(dmax, std::hypot(v.x(), v.y()));
    EXPECT_NEAR(2.0 * dmax, 7.82, 1e-6);  // the rim vertices lie on the equator
    const hb::EvansFungShape s;
    for (const auto& v : m.vertices) ASSERT_NEAR(s.implicit(v), 0.0, 1e-10);  // on the surface
  }
}

TEST(MembraneTerms, ForceIsMinusEnergyGradient) {
  const auto& m = mesh252();
  const auto terms = all_terms(m);
  const hb::Positions x = perturbed(m, 0.05, 7);
  for (const auto& t : terms) {
    hb::Positions f(x.size(), Eigen::Vector3d::Zero());
    t->add_forces(x, f);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < x.size(); i += 7)
      for (int c = 0; c < 3; ++c) {
        const double h = 1e-6;  // um; central differences are then accurate to ~h^2 U''' ~ 1e-12
        hb::Positions xp = x, xm = x, dummy(x.size(), Eigen::Vector3d::Zero());
        xp[i][c] += h;
        xm[i][c] -= h;
        const double up = t->add_forces(xp, dummy), um = t->add_forces(xm, dummy);
        const double fd = -(up - um) / (2.0 * h);
        worst = std::max(worst, std::abs(fd - f[i][c]));
        scale = std::max(scale, std::abs(f[i][c]));
      }
    // Round-off of the energy difference: ~1e-16 U / h; relative to the largest force component.
    EXPECT_LT(worst, 1e-5 * scale) << t->name();
    EXPECT_GT(scale, 0.0) << t->name();
  }
}

TEST(MembraneTerms, ZeroNetForceAndTorque) {
  const auto& m = mesh252();
  const auto terms = all_terms(m);
  for (unsigned seed : {1u, 2u, 3u}) {
    hb::Positions x = perturbed(m, 0.1, seed);
    for (auto& p : x) p += Eigen::Vector3d(40.0, -25.0, 13.0);  // away from the origin
    for (const auto& t : terms) {
      hb::Positions f(x.size(), Eigen::Vector3d::Zero());
      t->add_forces(x, f);
      Eigen::Vector3d net = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
      double fmax = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        net += f[i];
        torque += x[i].cross(f[i]);
        fmax = std::max(fmax, f[i].norm());
      }
      // Round-off of sums of ~1000 terms of size fmax, and torques at lever arms ~50 um.
      EXPECT_LT(net.norm(), 1e-12 * fmax * x.size()) << t->name();
      EXPECT_LT(torque.norm(), 1e-12 * 50.0 * fmax * x.size()) << t->name();
    }
  }
}

TEST(MembraneTerms, RestingCellIsFreeOfForce) {
  const auto& m = mesh252();
  for (const auto& t : all_terms(m)) {
    hb::Positions f(m.vertices.size(), Eigen::Vector3d::Zero());
    const double u = t->add_forces(m.vertices, f);
    double fmax = 0.0;
    for (const auto& v : f) fmax = std::max(fmax, v.norm());
    // Springs at rest length, hinges at their rest angle, areas and volume at rest: zero up to
    // round-off (forces here are ~1e-3 nN per 1 % strain).
    EXPECT_LT(fmax, 1e-12) << t->name();
    if (t->name() != "wlc_pow_spring") {
      EXPECT_NEAR(u, 0.0, 1e-14) << t->name();
    }
  }
}

TEST(WlcPowSpring, LinearModulusAndStrainHardening) {
  // The tangent stiffness at rest is 4 mu0 / sqrt(3) for every spring (so mu0 = sqrt(3) k / 4,
  // Fedosov et al. 2010 Eq. 12), and grows without bound as l -> lmax = 2.2 l0.
  const auto& m = mesh252();
  const double mu0 = 6.3e-3;
  const hb::WlcPowSpring s(m, mu0, 1.0 / 2.2, 2.0);
  for (std::size_t e = 0; e < m.edges.size(); e += 50) {
    const double l0 = (m.vertices[m.edges[e][1]] - m.vertices[m.edges[e][0]]).norm();
    EXPECT_NEAR(s.tension(e, l0), 0.0, 1e-14);
    const double h = 1e-6 * l0;
    const double k0 = (s.tension(e, l0 + h) - s.tension(e, l0 - h)) / (2 * h);
    EXPECT_NEAR(k0, 4.0 * mu0 / std::sqrt(3.0), 1e-6 * k0);
    const double k_high = (s.tension(e, 2.0 * l0 + h) - s.tension(e, 2.0 * l0 - h)) / (2 * h);
    EXPECT_GT(k_high, 20.0 * k0);  // at 100 % strain the WLC spring is far stiffer
  }
}

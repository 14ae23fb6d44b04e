// SPDX-License-Identifier: MIT
// Womersley (1955) flow: the fully developed oscillatory flow driven by -dp/dx = A cos(omega t)
// (or a body force A/rho cos(omega t)) in a plane channel (walls at y = +-h) and a circular pipe
// (radius R), with alpha = h sqrt(omega/nu) or R sqrt(omega/nu). Each quantity is a complex
// amplitude Z, normalised by its steady value under the constant gradient A, such that the
// quantity is Re{Z e^{i omega t}}:
//   velocity   u / U,    U = A h^2/(2 mu) (channel centre line), A R^2/(4 mu) (pipe centre line)
//   flow rate  q / q_s,  q_s = 2 A h^3/(3 mu) per unit depth, Q_s = pi A R^4/(8 mu)
//   wall shear tau / tau_s, tau_s = A h, A R/2   (force per area of the fluid on the wall, +x)
// (the published table womersley_flowrate_wss.csv uses these normalisations; its header's channel
// q_s = 4 A h^3/(3 mu) is a slip: its quasi-steady limit is 1 with 2 A h^3/(3 mu), the steady flow
// rate between walls at +-h. The tests check the formulas against both tables.)
#pragma once
#include <complex>
#include <string>
#include <vector>

namespace hemosph::app::womersley {

enum class Geometry { channel, pipe };

std::complex<double> bessel_j0(std::complex<double> z);
std::complex<double> bessel_j1(std::complex<double> z);

// x = y/h or r/R in [0, 1].
std::complex<double> velocity(Geometry g, double alpha, double x);
std::complex<double> flow_rate(Geometry g, double alpha);
std::complex<double> wall_shear_stress(Geometry g, double alpha);

struct ProfileRow {
  Geometry geometry;
  double alpha, phase_deg, x, u;
};
struct IntegralRow {
  Geometry geometry;
  double alpha, phase_deg, flow_rate, wall_shear_stress;
};
std::vector<ProfileRow> read_profiles(const std::string& csv);
std::vector<IntegralRow> read_integrals(const std::string& csv);

}  // namespace hemosph::app::womersley

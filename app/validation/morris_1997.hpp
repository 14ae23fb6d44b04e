// SPDX-License-Identifier: MIT
// Start-up plane Poiseuille and Couette flow between walls at y = 0 and y = L, from rest
// (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214): the exact series solutions, and the relative
// L2 error of an SPH velocity field against them. The series is checked against the published
// table ../shared/validation/morris1997_startup_poiseuille_couette.csv by the tests.
#pragma once
#include <string>
#include <vector>

namespace hemosph::app::morris1997 {

// u(y, t) for a body force F per unit mass.
double poiseuille(double y, double t, double L, double F, double nu);
// u(y, t) for the upper wall moving at V0 from t = 0.
double couette(double y, double t, double L, double V0, double nu);

struct ReferenceRow {
  std::string flow;  // "poiseuille" or "couette"
  double t;          // s; +inf for the steady state
  double y_over_L;
  double u;  // m/s
};
// Reads the published table (comment lines starting with '#', then a header).
std::vector<ReferenceRow> read_reference(const std::string& csv_path);

// sqrt(sum (u - u_exact)^2 / sum u_exact^2).
double relative_l2(const std::vector<double>& u, const std::vector<double>& u_exact);

}  // namespace hemosph::app::morris1997

// SPDX-License-Identifier: MIT
// Hydrostatic column with dynamic boundary particles (cases/validation/hydrostatic_2d.yaml, quick
// variant H/40), with either integrator: the wall particle pressure within the documented 5 % of
// rho g (H + dp/2), the wall pressure from forces within 5 % of rho g H, its noise, the force balance
// within 1e-3 of the weight, and no fluid behind the wall.
#include "tests/validation/quick_case.hpp"

namespace {
void expect_column_holds(const std::vector<std::string>& sets) {
  const auto r = run_quick_case("hydrostatic_2d", sets);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows.size(), 5u);
  EXPECT_LT(r.rows[0].value, 0.05);  // measured 3.9 %
  EXPECT_LT(r.rows[1].value, 0.05);  // measured 0.16 %
  EXPECT_LT(r.rows[2].value, 0.05);  // measured 0.31 %
  EXPECT_LT(r.rows[3].value, 1e-3);  // measured 6.7e-5
  EXPECT_EQ(r.rows[4].value, 0.0);   // no leakage
  for (const auto& row : r.rows) EXPECT_TRUE(row.pass) << row.metric;
}
}  // namespace

TEST(Hydrostatic, QuickCasePasses) { expect_column_holds({}); }

// Verlet with its halved acoustic step (time_step.hpp) holds the column as well as symplectic.
TEST(Hydrostatic, QuickCasePassesWithVerlet) { expect_column_holds({"methods.integrator=verlet"}); }

// SPDX-License-Identifier: MIT
// Red cells through an inlet (cells.inflow, app/cells/cell_inflow.hpp) in the open capillary case,
// shortened: the first cell enters at the first step, the fluid it takes is booked so that the
// fluid's mass balance closes to round-off, no fluid is inside its membrane afterwards, it moves
// downstream with the flow, and the parked spares stay where they are.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "app/case/reader.hpp"
#include "app/observers/observer.hpp"
#include "app/scene.hpp"
#include "bodies/cells/membrane_mesh.hpp"
#include "coupling/cell_markers.hpp"
#include "coupling/coupled_step.hpp"

namespace {

double fluid_mass(const hemosph::fluid::ParticleSet<3>& p) {
  double m = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) m += p.mass[i];
  return m;
}

}  // namespace

TEST(CellInflow, ACellEntersTakesItsPlaceFromTheFluidAndMovesWithTheFlow) {
  namespace app = hemosph::app;
  const app::CaseReader r(HEMOSPH_SOURCE_DIR "/cases/cells/rbc_capillary_inflow.yaml",
                          {"vessel.length=12 um", "time.end=1.5 ms"});
  auto s = app::build_scene<3>(r);
  s->solver->initialize();
  const auto dir = std::filesystem::temp_directory_path() / "hemosph_cell_inflow_test";
  std::filesystem::create_directories(dir);
  auto observers = app::make_observers<3>(*s, dir.string(), app::Resume{});
  const auto& cells = *s->cells->markers;
  const auto start = cells.cells().positions();
  const double m0 = fluid_mass(s->solver->particles());
  auto step = [&] {
    app::StepInfo info;
    info.dt = hemosph::coupling::coupled_step(*s->solver, s->coupling);
    for (auto& o : observers) o->on_step(*s, info);
  };
  step();
  // One cell in, the rest of the pool parked.
  std::size_t active = 0, which = 0;
  for (std::size_t c = 0; c < cells.count(); ++c)
    if (cells.cells().mode(c) == hemosph::bodies::CellMode::active) ++active, which = c;
  ASSERT_EQ(active, 1u);
  const Eigen::Vector3d entered_at = cells.cell(which).measure().centroid;
  while (s->solver->time() < 1.5e-3) step();

  // Mass: the fluid's change is the inflow minus the outflow minus what the cell took (plus what
  // leaving cells gave back: none yet), to round-off (sums of ~10^3 masses: 1e-12 relative).
  nlohmann::json summary;
  for (auto& o : observers)
    if (o->name() == "cell_inflow") summary = *o->summary();
  const auto& L = s->solver->open_boundary_ledger();
  const double displaced = summary.at("fluid_mass_displaced_kg").get<double>();
  const double refilled = summary.at("fluid_mass_refilled_kg").get<double>();
  EXPECT_GT(displaced, 0.0);
  EXPECT_EQ(refilled, 0.0);
  const double change = fluid_mass(s->solver->particles()) - m0;
  EXPECT_NEAR(change, L.mass_in - L.mass_out - displaced + refilled, 1e-12 * m0);
  std::printf("  fluid mass change %.6g kg, in - out - displaced %.6g kg, displaced %.4g kg\n", change,
              L.mass_in - L.mass_out - displaced, displaced);

  // No fluid particle inside the membrane (the winding number of its surface about the particle).
  const auto& p = s->solver->particles();
  const auto x = cells.cell(which).positions();
  std::size_t inside = 0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i) && hemosph::bodies::winding_number(x, cells.cell(which).rest(), p.position[i] / 1e-6) > 0.5)
      ++inside;
  EXPECT_EQ(inside, 0u);

  // Downstream with the flow: the mean speed is 1 mm/s; a cell near the axis of a Poiseuille flow
  // travels at 1-2 times it, so over 1.5 ms its centroid moves 1.5-3 um (half of 1.5 um: the lower
  // bound less the start-up of the cell from the interpolated fluid velocity).
  const double moved = cells.cell(which).measure().centroid.x() - entered_at.x();
  std::printf("  the cell moved %.3f um in %.3g ms\n", moved, 1e3 * s->solver->time());
  EXPECT_GT(moved, 0.75);
  EXPECT_LT(moved, 3.5);
  EXPECT_EQ(summary.at("entered").get<int>(), 1);
  // The spares did not move.
  const auto now = cells.cells().positions();
  for (std::size_t c = 0; c < cells.count(); ++c) {
    if (c == which) continue;
    for (std::size_t k = cells.first_marker(c); k < cells.first_marker(c + 1); ++k)
      ASSERT_EQ((now[k] - start[k]).norm(), 0.0);
  }
  std::filesystem::remove_all(dir);
}

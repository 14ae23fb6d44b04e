// SPDX-License-Identifier: MIT
// The run's own keys (name, time, output, checks) and the validation block.
#include <filesystem>
#include <numbers>

#include "app/scene/draft.hpp"

namespace hemosph::app::scene {

RunSettings read_run_settings(const CaseReader& r) {
  RunSettings run;
  run.name = r.case_name();
  run.end_time = r.quantity("time.end");
  run.output_interval = r.optional_quantity("output.interval").value_or(run.end_time / 20.0);
  run.probe_interval = r.optional_quantity("output.probe_interval").value_or(run.output_interval / 10.0);
  if (run.output_interval > run.end_time) r.fail("output.interval", "is longer than time.end");
  if (run.probe_interval > run.output_interval)
    r.fail("output.probe_interval", "must not be longer than output.interval");
  run.snapshots = r.boolean("output.snapshots");
  run.checkpoint_steps = r.integer("output.checkpoint_steps");
  run.checkpoint_wall_seconds = r.quantity("output.checkpoint_wall_time");
  run.max_steps = r.integer("time.max_steps");
  run.density_band = r.quantity("checks.density_band");
  run.dt_floor = r.quantity("checks.dt_floor");
  run.growth_factor = r.quantity("checks.growth_factor");
  run.growth_steps = static_cast<int>(r.integer("checks.growth_steps"));
  return run;
}

std::optional<ValidationSpec> read_validation(const CaseReader& r) {
  if (!r.has("validation")) return std::nullopt;
  ValidationSpec v;
  v.type = r.choice("validation.type");
  if (auto ref = r.optional_text("validation.reference")) {
    v.reference = (std::filesystem::path(r.directory()) / *ref).lexically_normal().string();
    if (!file_exists(v.reference)) r.fail("validation.reference", "file not found: " + v.reference);
  }
  v.tolerance = r.quantity("validation.tolerance");
  v.transient_tolerance = r.optional_quantity("validation.transient_tolerance");
  v.force_tolerance = r.optional_quantity("validation.force_tolerance");
  v.permeability = r.optional_quantity("validation.permeability");
  v.darcy_tolerance = r.optional_quantity("validation.darcy_tolerance");
  v.noise_tolerance = r.optional_quantity("validation.noise_tolerance");
  v.pressure_tolerance = r.optional_quantity("validation.pressure_tolerance");
  if (auto regime = r.optional_text("validation.regime")) v.regime = *regime;
  if (auto ph = r.optional_quantity("validation.phase_tolerance")) v.phase_tolerance = *ph * 180.0 / std::numbers::pi;
  v.reader = std::make_shared<const CaseReader>(r);
  return v;
}

}  // namespace hemosph::app::scene

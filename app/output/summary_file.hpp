// SPDX-License-Identifier: MIT
// summary.json, the one outcome file every experiment writes: written to a temporary file, checked,
// and renamed over the old one, so that a reader finds the previous summary or the new one, never a
// torn one. A write that fails is the outcome's output failure (exit 4) and leaves no .tmp behind.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run_loop.hpp"
#include "app/validation/metric.hpp"

namespace hemosph::app {

// "completed", "interrupted" or "stopped".
std::string status_text(const RunOutcome& outcome);

// The rows of a validation table, as summary.json lists them.
nlohmann::json metric_rows_json(const std::vector<MetricRow>& rows);

// Writes j to out_dir/summary.json; on failure marks the outcome (failure, error) instead of throwing.
void write_summary(const std::string& out_dir, const nlohmann::json& j, RunOutcome& outcome);

}  // namespace hemosph::app

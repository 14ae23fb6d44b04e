// SPDX-License-Identifier: MIT
#include "app/output/summary_file.hpp"

#include <filesystem>
#include <fstream>

namespace hemosph::app {

std::string status_text(const RunOutcome& o) {
  return o.completed ? "completed" : o.interrupted ? "interrupted" : "stopped";
}

nlohmann::json metric_rows_json(const std::vector<MetricRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : rows)
    out.push_back({{"metric", m.metric},
                   {"value", m.value},
                   {"reference", m.reference},
                   {"tolerance", m.tolerance},
                   {"pass", m.pass},
                   {"informational", m.informational}});
  return out;
}

void write_summary(const std::string& out_dir, const nlohmann::json& j, RunOutcome& outcome) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(out_dir) / "summary.json").string(), tmp = path + ".tmp";
  std::error_code ec;
  {
    std::ofstream o(tmp);
    o << j.dump(2) << "\n";
    o.close();
    if (o) fs::rename(tmp, path, ec);
    if (o && !ec) return;
  }
  fs::remove(tmp, ec);
  if (outcome.failure == ExitStatus::success) outcome.failure = ExitStatus::output_failed;
  outcome.error += (outcome.error.empty() ? "" : "; ") + std::string("summary.json could not be written in ") + out_dir;
}

}  // namespace hemosph::app

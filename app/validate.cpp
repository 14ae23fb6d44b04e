// SPDX-License-Identifier: MIT
#include "app/validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "app/case/reader.hpp"
#include "app/case/text_file.hpp"
#include "app/experiment.hpp"

namespace hemosph::app {

ValidationResult run_validation_case(const std::string& case_file, bool full, const std::string& out_dir,
                                     const std::vector<std::string>& extra_sets) {
  ValidationResult result;
  std::vector<std::string> sets;
  if (!full) {
    const CaseReader plain(case_file);
    if (plain.boolean("validation.full_only")) {
      result.case_name = plain.case_name();
      result.skipped = true;
      return result;
    }
    sets = plain.overrides("validation.quick");
  }
  sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
  const CaseReader reader(case_file, sets);
  std::optional<ValidationResult> baseline;
  if (auto b = reader.optional_text("validation.baseline")) {
    const auto path = (std::filesystem::path(reader.directory()) / *b).lexically_normal().string();
    if (!file_exists(path)) reader.fail("validation.baseline", "file not found: " + path);
    // At the same resolution: the baseline takes this case's particle spacing.
    baseline = run_validation_case(path, full, out_dir,
                                   {fmt::format("particles.spacing={:.17g} m", reader.quantity("particles.spacing"))});
  }
  auto experiment = make_experiment(reader);
  result.case_name = experiment->name() + (full ? "" : " (quick)");
  std::ostringstream log;
  RunOptions opt;
  opt.out_dir = (std::filesystem::path(out_dir) / experiment->name()).string();
  opt.case_file = case_file;
  opt.progress = false;
  opt.log = &log;
  const RunOutcome o = experiment->run(opt);
  result.rows = o.metrics;
  result.wall_seconds = o.wall_seconds;
  if (!o.completed)
    result.error = o.error;
  else if (o.metrics.empty())
    result.error = "the case has no validation block";
  if (baseline && result.error.empty()) {
    if (!baseline->error.empty()) {
      result.error = "baseline " + baseline->case_name + ": " + baseline->error;
      return result;
    }
    // Row by row against the baseline: this error / the baseline's, where both measure the same
    // thing. A tenth of the row's tolerance is the floor of the denominator: errors far below the
    // target are round-off and lattice noise, not a ratio worth holding a method to. Rows match by
    // their name up to its parenthesis, which may quote the run's own values.
    auto key = [](const std::string& metric) { return metric.substr(0, metric.find(" (")); };
    const double ratio = reader.quantity("validation.baseline_ratio");
    std::vector<MetricRow> compared;
    for (const auto& row : result.rows) {
      compared.push_back(row);
      for (const auto& base : baseline->rows) {
        if (key(base.metric) != key(row.metric) || !(row.tolerance > 0.0)) continue;
        const double denominator = std::max(std::abs(base.value), 0.1 * row.tolerance);
        MetricRow r;
        r.metric = row.metric + " / baseline";
        r.value = std::abs(row.value) / denominator;
        r.reference = baseline->case_name;
        r.tolerance = ratio;
        r.pass = r.value <= ratio;
        compared.push_back(r);
      }
    }
    result.rows = std::move(compared);
  }
  return result;
}

bool validate_folder(const std::vector<std::string>& folders, bool full, const std::string& out_dir,
                     std::ostream& out) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& folder : folders) {
    if (!fs::is_directory(folder)) {
      out << "no such folder: " << folder << "\n";
      return false;
    }
    std::vector<std::string> here;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".yaml") here.push_back(e.path().string());
    std::sort(here.begin(), here.end());
    // Folders of ordinary cases (cases/cells) hold some validation cases: those with the block.
    for (const auto& f : here) {
      bool validation = true;
      try {
        validation = static_cast<bool>(YAML::Load(read_text_file(f, ""))["validation"]);
      } catch (const std::exception&) {
      }  // unreadable: let the case report its own error
      if (validation) files.push_back(f);
    }
  }
  if (files.empty()) {
    out << "no validation cases (*.yaml with a validation block) in " << fmt::format("{}", fmt::join(folders, ", "))
        << "\n";
    return false;
  }
  bool all = true;
  const std::string head = fmt::format("{:<28} {:<58} {:>10} {:<40} {:>9} {:<5} {:>8}", "case", "metric", "value",
                                       "reference", "tolerance", "pass", "wall s");
  out << head << "\n" << std::string(head.size(), '-') << "\n";
  for (const auto& f : files) {
    ValidationResult r;
    try {
      r = run_validation_case(f, full, out_dir);
    } catch (const std::exception& e) {
      r.case_name = fs::path(f).stem().string();
      r.error = e.what();
    }
    if (r.skipped) {
      out << fmt::format("{:<28} skipped: full resolution only (hemosph validate --full)\n", r.case_name);
      continue;
    }
    if (!r.error.empty()) {
      out << fmt::format("{:<28} ERROR: {}\n", r.case_name, r.error);
      all = false;
      continue;
    }
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      const auto& m = r.rows[k];
      out << fmt::format("{:<28} {:<58} {:>10.4g} {:<40} {:>9.3g} {:<5} {:>8}\n", k == 0 ? r.case_name : "", m.metric,
                         m.value, m.reference, m.tolerance,
                         m.informational ? "info"
                         : m.pass        ? "pass"
                                         : "FAIL",
                         k == 0 ? fmt::format("{:.1f}", r.wall_seconds) : "");
      all = all && (m.pass || m.informational);
    }
  }
  out << (all ? "all validation rows pass\n" : "VALIDATION FAILED\n");
  return all;
}

}  // namespace hemosph::app

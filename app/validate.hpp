// SPDX-License-Identifier: MIT
// `hemosph validate`: runs every validation case of the given folders (cases/validation and cases/cells by default) and
// prints the table case | metric | value | reference | tolerance | pass | wall time. Without --full each case runs its
// `validation.quick` variant (coarser, shorter), the one the test suite also runs.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "app/validation/metric.hpp"

namespace hemosph::app {

struct ValidationResult {
  std::string case_name;
  std::vector<MetricRow> rows;
  double wall_seconds = 0.0;
  std::string error;     // a case that failed to run
  bool skipped = false;  // a full-only case in a quick validation
};

// Runs one validation case (quick variant unless full) with outputs under out_dir.
ValidationResult run_validation_case(const std::string& case_file, bool full, const std::string& out_dir,
                                     const std::vector<std::string>& extra_sets = {});

// Runs all validation cases of the folders; prints the table; returns true when every row passes.
bool validate_folder(const std::vector<std::string>& folders, bool full, const std::string& out_dir, std::ostream& out);

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// One row of a validation table: a measured value against its reference, with the tolerance.
#pragma once
#include <string>

namespace hemosph::app {

struct MetricRow {
  std::string metric;     // what was measured
  double value = 0.0;     // measured (for errors: the relative error)
  std::string reference;  // what it is compared with
  double tolerance = 0.0;
  bool pass = false;
  // A figure the table reports without a pass criterion (shown as `info`; never fails a run).
  bool informational = false;
};

}  // namespace hemosph::app

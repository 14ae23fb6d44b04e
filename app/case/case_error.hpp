// SPDX-License-Identifier: MIT
// A problem with a case file: where (file, line, column, key path) and what is allowed.
#pragma once
#include <stdexcept>
#include <string>

namespace hemosph::app {

struct CaseError : std::runtime_error {
  CaseError(const std::string& location, const std::string& path, const std::string& message)
      : std::runtime_error(location + ": " + (path.empty() ? "" : path + ": ") + message),
        location(location), path(path) {}
  std::string location;  // "file.yaml:12:5", "file.yaml", or "--set key=value"
  std::string path;      // key path, e.g. "fluid.density"
};

}  // namespace hemosph::app

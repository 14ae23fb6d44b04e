// SPDX-License-Identifier: MIT
// A problem with a case file: where (file, line, column, key path) and what is allowed (exit 2).
#pragma once
#include <string>

#include "app/errors.hpp"

namespace hemosph::app {

struct CaseError : InputError {
  CaseError(const std::string& location, const std::string& path, const std::string& message)
      : InputError(location + ": " + (path.empty() ? "" : path + ": ") + message), location(location), path(path) {}
  std::string location;  // "file.yaml:12:5", "file.yaml", or "--set key=value"
  std::string path;      // key path, e.g. "fluid.density"
};

}  // namespace hemosph::app

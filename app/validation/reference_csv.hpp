// SPDX-License-Identifier: MIT
// The published reference tables (cases/validation/reference/*.csv): '#' comment lines, one header
// row, then comma-separated data. Returns the data rows as text cells.
#pragma once
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/errors.hpp"

namespace hemosph::app {

inline std::vector<std::vector<std::string>> read_reference_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open reference " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace hemosph::app

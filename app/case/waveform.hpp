// SPDX-License-Identifier: MIT
// Tabulated waveforms (body_force.waveform, open_boundaries.inlet.waveform): one period of "time,
// value" rows, every bad row reported with the file and line (not its content).
#pragma once
#include <fmt/format.h>

#include <sstream>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/case/text_file.hpp"
#include "app/case/units.hpp"
#include "app/errors.hpp"
#include "fluid/model.hpp"

namespace hemosph::app {

// One period of "time, value" rows ('#' comments and a header allowed) from `path`, for the case
// key `key` (which the errors name, with the file and line): times ascending in [0, period).
inline void read_table(const CaseReader& r, const std::string& key, const std::string& path, double period,
                       const char* units, std::vector<double>& times, std::vector<double>& values) {
  std::vector<std::string> lines;
  try {
    lines = read_text_lines(path, "waveform");
  } catch (const InputError& e) {
    r.fail(key, e.what());
  }
  int number = 0;
  for (const std::string& line : lines) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string a, b;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    const auto t = parse_quantity(a, nullptr), v = parse_quantity(b, nullptr);
    if (!t || !v) {
      if (times.empty()) continue;  // a header line
      r.fail(key, fmt::format("{}:{}: expected 'time, value' numbers ({})", path, number, units));
    }
    if (!times.empty() && !(t->value > times.back()))
      r.fail(key, fmt::format("{}:{}: times must increase", path, number));
    times.push_back(t->value);
    values.push_back(v->value);
  }
  if (times.empty()) r.fail(key, path + " holds no data rows");
  if (times.front() < 0.0 || times.back() >= period)
    r.fail(key, fmt::format("{}: times must lie in [0, period) = [0, {:g}) s", path, period));
}

// One period of a tabulated forcing (body_force.waveform, m/s^2).
template <int D>
inline void read_waveform(const CaseReader& r, const std::string& path, fluid::Forcing<D>& f) {
  read_table(r, "body_force.waveform", path, f.period, "s, m/s^2", f.table_time, f.table_value);
}

}  // namespace hemosph::app

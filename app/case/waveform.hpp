// SPDX-License-Identifier: MIT
// A tabulated body-force waveform (body_force.waveform): one period of "time, value" rows read into
// the forcing, every bad row reported with the file and line.
#pragma once
#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <string>

#include "app/case/reader.hpp"
#include "app/case/units.hpp"
#include "fluid/model.hpp"

namespace hemosph::app {

// One period of a tabulated forcing: "time, value" rows (s, m/s^2), '#' comments and a header allowed.
template <int D>
inline void read_waveform(const CaseReader& r, const std::string& path, fluid::Forcing<D>& f) {
  std::ifstream in(path);
  if (!in) r.fail("body_force.waveform", "cannot open " + path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string a, b;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    const auto t = parse_quantity(a, nullptr), v = parse_quantity(b, nullptr);
    if (!t || !v) {
      if (f.table_time.empty()) continue;  // a header line
      r.fail("body_force.waveform", fmt::format("{}:{}: expected 'time, value' numbers, got '{}'", path, number, line));
    }
    if (!f.table_time.empty() && !(t->value > f.table_time.back()))
      r.fail("body_force.waveform", fmt::format("{}:{}: times must increase", path, number));
    f.table_time.push_back(t->value);
    f.table_value.push_back(v->value);
  }
  if (f.table_time.empty()) r.fail("body_force.waveform", path + " holds no data rows");
  if (f.table_time.front() < 0.0 || f.table_time.back() >= f.period)
    r.fail("body_force.waveform", fmt::format("{}: times must lie in [0, period) = [0, {:g}) s", path, f.period));
}

}  // namespace hemosph::app

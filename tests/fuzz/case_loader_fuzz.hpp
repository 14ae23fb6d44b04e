// SPDX-License-Identifier: MIT
// Fuzz targets of the case loader and the waveform reader: any input must end in a CaseError (a
// located message, exit status 2), never a crash, a hang or another exception. Shared by the
// libFuzzer binary (scripts/fuzz.sh, clang) and the mutation replay in the test suite.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/case_error.hpp"
#include "app/case/reader.hpp"
#include "app/scene.hpp"

namespace hemosph::fuzz {

// Loads the text as a case and builds its scene. Returns false, with the message, if anything but
// a CaseError escapes. Particle and cell counts are capped so that a mutated spacing cannot exhaust
// memory and a mutated haematocrit or vessel cannot start an hours-long packing.
inline bool load_case_text(const std::string& text, const std::string& name, std::string& unexpected,
                           bool* built = nullptr) {
  try {
    // The cell cap only where the case has cells (a --set would create the section).
    std::vector<std::string> caps{"particles.max_count=200000"};
    if (app::CaseReader::from_string(text, name, caps).has("cells")) caps.push_back("cells.max_count=100");
    const app::CaseReader r = app::CaseReader::from_string(text, name, caps);
    app::with_dimension(r.dimension(), [&]<int D>() { (void)app::build_scene<D>(r); });
    if (built) *built = true;
  } catch (const app::CaseError&) {
    return true;
  } catch (const std::exception& e) {
    unexpected = e.what();
    return false;
  }
  return true;
}

// The bytes as a waveform CSV of an otherwise valid case.
inline bool load_waveform_bytes(const std::string& bytes, const std::filesystem::path& dir, std::string& unexpected) {
  const auto csv = dir / "fuzz_waveform.csv";
  std::ofstream(csv, std::ios::binary) << bytes;
  const std::string text =
      "dimension: 2\ndomain: {min: [0, 0], max: [1 mm, 1 mm], periodic: [x]}\nparticles: {spacing: 100 um}\n"
      "fluid: {kinematic_viscosity: 1.0e-6 m^2/s}\nwalls: [{side: y_min}, {side: y_max}]\ntime: {end: 0.1 s}\n"
      "body_force: {waveform: fuzz_waveform.csv, period: 0.8 s}\n";
  return load_case_text(text, (dir / "fuzz.yaml").string(), unexpected);
}

}  // namespace hemosph::fuzz

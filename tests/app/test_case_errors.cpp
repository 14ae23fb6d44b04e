// SPDX-License-Identifier: MIT
// The corpus of broken case files (tests/cases_broken, one mistake each, the expected message in the
// first line as "# expect: ..."): every one is rejected with a CaseError that names the file and,
// where the mistake is on a line, the line and column, and says what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/cells/stretch_experiment.hpp"
#include "app/experiment.hpp"
#include "app/porous/drug_walk.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;
namespace fs = std::filesystem;

namespace {

// What `hemosph check` does with a case: make its experiment (a flow scene is built and checked
// here), then check it (the stretch and drug-walk drivers read their sections there).
void load(const std::string& file) {
  const CaseReader r(file);
  std::ostringstream sink;
  make_experiment(r)->check(sink, CheckOptions{});
}

}  // namespace

TEST(CaseErrors, EveryBrokenCaseGivesALocatedError) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(HEMOSPH_SOURCE_DIR "/tests/cases_broken"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 20u);
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    ASSERT_EQ(first.rfind("# expect: ", 0), 0u) << f;
    const std::string expect = first.substr(10);
    std::size_t lines = 1;
    for (std::string l; std::getline(in, l);) ++lines;
    try {
      load(f.string());
      ADD_FAILURE() << f.filename() << " was accepted";
    } catch (const CaseError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(expect), std::string::npos) << f.filename() << ": message was: " << what;
      EXPECT_EQ(e.location.rfind(f.string(), 0), 0u) << f.filename() << ": location " << e.location;
      std::smatch m;
      const std::string loc = e.location;
      if (std::regex_search(loc, m, std::regex(R"(:(\d+):(\d+)$)"))) {
        EXPECT_GE(std::stoul(m[1]), 2u) << f.filename() << " (line 1 is the expectation comment)";
        EXPECT_LE(std::stoul(m[1]), lines) << f.filename();
      } else {
        // Only whole-file problems have no line: an empty file.
        EXPECT_NE(what.find("empty"), std::string::npos) << f.filename() << ": no line in " << what;
      }
    }
  }
}

TEST(CaseErrors, MissingFile) {
  try {
    CaseReader r("/nonexistent/case.yaml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("case file not found"), std::string::npos);
  }
}

TEST(CaseErrors, SetOverridesAreValidatedAndLocated) {
  const std::string text =
      "dimension: 2\ndomain: {min: [0, 0], max: [1 mm, 1 mm], periodic: [x]}\n"
      "particles: {spacing: 50 um}\nfluid: {kinematic_viscosity: 1.0e-6 m^2/s}\n"
      "body_force: {mean: [1.0e-4 m/s^2, 0]}\nwalls: [{side: y_min}, {side: y_max}]\ntime: {end: 0.1 s}\n";
  EXPECT_NO_THROW(CaseReader::from_string(text, "inline.yaml"));
  try {
    CaseReader::from_string(text, "inline.yaml", {"particles.spacing=-1 um"});
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_EQ(e.location, "--set particles.spacing=-1 um");
    EXPECT_NE(std::string(e.what()).find("must be > 0"), std::string::npos);
  }
  try {
    CaseReader::from_string(text, "inline.yaml", {"particles.spacng=1 um"});
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
  }
  const CaseReader r =
      CaseReader::from_string(text, "inline.yaml", {"particles.spacing=25 um", "walls[1].velocity=[1 mm/s, 0]"});
  EXPECT_DOUBLE_EQ(r.quantity("particles.spacing"), 25e-6);
  EXPECT_DOUBLE_EQ(r.vector("walls[1].velocity")[0], 1e-3);
  // A key of a section the file lacks: the section is created (the case has no checks or methods).
  const CaseReader r2 =
      CaseReader::from_string(text, "inline.yaml", {"checks.density_band=0.3", "methods.implicit_viscosity=true"});
  EXPECT_DOUBLE_EQ(r2.quantity("checks.density_band"), 0.3);
  EXPECT_TRUE(r2.boolean("methods.implicit_viscosity"));
}

TEST(CaseReader, WithoutDropsSectionsKeepsOverridesAndLeavesTheOriginal) {
  // A validation's reference run: the same case, its --set overrides applied, without its cells.
  const std::string text =
      "dimension: 3\nvessel: {shape: tube, radius: 5 um, length: 16 um}\nparticles: {spacing: 0.5 um}\n"
      "fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}\nbody_force: {mean: [384 m/s^2, 0, 0]}\n"
      "time: {end: 1 ms}\ncell: {}\ncells: {haematocrit: 0.2}\n";
  const CaseReader r = CaseReader::from_string(text, "inline.yaml", {"particles.spacing=0.8 um"});
  const CaseReader plain = r.without({"cell", "cells"}, {"time.end=2 ms"});
  EXPECT_FALSE(plain.has("cells"));
  EXPECT_FALSE(plain.has("cell"));
  EXPECT_DOUBLE_EQ(plain.quantity("particles.spacing"), 0.8e-6);
  EXPECT_DOUBLE_EQ(plain.quantity("time.end"), 2e-3);
  EXPECT_EQ(plain.file(), "inline.yaml");
  // The original is untouched (the YAML tree is copied, not shared).
  EXPECT_TRUE(r.has("cells"));
  EXPECT_DOUBLE_EQ(r.quantity("time.end"), 1e-3);
}

TEST(CaseErrors, DefaultsComeFromTheSchema) {
  const CaseReader r = CaseReader::from_string(
      "dimension: 3\ndomain: {min: [0, 0, 0], max: [1 m, 1 m, 1 m]}\nparticles: {spacing: 0.1 m}\ntime: {end: 1 s}\n"
      "methods: {viscosity: artificial}\ngravity: [0, 0, -9.81 m/s^2]\n");
  EXPECT_DOUBLE_EQ(r.quantity("fluid.density"), 1000.0);
  EXPECT_DOUBLE_EQ(r.quantity("particles.smoothing_ratio"), 1.3);
  EXPECT_EQ(r.choice("particles.kernel"), "wendland_c2");
  EXPECT_DOUBLE_EQ(r.quantity("body_force.period"), 0.8);
  EXPECT_FALSE(r.optional_quantity("fluid.sound_speed").has_value());  // computed, not defaulted
  EXPECT_EQ(r.vector("body_force.mean"), (std::vector<double>{0, 0, 0}));
}

TEST(Docs, CaseReferenceMatchesTheSchema) {
  // docs/cases.md is generated by `hemosph schema`; regenerate it when the schema changes.
  std::ifstream in(HEMOSPH_SOURCE_DIR "/docs/cases.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_EQ(doc.str(), schema_markdown()) << "run: build/hemosph schema > docs/cases.md";
}

TEST(CaseErrors, LennardJonesRangeIsReadAndBoundedByTheSupport) {
  // r0 of Eq. 4-18 / 3-7 (methods.lj_range): default the spacing, read in SI, refused beyond the
  // kernel's support (Wendland C2, h = 1.3 dp: support 2.6 dp), where no pair is ever visited.
  const std::string text =
      "dimension: 2\ndomain: {min: [0, 0], max: [1 mm, 1 mm], periodic: [x]}\nparticles: {spacing: 50 um}\n"
      "fluid: {kinematic_viscosity: 1.0e-6 m^2/s, sound_speed: 1 cm/s}\nwalls: [{side: y_min}, {side: y_max}]\n"
      "methods: {wall_model: lennard_jones}\ntime: {end: 0.1 s}\n";
  auto model_of = [&](const std::vector<std::string>& sets) {
    const CaseReader r = CaseReader::from_string(text, "inline.yaml", sets);
    return build_scene<2>(r)->solver->model();
  };
  EXPECT_DOUBLE_EQ(model_of({}).lj_range, 50e-6);
  EXPECT_DOUBLE_EQ(model_of({"methods.lj_range=75 um"}).lj_range, 75e-6);
  EXPECT_THROW(model_of({"methods.lj_range=140 um"}), CaseError);
}

// SPDX-License-Identifier: MIT
// The open-ended quick variants pass their rows (docs/open_boundaries.md): the open channel
// (cases/validation/poiseuille_open_2d.yaml: profile, pressure gradient, outlet pressure, mass
// balance), the open 75 % stenosis (stenosis_open_75_2d.yaml: pressure drop vs Stokes) and the open
// Womersley channel (womersley_open_channel_2d.yaml). Each also checks a figure its table only
// reports: the flow the inlet feeds arrives, and an oscillating inflow drives no mean gradient.
// And Darcy's law at the injection scale (cases/porous/darcy_injection_2d.yaml): the pressure a
// flow rate needs through the periodic cell's matrix, at the K measured in that cell.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/errors.hpp"
#include "app/scene.hpp"
#include "tests/validation/quick_case.hpp"

namespace {

// Every row passes; returns the value of the row whose metric starts with `prefix`.
double rows_pass_and_value(const hemosph::app::ValidationResult& r, std::size_t rows, const std::string& prefix) {
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.rows.size(), rows);
  double value = std::nan("");
  for (const auto& row : r.rows) {
    EXPECT_TRUE(row.pass) << row.metric << " = " << row.value << " > " << row.tolerance;
    if (row.metric.rfind(prefix, 0) == 0) value = row.value;
  }
  return value;
}

}  // namespace

TEST(OpenBoundaries, PoiseuilleOpenChannelQuickCasePasses) {
  // The mean flow rate along the channel against U H: 1 % (measured 0.998; a single frame's is
  // +-3-5 %, this is the last quarter's mean).
  const double flow = rows_pass_and_value(run_quick_case("poiseuille_open_2d"), 6, "flow rate");
  EXPECT_NEAR(flow, 1.0, 0.01);
}

TEST(OpenBoundaries, Stenosis75OpenEndsQuickCasePasses) {
  // The pressure drop at the inlet's flow rate against the Stokes estimate (the periodic stenosis
  // row's reference) within the 5 %; the flow through the stenosis is the inlet's to 1 %
  // (measured 0.998).
  const double flow = rows_pass_and_value(run_quick_case("stenosis_open_75_2d"), 4, "flow rate");
  EXPECT_NEAR(flow, 1.0, 0.01);
}

TEST(OpenBoundaries, WomersleyOpenChannelQuickCasePasses) {
  // Womersley flow (alpha = 3) through an open channel, reversing every half period: the pressure
  // gradient's amplitude and phase against Womersley's for the prescribed flow rate, and the
  // profile. (At the sound speed before the 40 L / T rule it carried a fifth of the flow, 64 deg
  // off.) A zero-mean inflow drives no mean gradient: under 2 % of the amplitude 1.95 Pa/m
  // (measured 0.08 %).
  const double mean = rows_pass_and_value(run_quick_case("womersley_open_channel_2d"), 4, "mean pressure gradient");
  EXPECT_LT(std::abs(mean), 0.02 * 1.95);
}

TEST(OpenBoundaries, WomersleyOpenChannelFromATabulatedWaveformPasses) {
  // The same sine given as a 128-row table: its 24 harmonics by quadrature, each with its own
  // profile, the monitor fitting all 24 over the last period. The sine row's tolerances (measured
  // 0.32 %, 0.69 deg, profile 1.25 %: the sine row's 0.27 %, 0.66 deg, 1.24 %), and the fitted
  // gradient against the sum of the harmonics' Womersley gradients (1.0 % of the swing).
  rows_pass_and_value(run_quick_case("womersley_open_waveform_2d"), 5, "mean pressure gradient");
}

TEST(OpenBoundaries, DarcyInjectionQuickCaseMatchesTheMatrixOfItsPeriodicCell) {
  // The K it is compared with was measured in darcy_matrix_2d's quick cell: the injection case's
  // grains are that cell's, moved 0.2 mm along x (same lattice, seed and jitter draws).
  const std::vector<std::string> quick = {"domain.max=[1.2 mm, 0.8 mm]", "porous_matrix.region.max=[1.0 mm, 0.8 mm]"};
  const hemosph::app::CaseReader injection(HEMOSPH_SOURCE_DIR "/cases/porous/darcy_injection_2d.yaml", quick);
  const hemosph::app::CaseReader cell(HEMOSPH_SOURCE_DIR "/cases/porous/darcy_matrix_2d.yaml",
                                      {"domain.max=[0.8 mm, 0.8 mm]"});
  const auto a = hemosph::app::build_scene<2>(injection), b = hemosph::app::build_scene<2>(cell);
  ASSERT_EQ(a->fixed_discs.size(), 16u);
  ASSERT_EQ(b->fixed_discs.size(), 16u);
  for (std::size_t k = 0; k < 16; ++k) {
    EXPECT_NEAR((a->fixed_discs[k].first - b->fixed_discs[k].first - Eigen::Vector2d(0.2e-3, 0.0)).norm(), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(a->fixed_discs[k].second, 80e-6);
  }
}

TEST(OpenBoundaries, DarcyInjectionQuickCasePasses) {
  // The injection pressure against mu U L / K within the 10 % (measured +3.4 %), the outlet
  // pressure within 1 % of it, the mass balance to round-off; the superficial speed through the
  // matrix is the inlet's to 1 % (measured 0.997).
  const auto r = hemosph::app::run_validation_case(
      HEMOSPH_SOURCE_DIR "/cases/porous/darcy_injection_2d.yaml", false,
      (std::filesystem::temp_directory_path() / "hemosph_test_validation" / "darcy_injection").string());
  for (const auto& row : r.rows)
    std::printf("  %-70s %.4g (tolerance %g)\n", row.metric.c_str(), row.value, row.tolerance);
  const double speed = rows_pass_and_value(r, 4, "superficial speed");
  EXPECT_NEAR(speed, 1.0, 0.01);
}

namespace {

// `case_file` with the line `from` replaced by `to`, written to a temporary file.
std::string rewritten(const std::string& case_file, const std::string& from, const std::string& to,
                      const std::string& name) {
  std::ifstream in(case_file);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() / ("hemosph_test_flow_rate_" + name + ".yaml");
  std::ofstream(path) << s;
  return path.string();
}

}  // namespace

TEST(OpenBoundaries, AFlowRateGivesTheMeanSpeedOverTheInletArea) {
  // 3D: the open tube's 2 mm/s as Q = 2 mm/s x pi (20 um)^2; 2D: the open channel's 1 mm/s as
  // 1 mm/s x 1 mm per unit depth. The mean speed the buffers prescribe is Q / area to round-off.
  const std::string tube = rewritten(HEMOSPH_SOURCE_DIR "/cases/vessels/tube_open_quick.yaml", "mean_speed: 2 mm/s",
                                     "flow_rate: 2.5132741228718345e-12 m^3/s", "tube");
  const auto a = hemosph::app::build_scene<3>(hemosph::app::CaseReader(tube));
  EXPECT_NEAR(a->solver->model().open_boundary->mean_speed, 2e-3, 1e-15);
  const std::string channel = rewritten(HEMOSPH_SOURCE_DIR "/cases/validation/poiseuille_open_2d.yaml",
                                        "mean_speed: 1 mm/s", "flow_rate_per_depth: 1e-6 m^2/s", "channel");
  const auto b = hemosph::app::build_scene<2>(hemosph::app::CaseReader(channel));
  EXPECT_NEAR(b->solver->model().open_boundary->mean_speed, 1e-3, 1e-15);
  // The other dimension's key, or a rate beside a mean speed, is refused with the key named.
  const std::string wrong = rewritten(HEMOSPH_SOURCE_DIR "/cases/validation/poiseuille_open_2d.yaml",
                                      "mean_speed: 1 mm/s", "flow_rate: 1e-9 m^3/s", "wrong");
  EXPECT_THROW(hemosph::app::build_scene<2>(hemosph::app::CaseReader(wrong)), hemosph::app::InputError);
  const std::string both =
      rewritten(HEMOSPH_SOURCE_DIR "/cases/validation/poiseuille_open_2d.yaml", "mean_speed: 1 mm/s",
                "mean_speed: 1 mm/s\n    flow_rate_per_depth: 1e-6 m^2/s", "both");
  try {
    hemosph::app::build_scene<2>(hemosph::app::CaseReader(both));
    ADD_FAILURE() << "a flow rate beside a mean speed was accepted";
  } catch (const hemosph::app::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contradicts open_boundaries.inlet.mean_speed"), std::string::npos)
        << e.what();
  }
}

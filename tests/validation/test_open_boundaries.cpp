// SPDX-License-Identifier: MIT
// The open-ended quick variants pass their rows (docs/open_boundaries.md): the open channel
// (cases/validation/poiseuille_open_2d.yaml: profile, pressure gradient, outlet pressure, mass
// balance), the open 75 % stenosis (stenosis_open_75_2d.yaml: pressure drop vs Stokes) and the open
// Womersley channel (womersley_open_channel_2d.yaml). Each also checks a figure its table only
// reports: the flow the inlet feeds arrives, and an oscillating inflow drives no mean gradient.
// And Darcy's law at the injection scale (cases/porous/darcy_injection_2d.yaml): the pressure a
// flow rate needs through the periodic cell's matrix, at the K measured in that cell.
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/errors.hpp"
#include "app/run_loop.hpp"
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

TEST(OpenBoundaries, ACompressedInflowIsTheInflowAtTheShorterPeriod) {
  // open_boundaries.inlet.time_compression K = 50 on the open tube's 0.8 s pulse is the same inflow
  // as the pulse given with period 16 ms: the period, the harmonics and the Womersley profile of
  // each harmonic (tabulated at the compressed alpha sqrt(K)) equal bit for bit, and the scene
  // records K and the physical period for the probes' physical time K t.
  const std::string compressed = rewritten(HEMOSPH_SOURCE_DIR "/cases/vessels/tube_open_quick.yaml", "period: 0.8 s",
                                           "period: 0.8 s\n    time_compression: 50", "compressed");
  const std::string shorter =
      rewritten(HEMOSPH_SOURCE_DIR "/cases/vessels/tube_open_quick.yaml", "period: 0.8 s", "period: 16 ms", "shorter");
  const auto a = hemosph::app::build_scene<3>(hemosph::app::CaseReader(compressed));
  const auto b = hemosph::app::build_scene<3>(hemosph::app::CaseReader(shorter));
  const auto& oa = *a->solver->model().open_boundary;
  const auto& ob = *b->solver->model().open_boundary;
  EXPECT_EQ(oa.period, ob.period);
  EXPECT_NEAR(oa.period, 0.016, 1e-17);
  ASSERT_EQ(oa.harmonics.size(), 1u);
  EXPECT_EQ(oa.harmonics, ob.harmonics);
  EXPECT_EQ(oa.oscillation_shapes, ob.oscillation_shapes);
  EXPECT_EQ(a->run.time_compression, 50.0);
  EXPECT_EQ(a->run.physical_period, 0.8);
  EXPECT_EQ(b->run.time_compression, 1.0);
  for (double t : {0.0, 0.003, 0.0111})
    EXPECT_EQ(oa.inlet_velocity(Eigen::Vector3d(0, 1e-5, 0), t), ob.inlet_velocity(Eigen::Vector3d(0, 1e-5, 0), t));
}

namespace {

// The 40 um open channel with a viscous fluid (12 mPa s: the resistance is large against the
// column's inertia, so its acoustic time L / c0 is short against the compliance's lag), fed with
// 2 mm/s +-50 % compressed to a 2 ms period, at the sound speed `c0` ("" for the automatic one).
// Returns the lag (rad) of the mean speed along the channel behind the inflow, the fundamentals'
// phase difference over the last period, and the sound speed run.
std::pair<double, double> compliance_lag(const std::string& c0) {
  const std::string name = c0.empty() ? "auto" : c0.substr(0, c0.find(' '));
  const auto dir = std::filesystem::temp_directory_path() / ("hemosph_test_compliance_" + name);
  std::filesystem::create_directories(dir);
  const auto file = dir / "case.yaml";
  std::ofstream(file) << "name: compliance_lag_2d\ndimension: 2\n"
                         "vessel: {shape: channel, radius: 20 um, length: 160 um}\n"
                         "particles: {spacing: 4 um, smoothing_ratio: 1.0, kernel: quintic}\n"
                         "fluid:\n  density: 1025 kg/m^3\n  dynamic_viscosity: 12 mPa*s\n"
                      << (c0.empty() ? "" : "  sound_speed: " + c0 + "\n")
                      << "open_boundaries:\n  axis: x\n  inlet:\n    profile: parabolic\n    mean_speed: 2 mm/s\n"
                         "    amplitude: 1 mm/s\n    period: 0.8 s\n    time_compression: 400\n"
                         "  outlet: {pressure: 0 Pa}\n"
                         "methods: {viscosity: morris_1997}\ntime: {end: 2.4 ms}\n"
                         "output: {interval: 1.2 ms, probe_interval: 0.01 ms}\n";
  const hemosph::app::CaseReader reader(file.string());
  auto scene = hemosph::app::build_scene<2>(reader);
  hemosph::app::RunOptions opt;
  opt.out_dir = (dir / "out").string();
  opt.progress = false;
  std::ostringstream log;
  opt.log = &log;
  const auto outcome = hemosph::app::run_scene<2>(*scene, opt);
  EXPECT_TRUE(outcome.completed) << outcome.error;
  std::ifstream in(opt.out_dir + "/vessel.csv");
  std::string line;
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  bool header = true;  // the first line that is not a comment names the columns
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ss, cell, ',');) {
      if (header)
        names.push_back(cell);
      else
        row.push_back(std::stod(cell));
    }
    if (!header) rows.push_back(row);
    header = false;
  }
  const auto col = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  const auto t = col("time_s"), u = col("mean_velocity_m_s"), u_in = col("inlet_mean_speed_m_s");
  const double T = 2e-3, omega = 2.0 * std::numbers::pi / T, from = rows.back()[t] - T - 1e-9;
  std::complex<double> f_u = 0, f_in = 0;
  for (const auto& r : rows)
    if (r[t] >= from) {
      const auto e = std::polar(1.0, -omega * r[t]);
      f_u += r[u] * e, f_in += r[u_in] * e;
    }
  return {std::arg(f_in / f_u), scene->solver->model().c0};
}

}  // namespace

TEST(OpenBoundaries, TheOpenColumnsComplianceLagsItsFlowAsResistanceTimesCompliance) {
  // The column between open ends stores mass at the compliance V / (rho0 c0^2) and lets it out
  // through the resistance 12 mu L / H^2 per unit mean speed: the mean flow along a channel with
  // the compliance spread over it lags the inflow by omega tau / 3, tau = (12 mu L / H^2) L /
  // (rho0 c0^2) (the uniform RC line). Measured: 14.59 and 7.36 deg at c0 = 3.3 and 4.7 m/s against
  // the model's 12.39 and 6.11 deg. The lag falls as 1 / c0^2 (ratio 1.98 of 2.03: within 10 %) and
  // is the model's 1.18-1.20 times (it leaves out the buffers and the profile's development):
  // within [1, 1.4]. The automatic sound speed holds the outflow's lag omega tau to 0.01 rad (the
  // mean flow's to a third of it); measured there 0.48 deg, at the floor of this measurement (the
  // flux of particles entering and leaving; a window twice as long gave -0.15 deg): under 0.01 rad.
  const double mu = 12e-3, L = 160e-6, H = 40e-6, rho0 = 1025.0, omega = 2.0 * std::numbers::pi / 2e-3;
  const auto [lag_a, c_a] = compliance_lag("3.3 m/s");
  const auto [lag_b, c_b] = compliance_lag("4.7 m/s");
  const auto [lag_auto, c_auto] = compliance_lag("");
  const auto model = [&](double c0) { return omega * (12.0 * mu * L / (H * H)) * L / (rho0 * c0 * c0) / 3.0; };
  const double deg = 180.0 / std::numbers::pi;
  std::printf(
      "  lag %.3f deg at %.3g m/s (model %.3f), %.3f deg at %.3g m/s (model %.3f), %.3f deg at the "
      "automatic %.4g m/s\n",
      lag_a * deg, c_a, model(c_a) * deg, lag_b * deg, c_b, model(c_b) * deg, lag_auto * deg, c_auto);
  EXPECT_NEAR((lag_a / lag_b) / ((c_b * c_b) / (c_a * c_a)), 1.0, 0.10);
  for (const auto& [lag, c0] : {std::pair{lag_a, c_a}, std::pair{lag_b, c_b}}) {
    EXPECT_GT(lag / model(c0), 1.0);
    EXPECT_LT(lag / model(c0), 1.4);
  }
  EXPECT_LE(3.0 * model(c_auto), 0.01 * (1.0 + 1e-9));
  EXPECT_LT(std::abs(lag_auto), 0.01);
}

TEST(OpenBoundaries, AGivenSoundSpeedSaysWhatTheCompliancesLagCosts) {
  // The compressed open stenosis at a given c0 = 2 m/s (the 1 % density rule's): the scene's notes
  // say the outflow lags n omega tau = 0.37 rad (omega = 2 pi 90 / 0.8 s, tau = (drop / U) L /
  // (rho0 c0^2) = 0.52 ms at the lubrication drop of 40 Pa at 3 mm/s) and what the automatic
  // sound speed would be (the rule's 12.16 m/s); the automatic c0 itself adds no such note.
  const std::string slow = rewritten(HEMOSPH_SOURCE_DIR "/cases/vessels/stenosis_75_open_heartbeat.yaml",
                                     "density: 1025 kg/m^3", "density: 1025 kg/m^3\n  sound_speed: 2 m/s", "given_c0");
  const auto a = hemosph::app::build_scene<3>(hemosph::app::CaseReader(slow));
  std::string said;
  for (const auto& n : a->notes)
    if (n.find("compliance lags the outflow") != std::string::npos) said = n;
  EXPECT_NE(said.find("0.37 rad"), std::string::npos) << said;
  EXPECT_NE(said.find("12.16 m/s"), std::string::npos) << said;
  const auto b = hemosph::app::build_scene<3>(
      hemosph::app::CaseReader(HEMOSPH_SOURCE_DIR "/cases/vessels/stenosis_75_open_heartbeat.yaml"));
  for (const auto& n : b->notes) EXPECT_EQ(n.find("compliance lags the outflow"), std::string::npos) << n;
}

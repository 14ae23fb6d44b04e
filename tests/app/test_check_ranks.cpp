// SPDX-License-Identifier: MIT
// `hemosph check --ranks`: the decomposition plan of a real case. Its one-rank halo along the
// periodic axis must be the periodic images the solver itself builds (both reach the support plus
// the skin past each end), and the largest of N ranks holds at least n/N particles and all of them
// at N = 1.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>

#include "app/case/reader.hpp"
#include "app/check.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;

TEST(CheckRanks, OneRankHaloIsTheSolversPeriodicImages) {
  const CaseReader r(HEMOSPH_SOURCE_DIR "/cases/validation/womersley_channel_2d.yaml");
  auto scene = build_scene<2>(r);
  std::ostringstream out;
  check_scene(r, *scene, out, {1, 2, 3});
  const auto& p = scene->solver->particles();  // initialised by the check: its images are built
  const std::size_t n = p.n_real, images = p.n_total - p.n_real;
  ASSERT_GT(images, 0u);
  const std::string text = out.str();
  // "        N      largest (+x.x %)      halo      share %  time"
  const std::regex row(R"(\n +(\d+) +(\d+) \( *[+-][0-9.]+ %\) +(\d+) +[0-9.]+ %)");
  std::map<int, std::pair<std::size_t, std::size_t>> rows;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), row); it != std::sregex_iterator(); ++it)
    rows[std::stoi((*it)[1])] = {std::stoul((*it)[2]), std::stoul((*it)[3])};
  ASSERT_EQ(rows.size(), 3u) << text;
  EXPECT_EQ(rows[1].first, n);
  EXPECT_EQ(rows[1].second, images);
  for (int N : {2, 3}) EXPECT_GE(rows[N].first * static_cast<std::size_t>(N), n) << N;
  EXPECT_NE(text.find("slabs along x (periodic)"), std::string::npos) << text;
}

// A case with red cells: every rank holds every cell (they are replicated across ranks) and steps
// its share of the membranes (cell c on rank c mod N), the contact and the markers whole; the plan
// names both parts of a step, divides the membranes' by min(N, cells) and keeps the rest: the
// estimate of N ranks is at least that of the one-rank estimate, and above the particles' share
// alone.
TEST(CheckRanks, TheCellsShareOfAStepIsEveryRanks) {
  const CaseReader r(HEMOSPH_SOURCE_DIR "/cases/vessels/stenosis_75_cells_quick.yaml");
  auto scene = build_scene<3>(r);
  std::ostringstream out;
  check_scene(r, *scene, out, {1, 3});
  const std::string text = out.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      text, m,
      std::regex(R"(membranes take ([0-9.]+) % \(rank r steps .*\), the rest of the bodies' part .* ([0-9.]+) %)")))
      << text;
  const double membranes = std::stod(m[1]) / 100.0, rest = std::stod(m[2]) / 100.0;
  EXPECT_GT(membranes, 0.0);  // 3 cells of 252 vertices: 4 % and 11 % of a step measured on this machine
  EXPECT_GT(rest, 0.0);
  EXPECT_LT(membranes + rest, 1.0);
  // "  N  largest (+x.x %)  halo  share %  time" (the time in s, min or h)
  const std::regex row(R"(\n +(\d+) +(\d+) \( *[+-][0-9.]+ %\) +\d+ +[0-9.]+ %  ([0-9.]+) (s|min|h)(?=\n))");
  std::map<int, std::pair<double, double>> rows;  // particles of the largest rank, time (s)
  for (auto it = std::sregex_iterator(text.begin(), text.end(), row); it != std::sregex_iterator(); ++it) {
    const std::string unit = (*it)[4];
    const double scale = unit == "s" ? 1.0 : unit == "min" ? 60.0 : 3600.0;
    rows[std::stoi((*it)[1])] = {std::stod((*it)[2]), std::stod((*it)[3]) * scale};
  }
  ASSERT_EQ(rows.size(), 2u) << text;
  const double particles_share = rows[3].first / rows[1].first;
  // The printed times are rounded to 3 digits (0.1 s, 0.1 min): 1 % room where both print in the
  // same unit, which the 3-rank time (above 40 % of the 1-rank one) keeps within a factor 3.
  // 3 ranks, 3 cells: one membrane each.
  const double expected = (1.0 - rest - membranes) * particles_share + rest + membranes / 3.0;
  EXPECT_NEAR(rows[3].second, expected * rows[1].second, 0.01 * rows[1].second) << text;
  EXPECT_GT(rows[3].second, 1.01 * particles_share * rows[1].second) << text;
}

// The incompressible scheme across ranks: the plan says how many halo refreshes and reductions its
// solves take a step (four refreshes and three reductions per pressure iteration, one and two per
// viscosity iteration with dynamic walls), from the iterations the calibration counted.
TEST(CheckRanks, TheSolvesTrafficIsPrintedFromTheCalibrationsIterations) {
  const CaseReader r(HEMOSPH_SOURCE_DIR "/cases/validation/stenosis_lubrication_75_2d_isph.yaml",
                     {"particles.spacing=1.25 um"});
  auto scene = build_scene<2>(r);
  std::ostringstream out;
  check_scene(r, *scene, out, {2});
  const std::string text = out.str();
  const std::regex line(
      R"(the linear solves across ranks: (\d+) pressure and (\d+) viscosity iterations a step here, so about (\d+) )"
      R"(halo refreshes and (\d+) reductions)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, line)) << text;
  const double p = std::stod(m[1]), v = std::stod(m[2]), refreshes = std::stod(m[3]), reductions = std::stod(m[4]);
  EXPECT_GT(p, 1.0);
  EXPECT_GT(v, 1.0);
  // The printed iterations are rounded: the totals within one iteration's share of each.
  EXPECT_NEAR(refreshes, 4 * p + v, 5.0) << text;
  EXPECT_NEAR(reductions, 3 * p + 2 * v, 5.0) << text;
}

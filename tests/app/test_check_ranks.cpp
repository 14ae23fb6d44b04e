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

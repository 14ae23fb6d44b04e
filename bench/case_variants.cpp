// SPDX-License-Identifier: MIT
// Wall time of one case under variants of its keys, run alternately (so that a machine's drift
// touches each variant alike): for each repeat every variant is built and run to its end; prints
// the median, min and max wall seconds per variant, its steps, and the ratio of each median to the
// first variant's. Exit status 3 when a run stopped early (its time is not a timing), 2 on bad input.
//   bench_case_variants CASE.yaml [--repeats R] [--threads T] --variant "NAME: key=value; key=value" ...
// e.g. the incompressible scheme's pressure tolerance on the 75 % stenosis (docs/isph.md):
//   bench_case_variants cases/validation/stenosis_lubrication_75_2d_isph.yaml --repeats 3
//     --variant "1e-6: particles.spacing=1.25um; time.end=1ms; methods.pressure_tolerance=1e-6"
//     --variant "1e-4: particles.spacing=1.25um; time.end=1ms; methods.pressure_tolerance=1e-4"
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"

namespace {

struct Variant {
  std::string name;
  std::vector<std::string> sets;
  std::vector<double> seconds;
  std::uint64_t steps = 0;
};

Variant parse_variant(const std::string& text) {
  Variant v;
  const auto colon = text.find(':');
  v.name = colon == std::string::npos ? text : text.substr(0, colon);
  std::stringstream rest(colon == std::string::npos ? std::string() : text.substr(colon + 1));
  for (std::string s; std::getline(rest, s, ';');) {
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    if (!s.empty()) v.sets.push_back(s);
  }
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hemosph::app;
  std::string file;
  int repeats = 3, threads = 0;
  std::vector<Variant> variants;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc)
      repeats = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (a == "--variant" && i + 1 < argc)
      variants.push_back(parse_variant(argv[++i]));
    else
      file = a;
  }
  if (file.empty() || variants.empty() || repeats < 1) {
    fmt::print(stderr,
               "usage: bench_case_variants CASE.yaml [--repeats R] [--threads T] --variant \"NAME: k=v; k=v\" ...\n");
    return 2;
  }
  if (threads > 0) omp_set_num_threads(threads);
  const auto out = std::filesystem::temp_directory_path() / "hemosph_bench_case_variants";
  bool all_completed = true;
  for (int r = 0; r < repeats; ++r)
    for (auto& v : variants) {
      try {
        const CaseReader reader(file, v.sets);
        const auto t0 = std::chrono::steady_clock::now();
        const auto outcome = with_dimension(reader.dimension(), [&]<int D>() {
          auto scene = build_scene<D>(reader);
          RunOptions opt;
          opt.out_dir = (out / v.name).string();
          opt.progress = false;
          std::ostringstream log;
          opt.log = &log;
          return run_scene<D>(*scene, opt);
        });
        v.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        v.steps = outcome.steps;
        if (!outcome.completed) {
          fmt::print("  {} (repeat {}): stopped: {}\n", v.name, r + 1, outcome.error);
          all_completed = false;
        }
      } catch (const std::exception& e) {
        fmt::print(stderr, "{}: {}\n", v.name, e.what());
        return 2;
      }
    }
  fmt::print("{} on {} threads, {} alternating repeats (wall seconds, build and run):\n", file, omp_get_max_threads(),
             repeats);
  fmt::print("{:<16} {:>8} {:>10} {:>10} {:>10} {:>12}\n", "variant", "steps", "median", "min", "max", "vs first");
  const double first = median(variants.front().seconds);
  for (const auto& v : variants)
    fmt::print("{:<16} {:>8} {:>10.3f} {:>10.3f} {:>10.3f} {:>12.3f}\n", v.name, v.steps, median(v.seconds),
               *std::min_element(v.seconds.begin(), v.seconds.end()),
               *std::max_element(v.seconds.begin(), v.seconds.end()), median(v.seconds) / first);
  return all_completed ? 0 : 3;  // a variant that stopped early is not a timing
}

// SPDX-License-Identifier: MIT
// Throughput of the fluid step on a standard 3D scene. For each particle count and thread count:
// warm-up steps, then repeats of timed steps; prints particle-steps/s (median of the repeats, with
// min and max), pair interactions/s and the time split by stage.
//   bench_throughput [N ...] [--scene channel|dam_break] [--steps S] [--repeats R] [--threads T ...]
//                    [--busy K] [--skin F] [--pair-loop L] [--csv FILE]   (appends one row per count and
//                    thread count;
//                    tools/performance_chart.py)
// --busy K: K other processes spin on the machine's cores while the steps are timed (a shared
//   machine, or the MPI tests' oversubscription); the row's scene column gets "+busyK".
// --settle T: advance the scene to T seconds of physical time before timing (the dam break's
//   column collapsing, the channel's flow developing): how often the neighbour lists are rebuilt
//   depends on how fast the particles move. Rows get "@T s" in the scene column.
// --skin F: methods.neighbour_skin (the lists' skin as a fraction of the support; the case default
//   otherwise); the row's scene column gets "+skinF". The table's "eval/list" column says how many
//   evaluations each neighbour list served.
// --pair-loop L: methods.pair_loop (auto, scalar, avx2, avx512: fluid/vector_pair_loop.hpp); the
//   row's scene column gets "+L".
// --pairs P: methods.pairs (auto, once, both: each pair evaluated once, or gathered by both
//   particles; fluid/pairs_once_loop.hpp); the row's scene column gets "+pairs_P".
// channel: periodic along x and z between walls of dynamic boundary particles, Wendland C2 with
//   h = 1.3 dp (about 72 neighbours within 2h), symplectic, Morris viscosity, Fourtakas diffusion.
// dam_break: the reference setting other codes publish figures for (the DualSPHysics 3D dam-break
//   defaults): a water column of 0.3 m in a 0.8 x 0.3 x 0.5 m tank, gravity, Wendland C2 with
//   h = sqrt(3) dp (coefh = 1, about 170 neighbours within 2h), symplectic, dynamic boundary
//   particles, Fourtakas diffusion delta = 0.1, artificial viscosity alpha = 0.1.
#include <fmt/format.h>
#include <omp.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/scene.hpp"

using namespace hemosph;

namespace {

// The methods line's extra keys, from --skin, --pair-loop and --pairs.
std::string extra_keys(const std::string& skin, const std::string& loop, const std::string& pairs) {
  return (skin.empty() ? "" : ", neighbour_skin: " + skin) + (loop.empty() ? "" : ", pair_loop: " + loop) +
         (pairs.empty() ? "" : ", pairs: " + pairs);
}

std::unique_ptr<app::Scene<3>> channel(double target_particles, const std::string& keys) {
  // Cube-ish channel of n x n x n spacings, n chosen for the target count.
  const int n = std::max(8, static_cast<int>(std::lround(std::cbrt(target_particles))));
  const double dp = 1e-5, L = n * dp;
  const std::string yaml = fmt::format(R"(
name: bench_channel_3d
dimension: 3
domain: {{min: [0, 0, 0], max: [{L} m, {L} m, {L} m], periodic: [x, z]}}
particles: {{spacing: {dp} m, smoothing_ratio: 1.3, kernel: wendland_c2}}
fluid: {{kinematic_viscosity: 1.0e-6 m^2/s, sound_speed: 1 m/s}}
body_force: {{mean: [10 m/s^2, 0, 0]}}
walls: [{{side: y_min}}, {{side: y_max}}]
methods: {{viscosity: morris_1997, density_diffusion: fourtakas_2019{keys}}}
time: {{end: 1 s}}
)",
                                       fmt::arg("L", L), fmt::arg("dp", dp), fmt::arg("keys", keys));
  return app::build_scene<3>(app::CaseReader::from_string(yaml, "bench"));
}

// K processes that spin until the returned guard ends them (they also end with this process).
class BusyProcesses {
 public:
  explicit BusyProcesses(int k) {
    for (int i = 0; i < k; ++i) {
      const pid_t pid = fork();
      if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        volatile unsigned long spin = 0;
        for (;;) spin = spin + 1;
      }
      if (pid > 0) pids_.push_back(pid);
    }
  }
  ~BusyProcesses() {
    for (pid_t pid : pids_) kill(pid, SIGKILL);
    for (pid_t pid : pids_) waitpid(pid, nullptr, 0);
  }
  BusyProcesses(const BusyProcesses&) = delete;
  BusyProcesses& operator=(const BusyProcesses&) = delete;

 private:
  std::vector<pid_t> pids_;
};

// Peak resident memory of this process so far, bytes.
double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);
}

std::unique_ptr<app::Scene<3>> dam_break(double target_particles, const std::string& keys) {
  // The spacing divides the tank's 0.1 m lengths: dp = 0.1 m / k, k picked for the target count
  // (column 0.027 m^3 / dp^3 plus the five walls, 1.34 m^2 of four layers, 5.36 m^2 / dp^2).
  auto count = [](int k) {
    const double dp = 0.1 / k;
    return 0.027 / (dp * dp * dp) + 5.36 / (dp * dp);
  };
  int k = 1;
  while (std::abs(count(k + 1) - target_particles) < std::abs(count(k) - target_particles)) ++k;
  const double dp = 0.1 / k;
  const std::string yaml = fmt::format(R"(
name: bench_dam_break_3d
dimension: 3
domain: {{min: [0, 0, 0], max: [0.8 m, 0.3 m, 0.5 m]}}
particles: {{spacing: {dp} m, smoothing_ratio: 1.7320508, kernel: wendland_c2}}
fluid: {{density: 1000 kg/m^3, region: {{min: [0, 0, 0], max: [0.3 m, 0.3 m, 0.3 m]}}}}
gravity: [0, 0, -9.81 m/s^2]
walls: [{{side: z_min}}, {{side: x_min}}, {{side: x_max}}, {{side: y_min}}, {{side: y_max}}]
methods: {{viscosity: artificial, artificial_alpha: 0.1, density_diffusion: fourtakas_2019, delta: 0.1{keys}}}
time: {{end: 1 s}}
)",
                                       fmt::arg("dp", dp), fmt::arg("keys", keys));
  return app::build_scene<3>(app::CaseReader::from_string(yaml, "bench"));
}

struct Options {
  std::vector<double> counts;
  std::vector<int> threads;
  int steps = 20, repeats = 3, busy = 0;
  double settle = 0.0;
  std::string scene = "channel", csv_path, skin, pair_loop, pairs, error;
  bool help = false, fields = false;
};

constexpr const char* kUsage =
    "usage: bench_throughput [N ...] [--scene channel|dam_break] [--steps S] [--repeats R] [--threads T ...]\n"
    "                        [--busy K] [--skin F] [--pair-loop L] [--settle T] [--fields] [--csv FILE]\n"
    "  N: target particle counts (default 25000 100000); --threads: thread counts (default 1 and all cores);\n"
    "  --busy K: K other processes spin while the steps are timed (a shared machine);\n"
    "  --skin F: methods.neighbour_skin, the neighbour lists' skin as a fraction of the kernel support;\n"
    "  --pair-loop L: methods.pair_loop (auto, scalar, avx2, avx512);\n"
    "  --pairs P: methods.pairs (auto, once, both);\n"
    "  --settle T: run T seconds of physical time before the timed steps;\n"
    "  --fields: after each row, the bytes per particle the solver holds, field by field.\n";

Options parse_options(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--steps" && k + 1 < argc)
      o.steps = std::atoi(argv[++k]);
    else if (a == "--repeats" && k + 1 < argc)
      o.repeats = std::atoi(argv[++k]);
    else if (a == "--scene" && k + 1 < argc)
      o.scene = argv[++k];
    else if (a == "--busy" && k + 1 < argc)
      o.busy = std::atoi(argv[++k]);
    else if (a == "--settle" && k + 1 < argc)
      o.settle = std::atof(argv[++k]);
    else if (a == "--skin" && k + 1 < argc)
      o.skin = argv[++k];
    else if (a == "--pair-loop" && k + 1 < argc)
      o.pair_loop = argv[++k];
    else if (a == "--pairs" && k + 1 < argc)
      o.pairs = argv[++k];
    else if (a == "--fields")
      o.fields = true;
    else if (a == "--csv" && k + 1 < argc)
      o.csv_path = argv[++k];
    else if (a == "--threads") {
      while (k + 1 < argc && argv[k + 1][0] != '-') o.threads.push_back(std::atoi(argv[++k]));
    } else if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (!a.empty() && (std::isdigit(static_cast<unsigned char>(a[0])) || a[0] == '.')) {
      o.counts.push_back(std::atof(a.c_str()));
    } else {
      o.error = "unknown argument '" + a + "'";
    }
  }
  if (o.counts.empty()) o.counts = {25000, 100000};
  if (o.threads.empty()) o.threads = {1, omp_get_num_procs()};
  return o;
}

// One row of the table: particle-steps/s of the repeats (sorted), pairs/s, neighbours per particle
// and the stage shares.
struct Row {
  std::size_t particles = 0;
  std::vector<double> rates;
  double pairs_per_s = 0.0, neighbours = 0.0, neighbour_share = 0.0, rates_share = 0.0, integrate_share = 0.0;
  double evaluations_per_list = 0.0, list_bytes = 0.0, held_bytes = 0.0, field_bytes = 0.0;
  double median() const { return rates[rates.size() / 2]; }
};

Row measure(app::Scene<3>& scene, int steps, int repeats, int busy, double settle) {
  auto& solver = *scene.solver;
  solver.initialize();
  while (solver.time() < settle) solver.advance(settle - solver.time());
  for (int s = 0; s < 3; ++s) solver.advance(1e9);  // warm-up
  const BusyProcesses others(busy);
  Row row;
  row.particles = solver.particles().n_real;
  const auto st0 = solver.stage_seconds();
  const auto pairs0 = solver.pair_interactions();
  const auto rebuilds0 = solver.neighbour_rebuilds(), reuses0 = solver.neighbour_reuses();
  double total_wall = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) solver.advance(1e9);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total_wall += wall;
    row.rates.push_back(static_cast<double>(row.particles) * steps / wall);
  }
  std::sort(row.rates.begin(), row.rates.end());
  const auto& st = solver.stage_seconds();
  const double nb = st.neighbours - st0.neighbours, ra = st.rates - st0.rates, in = st.integrate - st0.integrate;
  const double sum = nb + ra + in;
  const double pairs = static_cast<double>(solver.pair_interactions() - pairs0);
  row.pairs_per_s = pairs / total_wall;
  row.neighbours = pairs / (2.0 * steps * repeats * static_cast<double>(row.particles));
  row.neighbour_share = nb / sum, row.rates_share = ra / sum, row.integrate_share = in / sum;
  const auto rebuilds = solver.neighbour_rebuilds() - rebuilds0, reuses = solver.neighbour_reuses() - reuses0;
  const auto use = solver.memory();
  const auto per_particle = [&](std::size_t b) { return static_cast<double>(b) / static_cast<double>(row.particles); };
  row.list_bytes = per_particle(use.lists);
  row.held_bytes = per_particle(use.without_lists());
  row.field_bytes = per_particle(use.fields);
  row.evaluations_per_list =
      static_cast<double>(rebuilds + reuses) / static_cast<double>(std::max<std::uint64_t>(1, rebuilds));
  return row;
}

// What the solver holds between steps, per particle of the run: each field that holds memory, then
// the other per-particle structures.
void print_fields(const fluid::Solver<3>& solver) {
  const auto& p = solver.particles();
  const double n = static_cast<double>(p.n_real);
  for (const auto* f : p.registry.fields())
    if (f->bytes() > 0) fmt::print("    {:<24} {:6.1f} B/p\n", f->name(), static_cast<double>(f->bytes()) / n);
  const auto use = solver.memory();
  fmt::print("    {:<24} {:6.1f} B/p\n    {:<24} {:6.1f} B/p\n    {:<24} {:6.1f} B/p\n    {:<24} {:6.1f} B/p\n",
             "(periodic images)", use.images / n, "(cell list)", use.cells / n, "(pair-loop workspace)",
             use.workspace / n, "(neighbour lists)", use.lists / n);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  if (o.help || !o.error.empty()) {
    if (!o.error.empty()) fmt::print(stderr, "{}\n", o.error);
    fmt::print(o.help ? stdout : stderr, "{}", kUsage);
    return o.help ? 0 : 2;
  }
  if (o.scene != "channel" && o.scene != "dam_break") {
    fmt::print(stderr, "unknown --scene {} (allowed: channel, dam_break)\n", o.scene);
    return 2;
  }
  std::string scene_name = o.busy > 0 ? fmt::format("{}+busy{}", o.scene, o.busy) : o.scene;
  if (!o.skin.empty()) scene_name += "+skin" + o.skin;
  if (!o.pair_loop.empty()) scene_name += "+" + o.pair_loop;
  if (!o.pairs.empty()) scene_name += "+pairs_" + o.pairs;
  if (o.settle > 0.0) scene_name += fmt::format("@{:g}s", o.settle);
  fmt::print("scene: {}\n", scene_name);
  std::FILE* csv = nullptr;
  if (!o.csv_path.empty()) {
    const bool fresh = !std::filesystem::exists(o.csv_path);
    csv = std::fopen(o.csv_path.c_str(), "a");
    if (!csv) {
      fmt::print(stderr, "cannot open {} for writing\n", o.csv_path);
      return 2;
    }
    if (fresh)
      fmt::print(csv,
                 "scene,particles,threads,steps_per_s_median,steps_per_s_min,steps_per_s_max,pairs_per_s,neighbours,"
                 "neighbour_share,rates_share,integrate_share,bytes_per_particle,list_bytes_per_particle,"
                 "evaluations_per_list,held_bytes_per_particle,field_bytes_per_particle\n");
  }

  // Memory per particle: the growth of the peak resident memory over the process before any scene,
  // divided by the particles of the run (so periodic images, cell lists and buffers count against
  // them). Counts rise from row to row, so each row's peak is its own.
  const double rss0 = peak_rss_bytes();
  fmt::print("{:>9} {:>7} {:>14} {:>14} {:>14} {:>12} {:>10} {:>9} {:>9} {:>9} {:>8} {:>9} {:>9} {:>8} {:>9}\n",
             "particles", "threads", "p-steps/s med", "min", "max", "pairs/s", "neighbours", "nbr %", "rates %",
             "integ %", "B/part", "list B/p", "eval/list", "held B/p", "fields B/p");
  for (double target : o.counts) {
    for (int t : o.threads) {
      omp_set_num_threads(t);
      const std::string keys = extra_keys(o.skin, o.pair_loop, o.pairs);
      auto scene = o.scene == "dam_break" ? dam_break(target, keys) : channel(target, keys);
      const Row row = measure(*scene, o.steps, o.repeats, o.busy, o.settle);
      if (o.fields) print_fields(*scene->solver);
      const double bytes = (peak_rss_bytes() - rss0) / static_cast<double>(row.particles);
      fmt::print(
          "{:>9} {:>7} {:>14.4g} {:>14.4g} {:>14.4g} {:>12.4g} {:>10.1f} {:>9.1f} {:>9.1f} {:>9.1f} {:>8.0f} "
          "{:>9.0f} {:>9.1f} {:>8.0f} {:>9.0f}\n",
          row.particles, t, row.median(), row.rates.front(), row.rates.back(), row.pairs_per_s, row.neighbours,
          100 * row.neighbour_share, 100 * row.rates_share, 100 * row.integrate_share, bytes, row.list_bytes,
          row.evaluations_per_list, row.held_bytes, row.field_bytes);
      if (csv) {
        fmt::print(
            csv,
            "{},{},{},{:.5g},{:.5g},{:.5g},{:.5g},{:.2f},{:.4f},{:.4f},{:.4f},{:.0f},{:.0f},{:.2f},{:.0f},{:.0f}\n",
            scene_name, row.particles, t, row.median(), row.rates.front(), row.rates.back(), row.pairs_per_s,
            row.neighbours, row.neighbour_share, row.rates_share, row.integrate_share, bytes, row.list_bytes,
            row.evaluations_per_list, row.held_bytes, row.field_bytes);
        std::fflush(csv);
      }
    }
  }
  if (csv) std::fclose(csv);
}

// SPDX-License-Identifier: MIT
// Snapshots across ranks (app/output/snapshot_writer.hpp; issue 22): every rank writes its own
// particles into one snapshots.h5 through MPI-IO, the values first moved to the rank whose block
// of rows holds them. The file must be the one process's file: every dataset equal bit for bit
// (values are copied, never computed), whatever rows each rank holds (here scattered ones, in a
// shuffled id order, and on 3 ranks one rank with none), and a continued file keeps its frames.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "app/output/snapshot_writer.hpp"
#include "fluid/particles.hpp"

using namespace hemosph;

namespace {

// The particles of a set of n with ids a shuffled 0..n-1 and values that name the particle (the
// pressure raised by `later`), those of them that `mine` keeps.
template <class Keep>
void fill(fluid::ParticleSet<2>& p, std::size_t n, double later, Keep mine) {
  std::vector<std::uint32_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0u);
  std::shuffle(ids.begin(), ids.end(), std::mt19937(7));
  for (std::size_t i = 0; i < n; ++i) {
    if (!mine(i)) continue;
    const double u = static_cast<double>(ids[i]);
    const std::size_t k = p.add(i % 5 == 0 ? fluid::Kind::boundary : fluid::Kind::fluid, fluid::Vec<2>(u, -u), 1.0 + u,
                                1000.0 + 0.25 * u, 1e-3, i % 5 == 0 ? 0 : -1);
    p.velocity[k] = fluid::Vec<2>(std::sqrt(u), 1.0 / (1.0 + u));
    p.pressure[k] = 3.0 * u - 7.0 + later;
    p.id[k] = ids[i];
  }
}

// Every dataset of every frame, as bytes, by path.
std::vector<std::pair<std::string, std::vector<char>>> contents(const std::string& file) {
  std::vector<std::pair<std::string, std::vector<char>>> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  for (int frame = 0;; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%06d", frame);
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) break;
    for (const char* set : {"position", "velocity", "density", "pressure", "mass", "id", "kind", "body"}) {
      const std::string path = std::string(name) + "/" + set;
      if (H5Lexists(f, path.c_str(), H5P_DEFAULT) <= 0) continue;
      const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
      const hid_t type = H5Dget_type(d);
      std::vector<char> bytes(H5Dget_storage_size(d));
      H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
      out.emplace_back(path, std::move(bytes));
      H5Tclose(type);
      H5Dclose(d);
    }
  }
  H5Fclose(f);
  return out;
}

}  // namespace

TEST(CollectiveSnapshots, EveryRankWritingItsScatteredRowsGivesTheOneProcessFile) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "hemosph_collective_snapshots";
  const std::string together = (dir / "together").string(), alone = (dir / "alone").string();
  if (rank == 0) {
    fs::remove_all(dir);
    fs::create_directories(together);
    fs::create_directories(alone);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // This rank's share: every holders-th particle from its rank on (scattered rows); none on the
  // last of 3 or more ranks.
  const int holders = size >= 3 ? size - 1 : size;
  const auto ours = [&](std::size_t i) { return rank < holders && static_cast<int>(i % holders) == rank; };
  const std::size_t n = 1003;
  fluid::ParticleSet<2> mine;
  fill(mine, n, 0.0, ours);
  {
    app::SnapshotWriter w(together, std::nullopt, MPI_COMM_WORLD);
    w.write(mine, 0.5, 10);
    EXPECT_EQ(w.frames(), 1u);
  }
  {  // continued after the first frame: the frame is kept, a second one follows
    app::SnapshotWriter w(together, 0.5, MPI_COMM_WORLD);
    EXPECT_EQ(w.frames(), 1u);
    for (std::size_t i = 0; i < mine.n_real; ++i) mine.pressure[i] += 1.0;  // as fill(.., 1.0, ..) makes it
    w.write(mine, 1.0, 20);
    EXPECT_EQ(w.frames(), 2u);
  }
  if (rank == 0) {
    const auto every = [](std::size_t) { return true; };
    fluid::ParticleSet<2> all, second;
    fill(all, n, 0.0, every);
    fill(second, n, 1.0, every);
    app::SnapshotWriter w(alone);
    w.write(all, 0.5, 10);
    w.write(second, 1.0, 20);
    const auto a = contents(alone + "/snapshots.h5"), b = contents(together + "/snapshots.h5");
    ASSERT_GE(a.size(), 2u * 6u);  // 2 frames of at least position, velocity, density, pressure, id, kind
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].first, b[k].first);
      EXPECT_TRUE(a[k].second == b[k].second) << a[k].first << " differs on " << size << " ranks";
    }
    fs::remove_all(dir);
  }
}

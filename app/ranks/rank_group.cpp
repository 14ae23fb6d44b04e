// SPDX-License-Identifier: MIT
#include "app/ranks/rank_group.hpp"

#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "app/errors.hpp"
#include "fluid/simulation_error.hpp"

namespace hemosph::app {

bool launched_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

MpiSession::MpiSession() {
  if (!launched_by_mpi_launcher()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // OpenMP threads call no MPI
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

namespace {

bool g_shared_error = false;  // set by on_every_rank just before it throws

enum Kind : int { kSimulation, kInput, kOutput, kCheckpoint, kOther };

std::string share(const std::string& text, int root) {
  int n = static_cast<int>(text.size());
  MPI_Bcast(&n, 1, MPI_INT, root, MPI_COMM_WORLD);
  std::string out = text;
  out.resize(static_cast<std::size_t>(n));
  MPI_Bcast(out.data(), n, MPI_CHAR, root, MPI_COMM_WORLD);
  return out;
}

}  // namespace

void on_every_rank(const std::function<void()>& f) {
  int kind = kOther;
  std::string what;
  double time = 0.0;
  long long step = 0, id = -1;
  bool failed = false;
  try {
    f();
  } catch (const fluid::SimulationError& e) {
    failed = true, kind = kSimulation, what = e.what(), time = e.time, step = static_cast<long long>(e.step),
    id = e.particle_id;
  } catch (const InputError& e) {
    failed = true, kind = kInput, what = e.what();
  } catch (const OutputError& e) {
    failed = true, kind = kOutput, what = e.what();
  } catch (const CheckpointError& e) {
    failed = true, kind = kCheckpoint, what = e.what();
  } catch (const std::exception& e) {
    failed = true, kind = kOther, what = e.what();
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int first = failed ? rank : size;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size) return;
  MPI_Bcast(&kind, 1, MPI_INT, first, MPI_COMM_WORLD);
  MPI_Bcast(&time, 1, MPI_DOUBLE, first, MPI_COMM_WORLD);
  MPI_Bcast(&step, 1, MPI_LONG_LONG, first, MPI_COMM_WORLD);
  MPI_Bcast(&id, 1, MPI_LONG_LONG, first, MPI_COMM_WORLD);
  what = share(what, first);
  if (size > 1 && kind == kSimulation && what.find("(on rank ") == std::string::npos)
    what += " (on rank " + std::to_string(first) + ")";
  g_shared_error = true;
  switch (kind) {
    case kSimulation: throw fluid::SimulationError(what, time, static_cast<std::uint64_t>(step), id);
    case kInput: throw InputError(what);
    case kOutput: throw OutputError(what);
    case kCheckpoint: throw CheckpointError(what);
    default: throw std::runtime_error(what);
  }
}

bool error_shared_by_every_rank() { return g_shared_error; }

void abort_every_rank(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::abort();  // MPI_Abort does not return
}

}  // namespace hemosph::app

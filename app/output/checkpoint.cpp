// SPDX-License-Identifier: MIT
#include "app/output/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "app/case/reader.hpp"
#include "app/errors.hpp"
#include "app/output/hdf5_handles.hpp"
#include "app/output/provenance.hpp"
#include "app/output/rows_across_ranks.hpp"

namespace hemosph::app {
namespace {

// 3: the case's keys, overrides and provenance; 2: observers' states in /observers (1: the vessel
// probe's in the root)
constexpr int kVersion = 3;

void fsync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    throw OutputError("cannot fsync " + path);
  }
  ::close(fd);
}

template <class T>
void attr(hid_t obj, const char* name, hid_t type, const T& value) {
  h5::write_attribute(obj, name, type, &value);
}

template <class T>
T read_attr(hid_t obj, const char* name, hid_t type, const std::string& file) {
  T value{};
  if (!h5::read_attribute(obj, name, type, &value))
    throw CheckpointError(fmt::format("{}: not a complete hemosph checkpoint (attribute '{}' missing)", file, name));
  return value;
}

// Every dataset of /observers: an observer's state, by its name.
void read_observer_states(hid_t root, const std::string& file, std::map<std::string, std::vector<double>>& out) {
  h5::Handle group{H5Gopen2(root, "observers", H5P_DEFAULT), H5Gclose};
  if (group.id < 0) throw CheckpointError(file + ": not a complete hemosph checkpoint (/observers missing)");
  H5G_info_t info;
  if (H5Gget_info(group.id, &info) < 0) throw CheckpointError(file + ": cannot read /observers");
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    if (H5Lget_name_by_idx(group.id, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) < 0)
      throw CheckpointError(file + ": cannot read /observers");
    h5::Handle set{H5Dopen2(group.id, name, H5P_DEFAULT), H5Dclose};
    h5::Handle space{set.id >= 0 ? H5Dget_space(set.id) : -1, H5Sclose};
    const hssize_t n = space.id >= 0 ? H5Sget_simple_extent_npoints(space.id) : -1;
    std::vector<double> state(n > 0 ? static_cast<std::size_t>(n) : 0);
    if (n < 0 || (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, state.data()) < 0))
      throw CheckpointError(fmt::format("{}: cannot read the state of observer '{}' (truncated?)", file, name));
    out[name] = std::move(state);
  }
}

}  // namespace

namespace {

// Open boundaries: what crossed the planes, the next particle's id and the non-reflecting outlet's
// state.
void write_ledger(hid_t root, const fluid::OpenBoundaryLedger& L) {
  const unsigned long long counts[5] = {L.entered, L.left, L.created, L.removed, L.transfers};
  const double masses[4] = {L.mass_in, L.mass_out, L.outlet_level, L.outlet_speed};
  h5::write_dataset(root, "open_boundary_counts", H5T_NATIVE_ULLONG, counts, 5, 1);
  h5::write_dataset(root, "open_boundary_masses", H5T_NATIVE_DOUBLE, masses, 4, 1);
  attr(root, "open_boundary_next_id", H5T_NATIVE_UINT, L.next_id);
}

fluid::OpenBoundaryLedger read_ledger(hid_t root, const std::string& file) {
  fluid::OpenBoundaryLedger L;
  unsigned long long counts[5] = {0, 0, 0, 0, 0};
  double masses[4] = {0.0, 0.0, 0.0, 0.0};  // the masses in and out, the outlet level and speed
  for (auto [name, type, data] : {std::tuple{"open_boundary_counts", H5T_NATIVE_ULLONG, static_cast<void*>(counts)},
                                  std::tuple{"open_boundary_masses", H5T_NATIVE_DOUBLE, static_cast<void*>(masses)}}) {
    h5::Handle set{H5Dopen2(root, name, H5P_DEFAULT), H5Dclose};
    if (set.id < 0 || H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      throw CheckpointError(fmt::format("{}: not a complete hemosph checkpoint ({} missing)", file, name));
  }
  L.entered = counts[0], L.left = counts[1], L.created = counts[2], L.removed = counts[3], L.transfers = counts[4];
  L.mass_in = masses[0], L.mass_out = masses[1], L.outlet_level = masses[2], L.outlet_speed = masses[3];
  L.next_id = read_attr<unsigned>(root, "open_boundary_next_id", H5T_NATIVE_UINT, file);
  return L;
}

}  // namespace

namespace {

// Every checkpoint field of the particles under /fields: on one process in the solver's order (a
// restart continues bit for bit), across ranks every rank's rows in id order, written together.
template <int D>
void write_fields(hid_t root, const std::string& file, const fluid::ParticleSet<D>& p, MPI_Comm ranks) {
  h5::Handle fields{H5Gcreate2(root, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  h5::check(fields.id, "create group /fields in " + file);
  const h5::RowPlan plan = ranks == MPI_COMM_NULL ? h5::RowPlan{} : h5::plan_rows(p, ranks);
  for (const fluid::FieldBase* f : p.registry.fields()) {
    if (!f->has(fluid::kCheckpoint) || !f->active()) continue;
    const hid_t type = h5::native_type(f->element_type());
    if (ranks == MPI_COMM_NULL) {
      h5::write_dataset(fields.id, f->name(), type, f->raw(), p.n_real, f->components());
      continue;
    }
    h5::write_field_rows(fields.id, plan, *f);
  }
}

// Everything but the fields: the clock, the schedule, the observers, the grid, the case, the bodies.
template <int D>
void write_state(hid_t root, const std::string& tmp, const Scene<D>& s, const LoopState& loop, unsigned long long n,
                 unsigned long long ps, unsigned long long pairs) {
  const auto& solver = *s.solver;
  attr(root, "hemosph_checkpoint_version", H5T_NATIVE_INT, kVersion);
  attr(root, "dimension", H5T_NATIVE_INT, D);
  const unsigned long long step = solver.step_count(), its = solver.total_iterations();
  attr(root, "particles", H5T_NATIVE_ULLONG, n);
  attr(root, "time", H5T_NATIVE_DOUBLE, solver.time());
  attr(root, "step", H5T_NATIVE_ULLONG, step);
  attr(root, "particle_steps", H5T_NATIVE_ULLONG, ps);
  attr(root, "pair_interactions", H5T_NATIVE_ULLONG, pairs);
  attr(root, "krylov_iterations", H5T_NATIVE_ULLONG, its);
  const unsigned long long pressure_its = solver.total_pressure_iterations();
  attr(root, "pressure_iterations", H5T_NATIVE_ULLONG, pressure_its);
  attr(root, "forcing_scale", H5T_NATIVE_DOUBLE, solver.model().body_force.scale);
  if (solver.model().open_boundary) write_ledger(root, solver.open_boundary_ledger());
  const long long k_out = loop.k_out, k_probe = loop.k_probe;
  const unsigned long long next_extra = loop.next_extra;
  attr(root, "k_out", H5T_NATIVE_LLONG, k_out);
  attr(root, "k_probe", H5T_NATIVE_LLONG, k_probe);
  attr(root, "next_extra", H5T_NATIVE_ULLONG, next_extra);
  attr(root, "last_dt", H5T_NATIVE_DOUBLE, loop.last_dt);
  attr(root, "last_probe", H5T_NATIVE_DOUBLE, loop.last_probe);
  attr(root, "last_frame", H5T_NATIVE_DOUBLE, loop.last_frame);
  h5::Handle observers{H5Gcreate2(root, "observers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  h5::check(observers.id, "create group /observers in " + tmp);
  for (const auto& [name, state] : loop.observers)
    h5::write_dataset(observers.id, name, H5T_NATIVE_DOUBLE, state.data(), state.size(), 1);
  h5::write_dataset(root, "grid_lo", H5T_NATIVE_DOUBLE, solver.grid().lo.data(), D, 1);
  h5::write_dataset(root, "grid_hi", H5T_NATIVE_DOUBLE, solver.grid().hi.data(), D, 1);
  h5::write_text(root, "case_name", s.run.name);
  h5::write_text(root, "case_keys", keys_text(s.record));
  std::string sets;
  for (const auto& set : s.record.sets) sets += set + "\n";
  h5::write_text(root, "case_sets", sets);
  h5::write_text(root, "provenance", provenance_text(s.record));
  attr(root, "output_interval", H5T_NATIVE_DOUBLE, s.run.output_interval);
  attr(root, "probe_interval", H5T_NATIVE_DOUBLE, s.run.probe_interval);
  // Bodies with a state of their own (rigid bodies: position, orientation, velocities).
  for (std::size_t b = 0; b < s.coupling.bodies().size(); ++b) {
    const auto state = s.coupling.bodies()[b]->state();
    if (!state.empty())
      h5::write_dataset(root, fmt::format("body_state_{}", b), H5T_NATIVE_DOUBLE, state.data(), state.size(), 1);
  }
}

}  // namespace

template <int D>
void write_checkpoint(const std::string& dir, const Scene<D>& s, const LoopState& loop, MPI_Comm ranks) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(dir) / "checkpoint.h5").string();
  const std::string tmp = path + ".tmp", prev = (fs::path(dir) / "checkpoint.prev.h5").string();
  const auto& solver = *s.solver;
  const auto& p = solver.particles();
  int rank = 0;
  unsigned long long counts[3] = {p.n_real, solver.particle_updates(), solver.pair_interactions()};
  if (ranks != MPI_COMM_NULL) {
    MPI_Comm_rank(ranks, &rank);
    MPI_Allreduce(MPI_IN_PLACE, counts, 3, MPI_UNSIGNED_LONG_LONG, MPI_SUM, ranks);  // every rank's
  }
  std::error_code ec;
  try {
    {  // the fields: every rank its rows, together (MPI-IO); then rank 0 alone adds the rest
      h5::Handle access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
      if (ranks != MPI_COMM_NULL) H5Pset_fapl_mpio(access.id, ranks, MPI_INFO_NULL);
      h5::Handle file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id), H5Fclose};
      h5::check(file.id, "create " + tmp);
      write_fields(file.id, tmp, p, ranks);
      if (ranks == MPI_COMM_NULL) write_state(file.id, tmp, s, loop, counts[0], counts[1], counts[2]);
      if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) h5::check(-1, "flush " + tmp);
    }
    if (ranks != MPI_COMM_NULL) {
      // Rank 0 says whether it finished, so that every rank fails alike (none waits for the others).
      int done = 1;
      if (rank == 0) {
        try {
          h5::Handle file{H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
          h5::check(file.id, "open " + tmp);
          write_state(file.id, tmp, s, loop, counts[0], counts[1], counts[2]);
          if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) h5::check(-1, "flush " + tmp);
        } catch (...) {
          done = 0;
          MPI_Bcast(&done, 1, MPI_INT, 0, ranks);
          throw;
        }
      }
      MPI_Bcast(&done, 1, MPI_INT, 0, ranks);
      if (!done) throw OutputError("the checkpoint " + tmp + " could not be completed on rank 0");
      if (rank != 0) return;  // rank 0 makes it the checkpoint
    }
  } catch (...) {  // disk full, a file-size limit: no half-written checkpoint.h5.tmp stays behind
    if (rank == 0) fs::remove(tmp, ec);
    throw;
  }
  try {
    fsync_file(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (fs::exists(path)) fs::rename(path, prev, ec);
  fs::rename(tmp, path);
}

namespace {

// Silences HDF5's own error stack while it lives: the reader reports in its own words.
struct QuietHdf5Errors {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func, data); }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// That the checkpoint was written for the same physics: every key of its case, after its
// overrides, equal to this case's, except those a restart may change (app/case/case_record.hpp).
void check_physics(hid_t root, const std::string& file, const CaseRecord& now) {
  std::string text, sets;
  if (!h5::read_text(root, "case_keys", text) || !h5::read_text(root, "case_sets", sets))
    throw CheckpointError(file + ": not a complete hemosph checkpoint (the case's keys are missing)");
  CaseRecord saved{"", keys_from_text(text), {}};
  const auto differ = physics_differences(saved, now);
  if (differ.empty()) return;
  std::string list;
  const std::size_t shown = std::min<std::size_t>(differ.size(), 20);
  for (std::size_t k = 0; k < shown; ++k) list += "\n  " + differ[k];
  if (differ.size() > shown) list += fmt::format("\n  ... and {} more", differ.size() - shown);
  throw CheckpointError(fmt::format(
      "{}: written for other physics ({} key{} differ{}; the checkpoint's overrides: {}):{}\nonly time.end, "
      "time.max_steps, output.* (but output.axial_bins), checks.* and description may change on a restart; run with "
      "--overwrite to start again",
      file, differ.size(), differ.size() == 1 ? "" : "s", differ.size() == 1 ? "s" : "",
      sets.empty() ? "none" : "--set " + replace_all(sets.substr(0, sets.size() - 1), "\n", " --set "), list));
}

// That the file is a checkpoint of this version, dimension, particle count and case; returns the count.
template <int D>
unsigned long long check_identity(hid_t root, const std::string& file, const Scene<D>& s) {
  int version = 0;
  if (!h5::read_attribute(root, "hemosph_checkpoint_version", H5T_NATIVE_INT, &version))
    throw CheckpointError(file + ": an HDF5 file but not a hemosph checkpoint");
  if (version != kVersion)
    throw CheckpointError(fmt::format("{}: checkpoint version {} (this hemosph reads {})", file, version, kVersion));
  const int dim = read_attr<int>(root, "dimension", H5T_NATIVE_INT, file);
  if (dim != D) throw CheckpointError(fmt::format("{}: a {}D checkpoint for a {}D case", file, dim, D));
  const auto n = read_attr<unsigned long long>(root, "particles", H5T_NATIVE_ULLONG, file);
  const std::size_t n_real = s.solver->particles().n_real;
  // With open boundaries particles come and go: the count is the run's, not the case's.
  if (n != n_real && !s.solver->model().open_boundary)
    throw CheckpointError(
        fmt::format("{}: {} particles, but the case makes {}: a checkpoint of another case or of "
                    "other parameters",
                    file, n, n_real));
  std::string case_name;
  if (!h5::read_text(root, "case_name", case_name))
    throw CheckpointError(file + ": not a complete hemosph checkpoint (case_name missing)");
  if (case_name != s.run.name)
    throw CheckpointError(fmt::format("{}: a checkpoint of case '{}', not of '{}'", file, case_name, s.run.name));
  check_physics(root, file, s.record);
  return n;
}

// Every active checkpoint field of the particles, each with n values per component.
template <int D>
void read_fields(hid_t root, const std::string& file, fluid::ParticleSet<D>& p, unsigned long long n) {
  h5::Handle fields{H5Gopen2(root, "fields", H5P_DEFAULT), H5Gclose};
  if (fields.id < 0) throw CheckpointError(file + ": not a complete hemosph checkpoint (/fields missing)");
  for (fluid::FieldBase* f : p.registry.fields()) {
    if (!f->has(fluid::kCheckpoint) || !f->active()) continue;
    if (f->has(fluid::kOptional) && f->element_type() == fluid::ElementType::f64 &&
        H5Lexists(fields.id, f->name().c_str(), H5P_DEFAULT) <= 0) {
      std::fill_n(static_cast<double*>(f->raw()), n * static_cast<unsigned long long>(f->components()),
                  std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    h5::Handle set{H5Dopen2(fields.id, f->name().c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0)
      throw CheckpointError(fmt::format("{}: field '{}' missing (a checkpoint of other methods?)", file, f->name()));
    h5::Handle space{H5Dget_space(set.id), H5Sclose};
    const auto points = static_cast<unsigned long long>(H5Sget_simple_extent_npoints(space.id));
    if (points != n * static_cast<unsigned long long>(f->components()))
      throw CheckpointError(fmt::format("{}: field '{}' has {} values, expected {}", file, f->name(), points,
                                        n * static_cast<unsigned long long>(f->components())));
    if (H5Dread(set.id, h5::native_type(f->element_type()), H5S_ALL, H5S_ALL, H5P_DEFAULT, f->raw()) < 0)
      throw CheckpointError(fmt::format("{}: cannot read field '{}' (truncated?)", file, f->name()));
  }
}

// The state of every body that has one (cells, free bodies), restored into the coupling layer.
template <int D>
void read_body_states(hid_t root, const std::string& file, Scene<D>& s) {
  for (std::size_t b = 0; b < s.coupling.bodies().size(); ++b) {
    std::vector<double> state = s.coupling.bodies()[b]->state();
    if (state.empty()) continue;
    const std::string name = fmt::format("body_state_{}", b);
    h5::Handle set{H5Dopen2(root, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0 || H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, state.data()) < 0)
      throw CheckpointError(fmt::format("{}: not a complete hemosph checkpoint (the state of body '{}' is missing)",
                                        file, s.coupling.bodies()[b]->name()));
    try {
      s.coupling.body(b).restore(state);
    } catch (const std::runtime_error& e) {  // the body's own check: a state of another body
      throw CheckpointError(file + ": " + e.what());
    }
  }
}

}  // namespace

template <int D>
LoopState read_checkpoint(const std::string& file, Scene<D>& s, typename fluid::Solver<D>::Grid& grid) {
  if (!file_exists(file)) throw CheckpointError(file + ": checkpoint not found");
  const QuietHdf5Errors quiet;
  h5::Handle h{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (h.id < 0) throw CheckpointError(file + ": not an HDF5 file, or truncated (cannot open it)");
  const hid_t root = h.id;
  const unsigned long long n = check_identity(root, file, s);
  auto read_vector = [&](const char* name, fluid::Vec<D>& v) {
    h5::Handle set{H5Dopen2(root, name, H5P_DEFAULT), H5Dclose};
    if (set.id < 0 || H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      throw CheckpointError(fmt::format("{}: not a complete hemosph checkpoint ({} missing)", file, name));
  };
  read_vector("grid_lo", grid.lo);
  read_vector("grid_hi", grid.hi);
  auto& solver = *s.solver;
  if (solver.model().open_boundary) {  // the count is the run's; the ledger and the next id
    solver.particles().set_real_count(n);
    solver.restore_open_boundary_ledger(read_ledger(root, file));
  }
  read_fields(root, file, solver.particles(), n);
  read_body_states(root, file, s);
  solver.restore_clock(read_attr<double>(root, "time", H5T_NATIVE_DOUBLE, file),
                       read_attr<unsigned long long>(root, "step", H5T_NATIVE_ULLONG, file),
                       read_attr<unsigned long long>(root, "particle_steps", H5T_NATIVE_ULLONG, file),
                       read_attr<unsigned long long>(root, "pair_interactions", H5T_NATIVE_ULLONG, file),
                       read_attr<unsigned long long>(root, "krylov_iterations", H5T_NATIVE_ULLONG, file));
  solver.set_forcing_scale(read_attr<double>(root, "forcing_scale", H5T_NATIVE_DOUBLE, file));
  if (solver.model().integrator == fluid::IntegratorKind::isph)
    solver.restore_pressure_iterations(
        read_attr<unsigned long long>(root, "pressure_iterations", H5T_NATIVE_ULLONG, file));
  LoopState L;
  L.k_out = read_attr<long long>(root, "k_out", H5T_NATIVE_LLONG, file);
  L.k_probe = read_attr<long long>(root, "k_probe", H5T_NATIVE_LLONG, file);
  L.next_extra = read_attr<unsigned long long>(root, "next_extra", H5T_NATIVE_ULLONG, file);
  L.last_dt = read_attr<double>(root, "last_dt", H5T_NATIVE_DOUBLE, file);
  L.last_probe = read_attr<double>(root, "last_probe", H5T_NATIVE_DOUBLE, file);
  L.last_frame = read_attr<double>(root, "last_frame", H5T_NATIVE_DOUBLE, file);
  read_observer_states(root, file, L.observers);
  L.output_interval = read_attr<double>(root, "output_interval", H5T_NATIVE_DOUBLE, file);
  L.probe_interval = read_attr<double>(root, "probe_interval", H5T_NATIVE_DOUBLE, file);
  return L;
}

template void write_checkpoint<2>(const std::string&, const Scene<2>&, const LoopState&, MPI_Comm);
template void write_checkpoint<3>(const std::string&, const Scene<3>&, const LoopState&, MPI_Comm);
template LoopState read_checkpoint<2>(const std::string&, Scene<2>&, fluid::Solver<2>::Grid&);
template LoopState read_checkpoint<3>(const std::string&, Scene<3>&, fluid::Solver<3>::Grid&);

}  // namespace hemosph::app

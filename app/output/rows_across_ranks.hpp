// SPDX-License-Identifier: MIT
// One file written by every rank together (issue 22; the snapshots and the checkpoints across
// ranks): each particle's file row is its id, rank r writes the contiguous block of rows
// [lo, hi) (a 1/ranks share), and every particle's values are first sent to the rank whose block
// holds its row (MPI_Alltoallv), so that each rank writes one hyperslab through MPI-IO. (Selecting
// each rank's scattered rows as points instead made the collective write 1500x slower than
// gathering to one rank: 253 s against 0.16 s for a frame of the 2 mm vessel on 2 ranks,
// bench/rank_costs.cpp --frames.) On one process (no communicator) the plan is the permutation
// into id order and the dataset is written whole.
#pragma once
#include <fmt/format.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/output/hdf5_handles.hpp"
#include "fluid/particles.hpp"

namespace hemosph::app::h5 {

// Where this process's particles go in the file (plan_rows).
struct RowPlan {
  MPI_Comm comm = MPI_COMM_NULL;
  std::size_t total = 0, lo = 0, hi = 0;
  std::vector<std::size_t> row;           // one process: the file row of particle i
  std::vector<std::uint32_t> send_order;  // across ranks: this rank's particles by destination
  std::vector<int> send_n, recv_n;        // particles to / from each rank
  std::vector<std::size_t> place;         // received particle k: its row - lo
};

// A frame's values in the rows this process writes (local order in, file order out).
template <class T>
std::vector<T> to_rows(const RowPlan& plan, const T* local, int cols) {
  const auto c = static_cast<std::size_t>(cols);
  std::vector<T> out((plan.hi - plan.lo) * c);
  if (plan.comm == MPI_COMM_NULL) {
    for (std::size_t i = 0; i < plan.row.size(); ++i)
      for (std::size_t k = 0; k < c; ++k) out[plan.row[i] * c + k] = local[i * c + k];
    return out;
  }
  std::vector<T> send(plan.send_order.size() * c), got(plan.place.size() * c);
  for (std::size_t j = 0; j < plan.send_order.size(); ++j)
    for (std::size_t k = 0; k < c; ++k) send[j * c + k] = local[plan.send_order[j] * c + k];
  const std::size_t ranks = plan.send_n.size();
  std::vector<int> sn(ranks), sd(ranks), rn(ranks), rd(ranks);
  const int bytes = static_cast<int>(c * sizeof(T));
  for (std::size_t r = 0, so = 0, ro = 0; r < ranks; ++r) {
    sn[r] = plan.send_n[r] * bytes, sd[r] = static_cast<int>(so), so += static_cast<std::size_t>(sn[r]);
    rn[r] = plan.recv_n[r] * bytes, rd[r] = static_cast<int>(ro), ro += static_cast<std::size_t>(rn[r]);
  }
  MPI_Alltoallv(send.data(), sn.data(), sd.data(), MPI_BYTE, got.data(), rn.data(), rd.data(), MPI_BYTE, plan.comm);
  for (std::size_t j = 0; j < plan.place.size(); ++j)
    for (std::size_t k = 0; k < c; ++k) out[plan.place[j] * c + k] = got[j * c + k];
  return out;
}

// A dataset of `total` rows x cols (1D when cols == 1) of which this process writes its rows [lo, hi).
template <class T>
void write_rows(hid_t group, const std::string& name, hid_t type, const RowPlan& plan, const T* local, int cols) {
  const std::vector<T> rows = to_rows(plan, local, cols);
  if (plan.comm == MPI_COMM_NULL) {
    write_dataset(group, name, type, rows.data(), plan.total, cols);
    return;
  }
  const int dims_n = cols == 1 ? 1 : 2;
  const hsize_t dims[2] = {plan.total, static_cast<hsize_t>(cols)};
  Handle file_space{H5Screate_simple(dims_n, dims, nullptr), H5Sclose};
  check(file_space.id, "create dataspace for " + name);
  Handle set{H5Dcreate2(group, name.c_str(), type, file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  check(set.id, "create dataset " + name);
  const hsize_t start[2] = {plan.lo, 0}, count[2] = {plan.hi - plan.lo, static_cast<hsize_t>(cols)};
  Handle memory{H5Screate_simple(dims_n, count, nullptr), H5Sclose};
  if (plan.hi > plan.lo) {
    H5Sselect_hyperslab(file_space.id, H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {  // no rows here (more ranks than rows)
    H5Sselect_none(file_space.id);
    H5Sselect_none(memory.id);
  }
  Handle transfer{H5Pcreate(H5P_DATASET_XFER), H5Pclose};
  H5Pset_dxpl_mpio(transfer.id, H5FD_MPIO_COLLECTIVE);
  const T none{};
  if (H5Dwrite(set.id, type, memory.id, file_space.id, transfer.id, rows.empty() ? &none : rows.data()) < 0)
    check(-1, "write dataset " + name);
}

// The file row of each particle: its id, where the ids are 0..n-1 (the particles stay the same);
// with open boundaries particles come and go, and each frame's rows are its particles sorted by id
// (the `id` field names them). Across ranks the ids are every rank's 0..total-1 (open boundaries do
// not run across ranks).
template <int D>
RowPlan plan_rows(const fluid::ParticleSet<D>& p, MPI_Comm comm) {
  const std::size_t n = p.n_real;
  RowPlan plan;
  plan.comm = comm;
  unsigned long long count = n, top = 0;
  for (std::size_t i = 0; i < n; ++i) top = std::max<unsigned long long>(top, p.id[i] + 1ULL);
  if (comm == MPI_COMM_NULL) {
    plan.total = plan.hi = n;
    plan.row.resize(n);
    for (std::size_t i = 0; i < n; ++i) plan.row[i] = p.id[i];
    if (top > n) {
      std::vector<std::uint32_t> by_id(n);
      for (std::size_t i = 0; i < n; ++i) by_id[i] = static_cast<std::uint32_t>(i);
      std::sort(by_id.begin(), by_id.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
      for (std::size_t k = 0; k < n; ++k) plan.row[by_id[k]] = k;
    }
    return plan;
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &top, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  if (top > count)
    throw std::logic_error(fmt::format("snapshots across ranks: particle ids up to {} for {} particles", top, count));
  plan.total = count;
  const auto ranks = static_cast<std::size_t>(size);
  const std::size_t block = (plan.total + ranks - 1) / ranks;
  plan.lo = std::min(plan.total, static_cast<std::size_t>(rank) * block);
  plan.hi = std::min(plan.total, plan.lo + block);
  plan.send_n.assign(ranks, 0);
  for (std::size_t i = 0; i < n; ++i) ++plan.send_n[p.id[i] / block];
  std::vector<std::size_t> at(ranks + 1, 0);
  for (std::size_t r = 0; r < ranks; ++r) at[r + 1] = at[r] + static_cast<std::size_t>(plan.send_n[r]);
  plan.send_order.resize(n);
  for (std::size_t i = 0; i < n; ++i) plan.send_order[at[p.id[i] / block]++] = static_cast<std::uint32_t>(i);
  plan.recv_n.assign(ranks, 0);
  MPI_Alltoall(plan.send_n.data(), 1, MPI_INT, plan.recv_n.data(), 1, MPI_INT, comm);
  std::vector<unsigned long long> ids(n);
  for (std::size_t j = 0; j < n; ++j) ids[j] = p.id[plan.send_order[j]];
  std::size_t received = 0;
  for (int c : plan.recv_n) received += static_cast<std::size_t>(c);
  if (received != plan.hi - plan.lo)
    throw std::logic_error(
        fmt::format("snapshots across ranks: {} rows for the block of {}", received, plan.hi - plan.lo));
  std::vector<unsigned long long> rows(received);  // the rows travel first: where each received particle goes
  {
    std::vector<int> sn(ranks), sd(ranks), rn(ranks), rd(ranks);
    for (std::size_t r = 0, so = 0, ro = 0; r < ranks; ++r) {
      sn[r] = plan.send_n[r], sd[r] = static_cast<int>(so), so += static_cast<std::size_t>(sn[r]);
      rn[r] = plan.recv_n[r], rd[r] = static_cast<int>(ro), ro += static_cast<std::size_t>(rn[r]);
    }
    MPI_Alltoallv(ids.data(), sn.data(), sd.data(), MPI_UNSIGNED_LONG_LONG, rows.data(), rn.data(), rd.data(),
                  MPI_UNSIGNED_LONG_LONG, comm);
  }
  plan.place.resize(received);
  for (std::size_t k = 0; k < received; ++k) plan.place[k] = rows[k] - plan.lo;
  return plan;
}

// The HDF5 type of a registry field's elements.
inline hid_t native_type(fluid::ElementType t) {
  switch (t) {
    case fluid::ElementType::f64: return H5T_NATIVE_DOUBLE;
    case fluid::ElementType::u8: return H5T_NATIVE_UINT8;
    case fluid::ElementType::u32: return H5T_NATIVE_UINT32;
    case fluid::ElementType::i32: return H5T_NATIVE_INT32;
  }
  return H5T_NATIVE_DOUBLE;
}

// A registry field's rows as they are (every component), under its name.
inline void write_field_rows(hid_t group, const RowPlan& plan, const fluid::FieldBase& f) {
  const hid_t type = native_type(f.element_type());
  switch (f.element_type()) {
    case fluid::ElementType::f64:
      return write_rows(group, f.name(), type, plan, static_cast<const double*>(f.raw()), f.components());
    case fluid::ElementType::u8:
      return write_rows(group, f.name(), type, plan, static_cast<const std::uint8_t*>(f.raw()), f.components());
    case fluid::ElementType::u32:
      return write_rows(group, f.name(), type, plan, static_cast<const std::uint32_t*>(f.raw()), f.components());
    case fluid::ElementType::i32:
      return write_rows(group, f.name(), type, plan, static_cast<const std::int32_t*>(f.raw()), f.components());
  }
}

}  // namespace hemosph::app::h5

// SPDX-License-Identifier: MIT
#include "app/output/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "app/output/atomic_file.hpp"
#include "app/output/hdf5_handles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/errors.hpp"

namespace hemosph::app {
namespace {

using h5::check;
using H5Handle = h5::Handle;

// Where this process's particles go in the file. On one process: the permutation into file
// order. Across ranks rank r writes the contiguous block of rows [lo, hi) (a 1/ranks share): every
// particle's values are first sent to the rank whose block holds its row (MPI_Alltoallv), so that
// each rank writes one hyperslab. (Selecting each rank's scattered rows as points instead made the
// collective write 1500x slower than gathering to one rank: 253 s against 0.16 s for a frame of
// the 2 mm vessel on 2 ranks, bench/rank_costs.cpp --frames.)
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
std::vector<T> to_rows(const RowPlan& plan, const std::vector<T>& local, int cols) {
  const auto c = static_cast<std::size_t>(cols);
  std::vector<T> out((plan.hi - plan.lo) * c);
  if (plan.comm == MPI_COMM_NULL) {
    for (std::size_t i = 0; i < plan.row.size(); ++i)
      for (std::size_t k = 0; k < c; ++k) out[plan.row[i] * c + k] = local[i * c + k];
    return out;
  }
  std::vector<T> send(local.size()), got(plan.place.size() * c);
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
void write_rows(hid_t group, const std::string& name, hid_t type, const RowPlan& plan, const std::vector<T>& local,
                int cols) {
  const std::vector<T> rows = to_rows(plan, local, cols);
  if (plan.comm == MPI_COMM_NULL) {
    h5::write_dataset(group, name, type, rows.data(), plan.total, cols);
    return;
  }
  const int dims_n = cols == 1 ? 1 : 2;
  const hsize_t dims[2] = {plan.total, static_cast<hsize_t>(cols)};
  H5Handle file_space{H5Screate_simple(dims_n, dims, nullptr), H5Sclose};
  check(file_space.id, "create dataspace for " + name);
  H5Handle set{H5Dcreate2(group, name.c_str(), type, file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  check(set.id, "create dataset " + name);
  const hsize_t start[2] = {plan.lo, 0}, count[2] = {plan.hi - plan.lo, static_cast<hsize_t>(cols)};
  H5Handle memory{H5Screate_simple(dims_n, count, nullptr), H5Sclose};
  if (plan.hi > plan.lo) {
    H5Sselect_hyperslab(file_space.id, H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {  // no rows here (more ranks than rows)
    H5Sselect_none(file_space.id);
    H5Sselect_none(memory.id);
  }
  H5Handle transfer{H5Pcreate(H5P_DATASET_XFER), H5Pclose};
  H5Pset_dxpl_mpio(transfer.id, H5FD_MPIO_COLLECTIVE);
  const T none{};
  if (H5Dwrite(set.id, type, memory.id, file_space.id, transfer.id, rows.empty() ? &none : rows.data()) < 0)
    check(-1, "write dataset " + name);
}

// One integer field of the registry, in local order.
template <class T>
std::vector<T> integers(const fluid::FieldBase& f, std::size_t n) {
  const auto* src = static_cast<const T*>(f.raw());
  return std::vector<T>(src, src + n);
}

using h5::write_attribute;

// The file for writing: through MPI-IO across ranks (every rank opens it).
hid_t open_file(const std::string& path, MPI_Comm ranks) {
  H5Handle access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  if (ranks != MPI_COMM_NULL) {
    H5Pset_fapl_mpio(access.id, ranks, MPI_INFO_NULL);
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, access.id);
  check(file, "open " + path);
  return file;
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

}  // namespace

SnapshotWriter::SnapshotWriter(const std::string& directory, std::optional<double> resume_time, MPI_Comm ranks)
    : h5_((std::filesystem::path(directory) / "snapshots.h5").string()),
      xdmf_((std::filesystem::path(directory) / "snapshots.xdmf").string()),
      ranks_(ranks) {
  if (ranks_ != MPI_COMM_NULL) MPI_Comm_rank(ranks_, &rank_);
  if (resume_time) {
    // Across ranks rank 0 trims the file alone (the others wait) and tells them how many frames it kept.
    if (rank_ == 0) resume(*resume_time);
    if (ranks_ != MPI_COMM_NULL) {
      auto kept = static_cast<unsigned long long>(frames_.size());
      MPI_Bcast(&kept, 1, MPI_UNSIGNED_LONG_LONG, 0, ranks_);
      frames_.resize(kept);
    }
    resumed_ = true;
    return;
  }
  H5Handle access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  if (ranks_ != MPI_COMM_NULL) H5Pset_fapl_mpio(access.id, ranks_, MPI_INFO_NULL);
  H5Handle file{H5Fcreate(h5_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id), H5Fclose};
  check(file.id, "create " + h5_);
  H5Handle frames{H5Gcreate2(file.id, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  check(frames.id, "create group /frames in " + h5_);
  if (rank_ == 0) write_xdmf();
}

void SnapshotWriter::annotate(const std::string& provenance_json) {
  std::string text = provenance_json;  // attributes are written collectively: every rank the same text
  if (ranks_ != MPI_COMM_NULL) {
    auto size = static_cast<unsigned long long>(text.size());
    MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, ranks_);
    text.resize(size);
    MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, ranks_);
  }
  H5Handle file{open_file(h5_, ranks_), H5Fclose};
  h5::write_text_attribute(file.id, resumed_ ? "provenance_resumed" : "provenance", text);
}

template <int D>
void SnapshotWriter::write(const fluid::ParticleSet<D>& p, double time, std::uint64_t step) {
  const std::size_t n = p.n_real;
  const RowPlan plan = plan_rows(p, ranks_);

  H5Handle file{open_file(h5_, ranks_), H5Fclose};
  const std::string group_name = fmt::format("/frames/{:06d}", frames_.size());
  H5Handle group{H5Gcreate2(file.id, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  check(group.id, "create group " + group_name);
  write_attribute(group.id, "time", H5T_NATIVE_DOUBLE, &time);
  const unsigned long long step_value = step;
  write_attribute(group.id, "step", H5T_NATIVE_ULLONG, &step_value);

  Frame frame{group_name, time, plan.total, {}};
  for (const fluid::FieldBase* f : p.registry.fields()) {
    if (!f->has(fluid::kOutput) || !f->active()) continue;
    const int comps = f->components();
    switch (f->element_type()) {
      case fluid::ElementType::f64: {
        const int out_comps = comps == D ? 3 : comps;  // vectors padded to 3D for ParaView
        const auto oc = static_cast<std::size_t>(out_comps), ic = static_cast<std::size_t>(comps);
        std::vector<double> data(n * oc, 0.0);
        const auto* src = static_cast<const double*>(f->raw());
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t c = 0; c < ic; ++c) data[i * oc + c] = src[i * ic + c];
        write_rows(group.id, f->name(), H5T_NATIVE_DOUBLE, plan, data, out_comps);
        frame.fields.push_back({f->name(), "Float", 8, out_comps});
        break;
      }
      case fluid::ElementType::u8:
        write_rows(group.id, f->name(), H5T_NATIVE_UINT8, plan, integers<std::uint8_t>(*f, n), 1);
        frame.fields.push_back({f->name(), "UChar", 1, 1});
        break;
      case fluid::ElementType::u32:
        write_rows(group.id, f->name(), H5T_NATIVE_UINT32, plan, integers<std::uint32_t>(*f, n), 1);
        frame.fields.push_back({f->name(), "UInt", 4, 1});
        break;
      case fluid::ElementType::i32:
        write_rows(group.id, f->name(), H5T_NATIVE_INT32, plan, integers<std::int32_t>(*f, n), 1);
        frame.fields.push_back({f->name(), "Int", 4, 1});
        break;
    }
  }
  if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) h5::check(-1, "flush " + h5_);
  frames_.push_back(std::move(frame));
  if (rank_ == 0) write_xdmf();
}

void SnapshotWriter::resume(double time) {
  h5::Handle file{H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};  // rank 0 alone across ranks
  if (file.id < 0)
    throw CheckpointError("cannot continue " + h5_ + ": missing or unreadable (restart into the run's own folder)");
  h5::Handle frames{H5Gopen2(file.id, "frames", H5P_DEFAULT), H5Gclose};
  check(frames.id, "open /frames in " + h5_);
  hsize_t count = 0;
  H5Gget_num_objs(frames.id, &count);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < count; ++k) {
    char name[64] = {0};
    H5Gget_objname_by_idx(frames.id, k, name, sizeof name);
    names.emplace_back(name);
  }
  std::sort(names.begin(), names.end());  // zero-padded: in frame order
  const double eps = 1e-12 * std::max(1.0, std::abs(time));
  for (const auto& name : names) {
    h5::Handle group{H5Gopen2(frames.id, name.c_str(), H5P_DEFAULT), H5Gclose};
    double t = 0.0;
    if (group.id < 0 || !h5::read_attribute(group.id, "time", H5T_NATIVE_DOUBLE, &t) || t > time + eps) {
      H5Ldelete(frames.id, name.c_str(), H5P_DEFAULT);  // written after the checkpoint (or incomplete)
      continue;
    }
    Frame frame{"/frames/" + name, t, 0, {}};
    hsize_t n_sets = 0;
    H5Gget_num_objs(group.id, &n_sets);
    for (hsize_t k = 0; k < n_sets; ++k) {
      char set_name[128] = {0};
      H5Gget_objname_by_idx(group.id, k, set_name, sizeof set_name);
      h5::Handle set{H5Dopen2(group.id, set_name, H5P_DEFAULT), H5Dclose};
      h5::Handle space{H5Dget_space(set.id), H5Sclose};
      hsize_t dims[2] = {0, 1};
      const int rank = H5Sget_simple_extent_dims(space.id, dims, nullptr);
      h5::Handle type{H5Dget_type(set.id), H5Tclose};
      const bool is_float = H5Tget_class(type.id) == H5T_FLOAT;
      const std::size_t size = H5Tget_size(type.id);
      const bool is_signed = !is_float && H5Tget_sign(type.id) == H5T_SGN_2;
      frame.count = dims[0];
      frame.fields.push_back({set_name,
                              is_float    ? "Float"
                              : size == 1 ? "UChar"
                              : is_signed ? "Int"
                                          : "UInt",
                              static_cast<int>(size), rank == 2 ? static_cast<int>(dims[1]) : 1});
    }
    frames_.push_back(std::move(frame));
  }
  if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) h5::check(-1, "flush " + h5_);
  write_xdmf();
}

void SnapshotWriter::write_xdmf() const {
  const std::string h5_name = std::filesystem::path(h5_).filename().string();
  {
    std::ostringstream o;
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
         "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Frame& fr : frames_) {
      o << fmt::format("   <Grid Name=\"{}\" GridType=\"Uniform\">\n", fr.group.substr(fr.group.rfind('/') + 1));
      o << fmt::format("    <Time Value=\"{:.17g}\"/>\n", fr.time);
      o << fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n",
                       fr.count);
      for (const FieldInfo& f : fr.fields) {
        const std::string item = fmt::format(
            "<DataItem Dimensions=\"{}{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}:{}/{}</DataItem>",
            fr.count, f.components > 1 ? " " + std::to_string(f.components) : "", f.number_type, f.precision, h5_name,
            fr.group, f.name);
        if (f.name == "position") {
          o << "    <Geometry GeometryType=\"XYZ\">\n     " << item << "\n    </Geometry>\n";
        } else {
          o << fmt::format(
              "    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n     {}\n    </Attribute>\n", f.name,
              f.components == 3 ? "Vector" : "Scalar", item);
        }
      }
      o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    replace_file_atomically(xdmf_, o.str());
  }
}

template void SnapshotWriter::write<2>(const fluid::ParticleSet<2>&, double, std::uint64_t);
template void SnapshotWriter::write<3>(const fluid::ParticleSet<3>&, double, std::uint64_t);

}  // namespace hemosph::app

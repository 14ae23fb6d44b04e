// SPDX-License-Identifier: MIT
#include "app/output/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "app/output/atomic_file.hpp"
#include "app/output/hdf5_handles.hpp"
#include "app/output/rows_across_ranks.hpp"

#include <algorithm>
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
  const h5::RowPlan plan = h5::plan_rows(p, ranks_);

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
        h5::write_rows(group.id, f->name(), H5T_NATIVE_DOUBLE, plan, data.data(), out_comps);
        frame.fields.push_back({f->name(), "Float", 8, out_comps});
        break;
      }
      case fluid::ElementType::u8:
        h5::write_field_rows(group.id, plan, *f);
        frame.fields.push_back({f->name(), "UChar", 1, 1});
        break;
      case fluid::ElementType::u32:
        h5::write_field_rows(group.id, plan, *f);
        frame.fields.push_back({f->name(), "UInt", 4, 1});
        break;
      case fluid::ElementType::i32:
        h5::write_field_rows(group.id, plan, *f);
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

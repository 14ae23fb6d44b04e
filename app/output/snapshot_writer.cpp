// SPDX-License-Identifier: MIT
#include "app/output/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "app/output/atomic_file.hpp"
#include "app/output/hdf5_handles.hpp"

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

template <class T>
void write_dataset(hid_t group, const std::string& name, hid_t type, const std::vector<T>& data, std::size_t rows,
                   int cols) {
  h5::write_dataset(group, name, type, data.data(), rows, cols);
}

// One integer field, rows permuted to id order.
template <class T>
void write_integers(hid_t group, const fluid::FieldBase& f, const std::vector<std::size_t>& row, hid_t type) {
  std::vector<T> data(row.size());
  const auto* src = static_cast<const T*>(f.raw());
  for (std::size_t i = 0; i < row.size(); ++i) data[row[i]] = src[i];
  write_dataset(group, f.name(), type, data, row.size(), 1);
}

using h5::write_attribute;

}  // namespace

SnapshotWriter::SnapshotWriter(const std::string& directory, std::optional<double> resume_time)
    : h5_((std::filesystem::path(directory) / "snapshots.h5").string()),
      xdmf_((std::filesystem::path(directory) / "snapshots.xdmf").string()) {
  if (resume_time) {
    resume(*resume_time);
    resumed_ = true;
    return;
  }
  H5Handle file{H5Fcreate(h5_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  check(file.id, "create " + h5_);
  H5Handle frames{H5Gcreate2(file.id, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  check(frames.id, "create group /frames in " + h5_);
  write_xdmf();
}

void SnapshotWriter::annotate(const std::string& provenance_json) {
  H5Handle file{H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
  check(file.id, "open " + h5_);
  h5::write_text_attribute(file.id, resumed_ ? "provenance_resumed" : "provenance", provenance_json);
}

template <int D>
void SnapshotWriter::write(const fluid::ParticleSet<D>& p, double time, std::uint64_t step) {
  const std::size_t n = p.n_real;
  // Rows in id order, so that a particle keeps its row across frames while the particles stay the
  // same (ids 0..n-1: the row is the id); with open boundaries particles come and go, and each
  // frame's rows are its particles sorted by id (the `id` field names them).
  std::vector<std::size_t> row(n);
  bool identity = true;
  for (std::size_t i = 0; i < n; ++i) {
    row[i] = p.id[i];
    identity = identity && p.id[i] < n;
  }
  if (!identity) {
    std::vector<std::uint32_t> by_id(n);
    for (std::size_t i = 0; i < n; ++i) by_id[i] = static_cast<std::uint32_t>(i);
    std::sort(by_id.begin(), by_id.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
    for (std::size_t k = 0; k < n; ++k) row[by_id[k]] = k;
  }

  H5Handle file{H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
  check(file.id, "open " + h5_);
  const std::string group_name = fmt::format("/frames/{:06d}", frames_.size());
  H5Handle group{H5Gcreate2(file.id, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  check(group.id, "create group " + group_name);
  write_attribute(group.id, "time", H5T_NATIVE_DOUBLE, &time);
  const unsigned long long step_value = step;
  write_attribute(group.id, "step", H5T_NATIVE_ULLONG, &step_value);

  Frame frame{group_name, time, n, {}};
  for (const fluid::FieldBase* f : p.registry.fields()) {
    if (!f->has(fluid::kOutput) || !f->active()) continue;
    const int comps = f->components();
    switch (f->element_type()) {
      case fluid::ElementType::f64: {
        const int out_comps = comps == D ? 3 : comps;  // vectors padded to 3D for ParaView
        std::vector<double> data(n * static_cast<std::size_t>(out_comps), 0.0);
        const auto* src = static_cast<const double*>(f->raw());
        for (std::size_t i = 0; i < n; ++i)
          for (int c = 0; c < comps; ++c)
            data[row[i] * static_cast<std::size_t>(out_comps) + static_cast<std::size_t>(c)] =
                src[i * static_cast<std::size_t>(comps) + static_cast<std::size_t>(c)];
        write_dataset(group.id, f->name(), H5T_NATIVE_DOUBLE, data, n, out_comps);
        frame.fields.push_back({f->name(), "Float", 8, out_comps});
        break;
      }
      case fluid::ElementType::u8:
        write_integers<std::uint8_t>(group.id, *f, row, H5T_NATIVE_UINT8);
        frame.fields.push_back({f->name(), "UChar", 1, 1});
        break;
      case fluid::ElementType::u32:
        write_integers<std::uint32_t>(group.id, *f, row, H5T_NATIVE_UINT32);
        frame.fields.push_back({f->name(), "UInt", 4, 1});
        break;
      case fluid::ElementType::i32:
        write_integers<std::int32_t>(group.id, *f, row, H5T_NATIVE_INT32);
        frame.fields.push_back({f->name(), "Int", 4, 1});
        break;
    }
  }
  if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) h5::check(-1, "flush " + h5_);
  frames_.push_back(std::move(frame));
  write_xdmf();
}

void SnapshotWriter::resume(double time) {
  h5::Handle file{H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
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

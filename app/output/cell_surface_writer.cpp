// SPDX-License-Identifier: MIT
#include "app/output/cell_surface_writer.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "app/errors.hpp"
#include "app/output/hdf5_handles.hpp"

namespace hemosph::app {

CellSurfaceWriter::CellSurfaceWriter(const std::string& directory, const std::vector<std::array<int, 3>>& triangles,
                                     std::vector<int> cell_of_node, const std::string& stem)
    : h5_((std::filesystem::path(directory) / (stem + ".h5")).string()),
      xdmf_((std::filesystem::path(directory) / (stem + ".xdmf")).string()),
      triangles_(triangles.size()),
      nodes_(cell_of_node.size()) {
  std::filesystem::create_directories(directory);
  h5::Handle file{H5Fcreate(h5_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  h5::check(file.id, "create " + h5_);
  std::vector<int> flat;
  flat.reserve(3 * triangles.size());
  for (const auto& t : triangles) flat.insert(flat.end(), t.begin(), t.end());
  h5::write_dataset(file.id, "triangles", H5T_NATIVE_INT, flat.data(), triangles.size(), 3);
  h5::write_dataset(file.id, "cell", H5T_NATIVE_INT, cell_of_node.data(), cell_of_node.size(), 1);
  h5::Handle frames{H5Gcreate2(file.id, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  h5::check(frames.id, "create group frames");
  write_xdmf();
}

void CellSurfaceWriter::write(double time, const std::vector<Eigen::Vector3d>& positions) {
  if (positions.size() != nodes_) throw std::logic_error("CellSurfaceWriter: node count changed");
  {
    h5::Handle file{H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    h5::check(file.id, "open " + h5_);
    const std::string name = fmt::format("frames/{:06d}", times_.size());
    h5::Handle g{H5Gcreate2(file.id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    h5::check(g.id, "create group " + name);
    std::vector<double> xyz;
    xyz.reserve(3 * positions.size());
    for (const auto& p : positions) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    h5::write_dataset(g.id, "positions", H5T_NATIVE_DOUBLE, xyz.data(), positions.size(), 3);
    h5::write_attribute(g.id, "time", H5T_NATIVE_DOUBLE, &time);
  }
  times_.push_back(time);
  write_xdmf();
}

void CellSurfaceWriter::write_xdmf() const {
  const std::string tmp = xdmf_ + ".tmp";
  const std::string h5 = std::filesystem::path(h5_).filename().string();
  {
    std::ofstream o(tmp);
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"cells\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t f = 0; f < times_.size(); ++f) {
      o << fmt::format("   <Grid Name=\"frame{:06d}\" GridType=\"Uniform\">\n", f)
        << fmt::format("    <Time Value=\"{:.9g}\"/>\n", times_[f])
        << fmt::format("    <Topology TopologyType=\"Triangle\" NumberOfElements=\"{}\">\n", triangles_)
        << fmt::format(
               "     <DataItem Dimensions=\"{} 3\" NumberType=\"Int\" Format=\"HDF\">{}:/triangles</DataItem>\n",
               triangles_, h5)
        << "    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n"
        << fmt::format(
               "     <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" "
               "Format=\"HDF\">{}:/frames/{:06d}/positions</DataItem>\n",
               nodes_, h5, f)
        << "    </Geometry>\n    <Attribute Name=\"cell\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << fmt::format("     <DataItem Dimensions=\"{}\" NumberType=\"Int\" Format=\"HDF\">{}:/cell</DataItem>\n",
                       nodes_, h5)
        << "    </Attribute>\n   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!o) throw OutputError("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, xdmf_);
}

}  // namespace hemosph::app

// SPDX-License-Identifier: MIT
// Small RAII and error helpers over the HDF5 C API, shared by the snapshot and checkpoint writers.
#pragma once
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "app/errors.hpp"

namespace hemosph::app::h5 {

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id >= 0) close(id);
  }
};

inline void check(hid_t id, const std::string& what) {
  if (id < 0) throw OutputError("HDF5: cannot " + what);
}

// A dataset of rows x cols elements (1D when cols == 1).
inline void write_dataset(hid_t group, const std::string& name, hid_t type, const void* data, std::size_t rows,
                          int cols) {
  const hsize_t dims[2] = {rows, static_cast<hsize_t>(cols)};
  Handle space{H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose};
  check(space.id, "create dataspace for " + name);
  Handle set{H5Dcreate2(group, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  check(set.id, "create dataset " + name);
  if (H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw OutputError("HDF5: cannot write dataset " + name);
}

inline void write_attribute(hid_t obj, const char* name, hid_t type, const void* value) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate2(obj, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  check(attr.id, std::string("create attribute ") + name);
  if (H5Awrite(attr.id, type, value) < 0) throw OutputError(std::string("HDF5: cannot write attribute ") + name);
}

// Reads a scalar attribute; false if it is absent or of another size.
inline bool read_attribute(hid_t obj, const char* name, hid_t type, void* value) {
  if (H5Aexists(obj, name) <= 0) return false;
  Handle attr{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  return attr.id >= 0 && H5Aread(attr.id, type, value) >= 0;
}

}  // namespace hemosph::app::h5

#pragma once
// The HDF5 calls the file formats of io/ share: handles closed on scope exit, datasets of native
// types, string attributes of the root group; every failure a chatter::error.
#include <string>
#include <utility>
#include <vector>

#include <hdf5.h>

#include "chatter/error.hpp"

namespace chatter::hdf5 {

struct handle {
  hid_t id;
  herr_t (*close)(hid_t);
  handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  handle(const handle&) = delete;
  handle& operator=(const handle&) = delete;
  ~handle() {
    if (id >= 0) close(id);
  }
};

inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw error("HDF5: " + what + " failed");
}

// A new file (replacing one at `path`); errors become chatter::error, not stderr noise.
inline handle create_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw error("cannot write HDF5 file '" + path + "'");
  return {id, H5Fclose};
}

inline handle open_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw error("cannot read HDF5 file '" + path + "'");
  return {id, H5Fclose};
}

template <class T>
void write_dataset(hid_t file, const char* name, hid_t type, const std::vector<hsize_t>& dims,
                   const std::vector<T>& v) {
  handle space{H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose};
  handle set{H5Dcreate2(file, name, type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw error(std::string("HDF5: creating ") + name + " failed");
  check(H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), std::string("writing ") + name);
}

template <class T>
std::vector<T> read_dataset(hid_t file, const char* name, hid_t type, std::vector<hsize_t>& dims) {
  handle set{H5Dopen2(file, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw error(std::string("HDF5: no dataset ") + name);
  handle space{H5Dget_space(set.id), H5Sclose};
  dims.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)), 0);
  H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<T> v(static_cast<std::size_t>(n));
  check(H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), std::string("reading ") + name);
  return v;
}

inline void write_attributes(hid_t file, const std::vector<std::pair<std::string, std::string>>& attributes) {
  for (const auto& [key, value] : attributes) {
    handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    check(H5Tset_size(type.id, value.size() + 1), "string type");
    handle space{H5Screate(H5S_SCALAR), H5Sclose};
    handle attr{H5Acreate2(file, key.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(H5Awrite(attr.id, type.id, value.c_str()), "attribute " + key);
  }
}

}  // namespace chatter::hdf5

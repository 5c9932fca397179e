#include "chatter/io/diagram_hdf5.hpp"

#include <hdf5.h>

#include "chatter/error.hpp"

namespace chatter {

namespace {

// Closes an HDF5 handle when it goes out of scope.
struct handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~handle() {
    if (id >= 0) close(id);
  }
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw error("HDF5: " + what + " failed");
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

}  // namespace

void write_hdf5(const std::string& path, const hdf5_diagram& d) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become chatter::error, not stderr noise
  handle file{H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw error("cannot write HDF5 file '" + path + "'");
  const auto k = static_cast<hsize_t>(d.kappa.size());
  const std::vector<hsize_t> grid{k, static_cast<hsize_t>(d.initial_conditions), static_cast<hsize_t>(d.record)};
  write_dataset(file.id, "/kappa", H5T_NATIVE_DOUBLE, {k}, d.kappa);
  write_dataset(file.id, "/flight_time", H5T_NATIVE_DOUBLE, grid, d.flight_time);
  write_dataset(file.id, "/phase", H5T_NATIVE_DOUBLE, grid, d.phase);
  write_dataset(file.id, "/w", H5T_NATIVE_DOUBLE, grid, d.w);
  write_dataset(file.id, "/event", H5T_NATIVE_INT8, grid, d.event);
  if (!d.proven.empty()) {
    write_dataset(file.id, "/proven", H5T_NATIVE_INT8, {k, static_cast<hsize_t>(d.initial_conditions)}, d.proven);
  }
  for (const auto& [key, value] : d.attributes) {
    handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    check(H5Tset_size(type.id, value.size() + 1), "string type");
    handle space{H5Screate(H5S_SCALAR), H5Sclose};
    handle attr{H5Acreate2(file.id, key.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(H5Awrite(attr.id, type.id, value.c_str()), "attribute " + key);
  }
}

hdf5_diagram read_hdf5(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw error("cannot read HDF5 file '" + path + "'");
  hdf5_diagram d;
  std::vector<hsize_t> dims;
  d.kappa = read_dataset<double>(file.id, "/kappa", H5T_NATIVE_DOUBLE, dims);
  d.flight_time = read_dataset<double>(file.id, "/flight_time", H5T_NATIVE_DOUBLE, dims);
  d.initial_conditions = static_cast<std::int64_t>(dims.at(1));
  d.record = static_cast<std::int64_t>(dims.at(2));
  d.phase = read_dataset<double>(file.id, "/phase", H5T_NATIVE_DOUBLE, dims);
  d.w = read_dataset<double>(file.id, "/w", H5T_NATIVE_DOUBLE, dims);
  d.event = read_dataset<std::int8_t>(file.id, "/event", H5T_NATIVE_INT8, dims);
  if (H5Lexists(file.id, "/proven", H5P_DEFAULT) > 0) {
    d.proven = read_dataset<std::int8_t>(file.id, "/proven", H5T_NATIVE_INT8, dims);
  }
  return d;
}

}  // namespace chatter

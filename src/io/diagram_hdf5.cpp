#include "chatter/io/diagram_hdf5.hpp"

#include "hdf5_file.hpp"

namespace chatter {

void write_hdf5(const std::string& path, const hdf5_diagram& d) {
  const hdf5::handle file = hdf5::create_file(path);
  const auto k = static_cast<hsize_t>(d.kappa.size());
  const std::vector<hsize_t> grid{k, static_cast<hsize_t>(d.initial_conditions), static_cast<hsize_t>(d.record)};
  hdf5::write_dataset(file.id, "/kappa", H5T_NATIVE_DOUBLE, {k}, d.kappa);
  hdf5::write_dataset(file.id, "/flight_time", H5T_NATIVE_DOUBLE, grid, d.flight_time);
  hdf5::write_dataset(file.id, "/phase", H5T_NATIVE_DOUBLE, grid, d.phase);
  hdf5::write_dataset(file.id, "/w", H5T_NATIVE_DOUBLE, grid, d.w);
  hdf5::write_dataset(file.id, "/event", H5T_NATIVE_INT8, grid, d.event);
  if (!d.proven.empty()) {
    hdf5::write_dataset(file.id, "/proven", H5T_NATIVE_INT8, {k, static_cast<hsize_t>(d.initial_conditions)}, d.proven);
  }
  hdf5::write_attributes(file.id, d.attributes);
}

hdf5_diagram read_hdf5(const std::string& path) {
  const hdf5::handle file = hdf5::open_file(path);
  hdf5_diagram d;
  std::vector<hsize_t> dims;
  d.kappa = hdf5::read_dataset<double>(file.id, "/kappa", H5T_NATIVE_DOUBLE, dims);
  d.flight_time = hdf5::read_dataset<double>(file.id, "/flight_time", H5T_NATIVE_DOUBLE, dims);
  d.initial_conditions = static_cast<std::int64_t>(dims.at(1));
  d.record = static_cast<std::int64_t>(dims.at(2));
  d.phase = hdf5::read_dataset<double>(file.id, "/phase", H5T_NATIVE_DOUBLE, dims);
  d.w = hdf5::read_dataset<double>(file.id, "/w", H5T_NATIVE_DOUBLE, dims);
  d.event = hdf5::read_dataset<std::int8_t>(file.id, "/event", H5T_NATIVE_INT8, dims);
  if (H5Lexists(file.id, "/proven", H5P_DEFAULT) > 0) {
    d.proven = hdf5::read_dataset<std::int8_t>(file.id, "/proven", H5T_NATIVE_INT8, dims);
  }
  return d;
}

}  // namespace chatter

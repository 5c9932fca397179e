#include "chatter/io/return_map_hdf5.hpp"

#include "hdf5_file.hpp"

namespace chatter {

void write_hdf5(const std::string& path, const hdf5_return_map& m) {
  const auto nr = static_cast<hsize_t>(m.r.size()), nk = static_cast<hsize_t>(m.kappa.size());
  if (m.kappa_hat_below.size() != nr || m.kappa_hat_above.size() != nr || m.cell.size() != nr * nk ||
      m.R.size() != nr * nk || m.period.size() != nr * nk || m.tau_inf.size() != nr * nk ||
      m.digits.size() != nr * nk) {
    throw error("internal: a return map's datasets disagree in size");
  }
  const hdf5::handle file = hdf5::create_file(path);
  const std::vector<hsize_t> grid{nr, nk};
  hdf5::write_dataset(file.id, "/r", H5T_NATIVE_DOUBLE, {nr}, m.r);
  hdf5::write_dataset(file.id, "/kappa", H5T_NATIVE_DOUBLE, {nk}, m.kappa);
  hdf5::write_dataset(file.id, "/kappa_hat_below", H5T_NATIVE_DOUBLE, {nr}, m.kappa_hat_below);
  hdf5::write_dataset(file.id, "/kappa_hat_above", H5T_NATIVE_DOUBLE, {nr}, m.kappa_hat_above);
  hdf5::write_dataset(file.id, "/cell", H5T_NATIVE_INT8, grid, m.cell);
  hdf5::write_dataset(file.id, "/R", H5T_NATIVE_INT64, grid, m.R);
  hdf5::write_dataset(file.id, "/period", H5T_NATIVE_INT64, grid, m.period);
  hdf5::write_dataset(file.id, "/tau_inf", H5T_NATIVE_DOUBLE, grid, m.tau_inf);
  hdf5::write_dataset(file.id, "/digits", H5T_NATIVE_INT32, grid, m.digits);
  hdf5::write_attributes(file.id, m.attributes);
}

hdf5_return_map read_hdf5_return_map(const std::string& path) {
  const hdf5::handle file = hdf5::open_file(path);
  hdf5_return_map m;
  std::vector<hsize_t> dims;
  m.r = hdf5::read_dataset<double>(file.id, "/r", H5T_NATIVE_DOUBLE, dims);
  m.kappa = hdf5::read_dataset<double>(file.id, "/kappa", H5T_NATIVE_DOUBLE, dims);
  m.kappa_hat_below = hdf5::read_dataset<double>(file.id, "/kappa_hat_below", H5T_NATIVE_DOUBLE, dims);
  m.kappa_hat_above = hdf5::read_dataset<double>(file.id, "/kappa_hat_above", H5T_NATIVE_DOUBLE, dims);
  m.cell = hdf5::read_dataset<std::int8_t>(file.id, "/cell", H5T_NATIVE_INT8, dims);
  m.R = hdf5::read_dataset<std::int64_t>(file.id, "/R", H5T_NATIVE_INT64, dims);
  m.period = hdf5::read_dataset<std::int64_t>(file.id, "/period", H5T_NATIVE_INT64, dims);
  m.tau_inf = hdf5::read_dataset<double>(file.id, "/tau_inf", H5T_NATIVE_DOUBLE, dims);
  m.digits = hdf5::read_dataset<std::int32_t>(file.id, "/digits", H5T_NATIVE_INT32, dims);
  return m;
}

}  // namespace chatter

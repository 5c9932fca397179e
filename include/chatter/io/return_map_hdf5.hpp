#pragma once
// The map of proven return numbers (analysis/return_map.hpp) in HDF5 (Debian's libhdf5):
// datasets /r [NR] and /kappa [NK] (the grid's decimals, nearest double), /kappa_hat_below and
// /kappa_hat_above [NR] (kappa_hat's proven bracket rounded outwards to double), and per cell
// [NR][NK]: /cell (int8, the map_cell code), /R and /period (int64, -1 where not returned),
// /tau_inf (double, the midpoint; NaN where not returned) and /digits (int32, the working digits
// of the deciding run, 0 where not computed); the run's settings as string attributes of the
// root group.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace chatter {

struct hdf5_return_map {
  std::vector<double> r;
  std::vector<double> kappa;
  std::vector<double> kappa_hat_below;
  std::vector<double> kappa_hat_above;
  std::vector<std::int8_t> cell;
  std::vector<std::int64_t> R;
  std::vector<std::int64_t> period;
  std::vector<double> tau_inf;
  std::vector<std::int32_t> digits;
  std::vector<std::pair<std::string, std::string>> attributes;
};

// Throws chatter::error if the file cannot be written or read.
void write_hdf5(const std::string& path, const hdf5_return_map& m);
hdf5_return_map read_hdf5_return_map(const std::string& path);

}  // namespace chatter

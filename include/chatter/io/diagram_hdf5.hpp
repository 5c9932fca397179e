#pragma once
// Brute-force diagrams in HDF5 (Debian's libhdf5), for runs too large for CSV:
// datasets /kappa [K] and /flight_time, /phase, /w [K][M][R] (double) and
// /event [K][M][R] (int8, the chatter::event code), with the run's settings as
// string attributes of the root group. Values are stored as double whatever the
// precision of the run. A proven diagram (bifurcation --precision auto) adds /proven [K][M]
// (int8: 1 where the trajectory is proven, 0 where it is undecided and its values are NaN).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace chatter {

struct hdf5_diagram {
  std::vector<double> kappa;
  std::int64_t initial_conditions = 0;
  std::int64_t record = 0;
  std::vector<double> flight_time;
  std::vector<double> phase;
  std::vector<double> w;
  std::vector<std::int8_t> event;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::int8_t> proven;  // [K][M]; empty: not a proven diagram
};

// Throws chatter::error if the file cannot be written or read.
void write_hdf5(const std::string& path, const hdf5_diagram& d);
hdf5_diagram read_hdf5(const std::string& path);

}  // namespace chatter

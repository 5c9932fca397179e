#pragma once
// chatter return-map: the return numbers R(kappa, r) proven on balls over a grid of kappa and r,
// with the threshold kappa_hat(r) that bounds them below.
#include <cstdint>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct return_map_options {
  std::string r;      // one value or a grid A:B:N
  std::string kappa;  // one value or a grid A:B:N, each > 1
  std::int64_t max_impacts = 1000;
  int max_digits = 20000;
  int threads = 0;
  std::string out;   // CSV, or HDF5 if it ends in .h5
  std::string rows;  // CSV, one row per r
  std::string plot;
};

void setup_return_map(CLI::App& app, return_map_options& options);
void run_return_map(const return_map_options& options, std::ostream& out);

}  // namespace chatter::cli

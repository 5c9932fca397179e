#pragma once
// chatter return-number: the return number R(kappa) of the detachment trajectory (Fig. 12),
// each value with its reliability from a second, higher precision, or proven on balls (auto).
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct return_number_options {
  std::string r;
  std::string kappa;  // one value or a grid A:B:N
  std::int64_t max_impacts = 10000;
  std::string precision = "double,quad";
  int max_digits = 20000;  // --precision auto: the ladder's last rung
  int threads = 0;
  std::string part;  // K/M: one block of the grid
  std::string plot;
  std::string out;
};

void setup_return_number(CLI::App& app, return_number_options& options);
// app: the subcommand, which tells the options given from the defaults.
void run_return_number(const return_number_options& options, std::ostream& out, const CLI::App& app);

}  // namespace chatter::cli

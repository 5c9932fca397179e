#pragma once
// chatter threshold: kappa_hat(r), where the chattering of the detachment trajectory stops
// coming to rest within its period; one r or the curve over a grid.
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct threshold_options {
  std::string r;  // one value or a grid A:B:N
  std::string precision = "quad";
  int digits = 0;          // significant digits to bisect to (0: what the precision supports; 30 with auto)
  int max_digits = 20000;  // --precision auto: the ladder's last rung
  int threads = 0;
  std::string part;  // K/M: one block of the grid
  std::string plot;
  std::string out;
};

void setup_threshold(CLI::App& app, threshold_options& options);
// app: the subcommand, which tells the options given from the defaults.
void run_threshold(const threshold_options& options, std::ostream& out, const CLI::App& app);

}  // namespace chatter::cli

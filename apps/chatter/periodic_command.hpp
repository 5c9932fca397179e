#pragma once
// chatter periodic: period-1 orbits with integer flight times, their stability and bifurcation values.
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct periodic_options {
  std::string r;
  std::string kappa;  // empty: the table of bifurcation values
  int n_max = 5;
  std::string orbit;  // P:M, with --from: Newton's method for P^P(x) = x + (M, 0)
  std::string from;   // TAU,W
  std::string plot;
};

void setup_periodic(CLI::App& app, periodic_options& options);
void run_periodic(const periodic_options& options, std::ostream& out);

}  // namespace chatter::cli

#pragma once
// chatter classify: the share of a brute-force diagram's trajectories that are scattered (the
// dark region), periodic or at zero flight time in their recorded window.
#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct classify_options {
  std::vector<std::string> diagrams;  // CSV files written by chatter bifurcation
  std::string kappa_min = "0";
  int max_period = 5;
  std::string tolerance = "1e-6";
};

void setup_classify(CLI::App& app, classify_options& options);
void run_classify(const classify_options& options, std::ostream& out);

}  // namespace chatter::cli

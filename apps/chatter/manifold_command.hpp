#pragma once
// chatter manifold: the invariant manifold from the detachment point (paper, section 5; Figs. 8, 9).
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

#include "curve_output.hpp"

namespace chatter::cli {

struct manifold_options {
  std::string kappa;
  std::string r;
  int levels = 50;
  std::string seed_distance = "1e-3";
  curve_option_text curve;
  std::string precision = "double";
  std::string plot;
};

void setup_manifold(CLI::App& app, manifold_options& options);
void run_manifold(const manifold_options& options, std::ostream& out);

}  // namespace chatter::cli

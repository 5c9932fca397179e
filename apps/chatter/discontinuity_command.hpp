#pragma once
// chatter discontinuity: the sets B^k and F^k and where they cross (paper, section 6; Figs. 13, 14, 17).
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

#include "curve_output.hpp"

namespace chatter::cli {

struct discontinuity_options {
  std::string kappa;
  std::string r;
  int k = 10;
  int k_f = 0;  // 0: as k
  std::string sets = "BF";
  int manifold_levels = 0;
  curve_option_text curve;
  std::string precision = "double";
  int threads = 0;
  std::string crossings;
  std::string plot;
};

void setup_discontinuity(CLI::App& app, discontinuity_options& options);
void run_discontinuity(const discontinuity_options& options, std::ostream& out);

}  // namespace chatter::cli

#pragma once
// chatter icr: the invariant chattering region, membership and its pre-images (paper, section 5; Figs. 10, 11).
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct icr_options {
  std::string kappa;
  std::string r;
  int levels = 0;  // 0: enough for r (chattering_region_levels)
  bool test = false;
  int preimages = -1;  // -1: no grid
  std::string grid = "480x240";
  std::string w_max = "1";
  std::string precision = "double";
  int threads = 0;
  std::string plot;
};

void setup_icr(CLI::App& app, icr_options& options);
void run_icr(const icr_options& options, std::istream& in, std::ostream& out);

}  // namespace chatter::cli

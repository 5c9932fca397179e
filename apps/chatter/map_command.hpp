#pragma once
// chatter map: one exact step of P (or P^-1) for each state read from standard input.
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct map_options {
  std::string kappa;
  std::string r;
  bool inverse = false;
  std::string precision = "double";
  std::string plot;
};

void setup_map(CLI::App& app, map_options& options);
void run_map(const map_options& options, std::istream& in, std::ostream& out);

}  // namespace chatter::cli

#pragma once
// chatter bifurcation: brute-force diagrams over a kappa grid (paper, section 4).
#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct bifurcation_options {
  std::string kappa;  // A:B:N
  std::string r;
  std::int64_t transient = 1000;
  std::int64_t record = 10;
  std::int64_t ics = 10;
  std::string zeno = "resolve";
  std::string precision = "double";
  int max_digits = 20000;  // the ladder's last rung, --precision auto
  int threads = 0;
  std::int64_t seed = 1;
  std::string out;
  std::string plot;
};

void setup_bifurcation(CLI::App& app, bifurcation_options& options);
void run_bifurcation(const bifurcation_options& options, std::ostream& out, const CLI::App& app);

}  // namespace chatter::cli

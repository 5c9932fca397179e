#pragma once
// chatter orbit: the impact sequence from one initial state.
#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct orbit_options {
  std::string kappa;
  std::string r;
  std::string tau = "0";
  std::string w = "1";
  std::int64_t impacts = 0;
  bool inverse = false;
  bool summary = false;
  std::string zeno = "resolve";
  std::string plot;
  std::string precision = "double";
  int max_digits = 20000;  // --precision auto: the ladder's last rung
};

void setup_orbit(CLI::App& app, orbit_options& options);
// app: the subcommand, which tells the options given from the defaults.
void run_orbit(const orbit_options& options, std::ostream& out, const CLI::App& app);

}  // namespace chatter::cli

#pragma once
// chatter simulate: the motion in time, exact (event-driven) or by Moreau's time-stepping.
#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct simulate_options {
  std::string method = "event";
  std::string kappa;
  std::string r;
  std::string h = "1e-4";
  std::string t_end;
  std::string x0 = "0";
  std::string v0 = "0";
  std::string t0 = "0";
  bool plot_gap = false;
  std::string zeno = "resolve";
  std::int64_t samples = 2000;
  std::string out;
  std::string impacts;
  std::string plot;
  bool summary = false;
  bool intervals = false;
  std::string g;          // dimensional output: gravity [m/s^2]
  std::string omega;      // and excitation frequency [rad/s]
  std::string amplitude;  // table amplitude A [m]: with --g and --omega, instead of --kappa
};

void setup_simulate(CLI::App& app, simulate_options& options);
void run_simulate(const simulate_options& options, std::ostream& out, const CLI::App& app);

}  // namespace chatter::cli

#pragma once
// chatter accumulations: the accumulation points one orbit meets under each --zeno policy.
#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct accumulations_options {
  std::string kappa;
  std::string r;
  std::string tau = "0";
  std::string w = "1";
  std::int64_t impacts = 0;
  std::string zeno = "resolve,stall,underflow";
  std::string precision = "double";
};

void setup_accumulations(CLI::App& app, accumulations_options& options);
void run_accumulations(const accumulations_options& options, std::ostream& out);

}  // namespace chatter::cli

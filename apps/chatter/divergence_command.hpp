#pragma once
// chatter divergence: where one orbit computed in lower precisions parts from a reference.
#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct divergence_options {
  std::string kappa;
  std::string r;
  std::string tau = "0";
  std::string w = "1";
  std::int64_t impacts = 0;
  std::string zeno = "resolve";
  std::string precision = "double,long-double,quad";  // LOW[,LOW...]
  std::string against = "mpfr50";
  std::string thresholds = "1e-6,1e-2";
};

void setup_divergence(CLI::App& app, divergence_options& options);
void run_divergence(const divergence_options& options, std::ostream& out);

}  // namespace chatter::cli

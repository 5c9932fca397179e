#pragma once
// chatter lambda: the lambda-map f, its fixed point lambda_inf and the invariant parabola.
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace chatter::cli {

struct lambda_options {
  std::string r;
  std::string kappa;  // with it: the invariant parabola of that kappa
  int table = 0;      // rows of f(lambda) instead of the summary
  std::string plot;
};

void setup_lambda(CLI::App& app, lambda_options& options);
void run_lambda(const lambda_options& options, std::ostream& out);

}  // namespace chatter::cli

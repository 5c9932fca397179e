#include "cli_support.hpp"

#include <istream>

namespace chatter::cli {

void add_precision_option(CLI::App& app, std::string& precision) {
  app.add_option("--precision", precision, "Real type of the computation and of parsing the input")
      ->check(CLI::IsMember(precision_names))
      ->capture_default_str();
}

std::vector<std::string> read_lines(std::istream& in) {
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace chatter::cli

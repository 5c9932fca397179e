#include "chatter/io/state_text.hpp"

#include <utility>

#include "chatter/error.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/real_types.hpp"

namespace chatter {

std::vector<std::string> read_lines(std::istream& in, const text_limits& limits) {
  std::vector<std::string> lines;
  std::string line;
  // Read by characters, so a line without end stops at the limit instead of filling memory.
  for (int c = in.get(); c != std::char_traits<char>::eof(); c = in.get()) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(std::move(line));
      line.clear();
      if (lines.size() > limits.max_lines) {
        throw error("standard input: more than " + std::to_string(limits.max_lines) + " lines");
      }
      continue;
    }
    if (line.size() == limits.max_line_length) {
      throw error("line " + std::to_string(lines.size() + 1) + ": longer than " +
                  std::to_string(limits.max_line_length) + " characters");
    }
    line.push_back(static_cast<char>(c));
  }
  if (!line.empty()) {
    // A last line without its newline counts against the limit too.
    if (lines.size() == limits.max_lines) {
      throw error("standard input: more than " + std::to_string(limits.max_lines) + " lines");
    }
    if (line.back() == '\r') line.pop_back();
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

template <real_number Real>
std::vector<impact_state<Real>> parse_states(const std::vector<std::string>& lines) {
  std::vector<impact_state<Real>> states;
  states.reserve(lines.size());
  bool first = true;  // the header may only be the first line that is not blank
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    if (line.empty()) continue;
    const bool header_allowed = std::exchange(first, false);
    if (header_allowed && line == "tau,w") continue;
    const std::string where = "line " + std::to_string(i + 1);
    const auto comma = line.find(',');
    if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos) {
      throw error(where + ": '" + std::string(line) + "' is not of the form tau,w");
    }
    auto value = [&](std::string_view name, std::string_view text) {
      try {
        return parse_real<Real>(trim(text));
      } catch (const error& e) {
        throw error(where + ": " + std::string(name) + ": " + e.what());
      }
    };
    const Real tau = value("tau", line.substr(0, comma));
    const Real w = value("w", line.substr(comma + 1));
    if (w < Real(0) || is_negative_decimal(trim(line.substr(comma + 1))))
      throw error(where + ": w '" + std::string(trim(line.substr(comma + 1))) + "': w must be >= 0");
    states.push_back({tau, w});
  }
  return states;
}

template std::vector<impact_state<double>> parse_states(const std::vector<std::string>&);
template std::vector<impact_state<long double>> parse_states(const std::vector<std::string>&);
template std::vector<impact_state<quad>> parse_states(const std::vector<std::string>&);
template std::vector<impact_state<mpfr50>> parse_states(const std::vector<std::string>&);

}  // namespace chatter

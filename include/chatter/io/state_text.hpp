#pragma once
// States 'tau,w' as text, one per line: the reader behind every command that takes
// states on standard input. The input is bounded (line length, number of lines), so
// no stream, however long or however broken, makes the reader grow without limit.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "chatter/model/state.hpp"
#include "chatter/real.hpp"

namespace chatter {

struct text_limits {
  std::size_t max_line_length = 1000;  // characters of one line, '\r' included
  std::size_t max_lines = 10000000;    // lines, blank ones included
};

// The stream split into lines ('\r' at a line's end removed). Throws chatter::error naming the
// line and the limit when a line is longer or there are more lines than the limits allow.
std::vector<std::string> read_lines(std::istream& in, const text_limits& limits = {});

// Spaces and tabs removed at both ends.
std::string_view trim(std::string_view s);

// The states of the lines: 'tau,w' (spaces around either allowed), an optional header 'tau,w'
// first, blank lines skipped; tau finite, w finite and >= 0, both parsed at the full precision
// of Real. Errors name the line (1-based) and the rule.
template <real_number Real>
std::vector<impact_state<Real>> parse_states(const std::vector<std::string>& lines);

}  // namespace chatter

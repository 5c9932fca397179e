// The state reader on arbitrary bytes: read_lines with small limits, then parse_states in
// double and quad. Only chatter::error may escape; every parsed state is finite with w >= 0,
// and the states written back with format_real parse to the very same values.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/io/state_text.hpp"
#include "chatter/real_types.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace chatter;
using fuzz::check;

// Small limits, so that the fuzzer reaches both of them with short inputs.
constexpr text_limits limits{64, 32};

template <class Real>
bool same_value(const Real& a, const Real& b) {
  using boost::multiprecision::signbit;
  using std::signbit;
  return a == b && signbit(a) == signbit(b);
}

template <class Real>
bool parse_and_check(const std::vector<std::string>& lines) {
  const std::string name(precision_name<Real>());
  std::vector<impact_state<Real>> states;
  try {
    states = parse_states<Real>(lines);
  } catch (const error&) {
    return false;
  }
  std::size_t content = 0;  // lines that are neither blank nor the header
  bool first = true;
  for (const std::string& l : lines) {
    const std::string_view t = trim(l);
    if (t.empty()) continue;
    if (!(std::exchange(first, false) && t == "tau,w")) ++content;
  }
  check(states.size() == content,
        name + ": " + std::to_string(states.size()) + " states from " + std::to_string(content) + " lines of content");
  std::vector<std::string> printed;
  for (const impact_state<Real>& s : states) {
    check(is_finite(s.tau) && is_finite(s.w), name + ": a state that is not finite");
    check(!(s.w < Real(0)), name + ": a state with w < 0");
    printed.push_back(format_real(s.tau) + "," + format_real(s.w));
  }
  std::vector<impact_state<Real>> again;
  try {
    again = parse_states<Real>(printed);
  } catch (const error& e) {
    fuzz::fail(name + ": the printed states do not parse: " + e.what());
  }
  check(again.size() == states.size(), name + ": the printed states are another number of states");
  for (std::size_t i = 0; i < states.size(); ++i) {
    check(same_value(again[i].tau, states[i].tau) && same_value(again[i].w, states[i].w),
          name + ": '" + printed[i] + "' parses to another state");
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> lines;
  try {
    lines = read_lines(in, limits);
  } catch (const error&) {
    return 0;
  }
  check(lines.size() <= limits.max_lines, "read_lines: more lines than the limit");
  std::size_t characters = 0;
  for (const std::string& l : lines) {
    check(l.size() <= limits.max_line_length, "read_lines: a line longer than the limit");
    check(l.find('\n') == std::string::npos, "read_lines: a line with a newline in it");
    characters += l.size();
  }
  check(characters <= size, "read_lines: more characters out than in");
  const bool in_double = parse_and_check<double>(lines);
  const bool in_quad = parse_and_check<quad>(lines);
  // quad's range holds double's: whatever double accepts, quad accepts.
  check(!in_double || in_quad, "accepted in double but not in quad");
  return 0;
}

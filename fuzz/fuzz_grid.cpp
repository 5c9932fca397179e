// parse_grid on arbitrary text, in double and quad. Only chatter::error may escape; an
// accepted grid follows the documented rules: 1 <= N <= 1e9, A and B finite, A = B when
// N = 1 and A < B otherwise, and its N values are finite, run from A to B without going
// down, and stay within [A, B] up to the rounding of B - A.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/io/grid_text.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/real_types.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace chatter;
using fuzz::check;

template <class Real>
bool check_grid(std::string_view text) {
  linear_grid<Real> g;
  try {
    g = parse_grid<Real>(text);
  } catch (const error&) {
    return false;
  }
  const std::string where = "'" + std::string(text) + "' in " + std::string(precision_name<Real>());
  check(g.n >= 1 && g.n <= 1000000000, where + ": N out of [1, 1e9]");
  check(is_finite(g.first) && is_finite(g.last), where + ": an end that is not finite");
  if (g.n == 1) {
    check(g.first == g.last, where + ": N = 1 with A != B");
  } else {
    check(g.first < g.last, where + ": A < B does not hold");
  }
  // Values at both ends and a few between; B - A rounds once, so the last value is within
  // a few units of rounding of B.
  using std::abs;
  using std::max;
  const Real slack = 4 * epsilon<Real>() * max(abs(g.first), abs(g.last));
  check(g[0] == g.first, where + ": the first value is not A");
  std::vector<std::int64_t> indices;
  const std::int64_t step = g.n > 64 ? g.n / 61 : 1;
  for (std::int64_t i = 0; i < g.n; i += step) indices.push_back(i);
  if (indices.back() != g.n - 1) indices.push_back(g.n - 1);
  Real previous = g.first;
  for (const std::int64_t i : indices) {
    const Real v = g[i];
    check(is_finite(v), where + ": value " + std::to_string(i) + " is not finite");
    check(!(v < previous), where + ": the values go down at " + std::to_string(i));
    check(v >= g.first - slack && v <= g.last + slack, where + ": value " + std::to_string(i) + " outside [A, B]");
    previous = v;
  }
  check(abs(g[g.n - 1] - g.last) <= slack, where + ": the last value is not B");
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // The two precisions need not agree: A and B may be equal as doubles and not as quads.
  check_grid<double>(text);
  check_grid<quad>(text);
  return 0;
}

#pragma once
// Parameter grids as text: "A:B:N", the form the command line takes.
#include <cstdint>
#include <string>
#include <string_view>

#include "chatter/error.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/real.hpp"
#include "chatter/sweep/grid.hpp"

namespace chatter {

// "A:B:N" -> the grid; throws chatter::error naming the text and the rule.
template <real_number Real>
linear_grid<Real> parse_grid(std::string_view text) {
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string_view::npos ? c1 : text.find(':', c1 + 1);
  const std::string t(text);
  if (c2 == std::string_view::npos || text.find(':', c2 + 1) != std::string_view::npos) {
    throw error("'" + t + "' is not of the form A:B:N");
  }
  const Real a = parse_real<Real>(text.substr(0, c1));
  const Real b = parse_real<Real>(text.substr(c1 + 1, c2 - c1 - 1));
  const std::string_view count = text.substr(c2 + 1);
  std::int64_t n = 0;
  for (char ch : count) {
    if (ch < '0' || ch > '9') throw error("'" + t + "': N must be a whole number from 1 to 1e9");
    n = 10 * n + (ch - '0');
    if (n > 1000000000) throw error("'" + t + "': N must be a whole number from 1 to 1e9");
  }
  if (count.empty() || n < 1) throw error("'" + t + "': N must be a whole number from 1 to 1e9");
  if (n == 1 && !(a == b)) throw error("'" + t + "': with N = 1, A and B must be equal");
  if (n > 1 && !(a < b)) throw error("'" + t + "': the range must run upwards, A < B");
  // operator[] forms (B - A) i before dividing by N - 1: that product must stay finite, or the
  // values come out infinite or NaN (-1e308:1e308:3 in double).
  if (n > 1 && !is_finite(Real((b - a) * Real(n - 1)))) {
    throw error("'" + t + "': (B - A) (N - 1) overflows this precision");
  }
  return {a, b, n};
}

}  // namespace chatter

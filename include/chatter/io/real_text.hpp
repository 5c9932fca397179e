#pragma once
// Decimal text <-> real numbers at the full precision of the type: quad and
// MPFR values are parsed from the text itself, never through double.
#include <string>
#include <string_view>

#include "chatter/real.hpp"

namespace chatter {

// A finite decimal number: [+-] digits [. digits] [e|E [+-] digits]. Throws
// chatter::error naming the text and the rule for anything else (nan, inf,
// hex, trailing characters, a value outside the type's range).
template <real_number Real>
Real parse_real(std::string_view text);

// Shortest form that round-trips the type: 17 significant digits for double,
// 21 for long double, 36 for quad, 52 for mpfr50 (printf's %g style).
template <real_number Real>
std::string format_real(const Real& x);

// Whether text has the decimal syntax above.
bool is_decimal_syntax(std::string_view text);

// Whether decimal text names a value below zero: a '-' before a mantissa with a nonzero digit.
// Rules such as w >= 0 hold for the number as typed: '-1e-400' is negative in every precision,
// although double rounds it to -0 (and quad '-1e-5000').
bool is_negative_decimal(std::string_view text);

// The leading part two decimals share (a correct truncation of every number between them, in the
// same notation) and its significant digits: ("1.2234", 5) for 1.22346 and 1.22347.
struct decimal_prefix {
  std::string text;
  int digits = 0;
};
decimal_prefix common_decimal_prefix(const std::string& a, const std::string& b);

}  // namespace chatter

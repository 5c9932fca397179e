// parse_real and format_real in double, long double, quad and mpfr50 on arbitrary text:
// a text is accepted iff it has the decimal syntax and its value is in the type's range;
// what is accepted is finite, agrees with the other precisions, and round-trips through
// format_real. Only chatter::error may escape the parser.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include <boost/multiprecision/mpfr.hpp>

#include "chatter/error.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/real_types.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace chatter;
using fuzz::check;

// floor(log10 |x|) of a text with the decimal syntax, from its digits alone (the exponent
// saturates far beyond every type's range); INT64_MIN for zero.
std::int64_t decimal_magnitude(std::string_view t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::int64_t position = 0;  // power of ten of the first nonzero digit, before the exponent
  bool found = false;
  std::int64_t integer_digits = 0;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
    if (!found && t[i] != '0') found = true;
    if (found) ++integer_digits;
  }
  if (found) position = integer_digits - 1;
  if (i < t.size() && t[i] == '.') {
    ++i;
    std::int64_t k = 0;
    for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
      ++k;
      if (!found && t[i] != '0') {
        found = true;
        position = -k;
      }
    }
  }
  if (!found) return std::numeric_limits<std::int64_t>::min();
  std::int64_t exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    const bool negative = t[i] == '-';
    if (t[i] == '+' || t[i] == '-') ++i;
    for (; i < t.size(); ++i) exponent = std::min<std::int64_t>(exponent * 10 + (t[i] - '0'), 1000000000000LL);
    if (negative) exponent = -exponent;
  }
  return position + exponent;
}

template <class Real>
struct outcome {
  bool accepted = false;
  Real value{};
};

template <class Real>
outcome<Real> parse(std::string_view text) {
  try {
    return {true, parse_real<Real>(text)};
  } catch (const error&) {
    return {};
  }
}

template <class Real>
bool same_value(const Real& a, const Real& b) {
  using boost::multiprecision::signbit;
  using std::signbit;
  return a == b && signbit(a) == signbit(b);
}

// The checks that hold for every type; max10 = floor(log10 of the largest finite value),
// min10 = floor(log10 of the smallest positive value) (or a huge negative number when the
// type has no practical bottom).
template <class Real>
outcome<Real> check_type(std::string_view text, bool syntax, std::int64_t magnitude, std::int64_t max10,
                         std::int64_t min10) {
  const std::string name(precision_name<Real>());
  const std::string quoted = "'" + std::string(text) + "' in " + name;
  const outcome<Real> o = parse<Real>(text);
  if (o.accepted) {
    check(syntax, quoted + ": accepted without the decimal syntax");
    check(is_finite(o.value), quoted + ": accepted a value that is not finite");
    check(magnitude <= max10, quoted + ": accepted a value beyond the type's range");
    if (magnitude < min10 - 1) check(o.value == Real(0), quoted + ": far below the range yet not zero");
    // The shortest round-trip form is decimal syntax and gives the same value back.
    const std::string printed = format_real(o.value);
    check(is_decimal_syntax(printed), quoted + ": format_real gave '" + printed + "'");
    const outcome<Real> again = parse<Real>(printed);
    check(again.accepted && same_value(again.value, o.value),
          quoted + ": format_real gave '" + printed + "', which parses to another value");
  } else if (syntax) {
    // Rejected decimal text must be out of range (overflow; underflow rounds to zero).
    check(magnitude >= max10, quoted + ": rejected although it is within range");
  }
  return o;
}

// x and y within one step of the type's spacing (conversion from mpfr50 rounds twice).
template <class Builtin>
bool adjacent(Builtin x, Builtin y) {
  return x == y || std::nextafter(x, std::numeric_limits<Builtin>::infinity()) == y ||
         std::nextafter(x, -std::numeric_limits<Builtin>::infinity()) == y;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const bool syntax = is_decimal_syntax(text);
  const std::int64_t magnitude = syntax ? decimal_magnitude(text) : 0;
  constexpr std::int64_t far_below = std::numeric_limits<std::int64_t>::min() / 2;
  // MPFR's default exponent range: 2^emax bits.
  const auto mpfr_max10 = static_cast<std::int64_t>(static_cast<double>(mpfr_get_emax()) * 0.30102999566398120);

  const auto d = check_type<double>(text, syntax, magnitude, 308, -324);
  const auto ld = check_type<long double>(text, syntax, magnitude, 4932, -4951);
  const auto q = check_type<quad>(text, syntax, magnitude, 4932, -4966);
  const auto m = check_type<mpfr50>(text, syntax, magnitude, mpfr_max10, far_below);

  // The ranges nest: double within long double and quad, those within MPFR's.
  if (d.accepted) check(ld.accepted && q.accepted && m.accepted, "'" + std::string(text) + "': double only");
  if (ld.accepted || q.accepted) check(m.accepted, "'" + std::string(text) + "': not accepted by mpfr50");
  if (m.accepted) {
    // Each type's value is the mpfr50 value rounded to it (up to the second rounding).
    if (d.accepted) {
      check(adjacent(d.value, m.value.convert_to<double>()),
            "'" + std::string(text) + "': double " + format_real(d.value) + " vs mpfr50 " + format_real(m.value));
    }
    if (ld.accepted) {
      check(adjacent(ld.value, m.value.convert_to<long double>()),
            "'" + std::string(text) + "': long double " + format_real(ld.value) + " vs mpfr50 " + format_real(m.value));
    }
    if (q.accepted) {
      // quad's 36 digits parsed in mpfr50: within one quad ulp (2^-112 relative) of the
      // mpfr50 value, plus half of quad's smallest subnormal for values below its normal range.
      const mpfr50 via_text(format_real(q.value));
      const mpfr50 tolerance =
          abs(m.value) * mpfr50(std::ldexp(1.0, -111)) + mpfr50(std::numeric_limits<quad>::denorm_min().str(40));
      check(abs(via_text - m.value) <= tolerance,
            "'" + std::string(text) + "': quad " + format_real(q.value) + " vs mpfr50 " + format_real(m.value));
    }
  }
  return 0;
}

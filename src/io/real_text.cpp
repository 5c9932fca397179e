#include "chatter/io/real_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <ios>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "chatter/error.hpp"
#include "chatter/real_types.hpp"

namespace chatter {

bool is_decimal_syntax(std::string_view t) {
  std::size_t i = 0;
  auto digits = [&] {
    std::size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    return i - start;
  };
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

bool is_negative_decimal(std::string_view text) {
  if (text.empty() || text.front() != '-') return false;
  for (const char ch : text.substr(1)) {
    if (ch == 'e' || ch == 'E') break;
    if (ch >= '1' && ch <= '9') return true;
  }
  return false;
}

namespace {

void check_syntax(std::string_view text) {
  if (!is_decimal_syntax(text)) {
    throw error("'" + std::string(text) + "' is not a finite decimal number");
  }
}

template <class Real>
Real checked_range(Real x, std::string_view text) {
  if (!is_finite(x)) {
    throw error("'" + std::string(text) + "' is outside the range of " + std::string(precision_name<Real>()));
  }
  return x;
}

template <class Builtin>
Builtin parse_builtin(std::string_view text) {
  check_syntax(text);
  std::string_view body = text;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);  // from_chars takes no '+'
  Builtin x{};
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), x);
  if (ec == std::errc::result_out_of_range) {
    // from_chars refuses underflow; strtod gives the subnormal or zero it rounds
    // to, and infinity on overflow, which checked_range rejects.
    const std::string copy(body);
    if constexpr (std::is_same_v<Builtin, double>) {
      x = std::strtod(copy.c_str(), nullptr);
    } else {
      x = std::strtold(copy.c_str(), nullptr);
    }
  }
  if (end != body.data() + body.size()) throw error("'" + std::string(text) + "' is not a finite decimal number");
  return checked_range(x, text);
}

}  // namespace

template <>
double parse_real<double>(std::string_view text) {
  return parse_builtin<double>(text);
}

template <>
long double parse_real<long double>(std::string_view text) {
  return parse_builtin<long double>(text);
}

template <>
quad parse_real<quad>(std::string_view text) {
  check_syntax(text);
  return checked_range(quad(std::string(text)), text);
}

namespace {

// floor(log10 |x|) of decimal text, saturating far beyond every type's range (+-10^12);
// 0 for a zero. MPFR 4.2 overflows its exponent on text such as '0.0000000000001e-324...0'
// (a huge negative exponent after leading zeros) and returns infinity for what is zero, so
// values far outside MPFR's range (2^+-(2^30) is about 10^+-323228497) are decided here.
long long decimal_magnitude(std::string_view t) {
  constexpr long long cap = 1000000000000LL;
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  long long position = 0;  // power of ten of the first nonzero digit, before the exponent
  bool nonzero = false;
  long long integer_digits = 0;
  for (; i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])); ++i) {
    if (t[i] != '0') nonzero = true;
    if (nonzero) integer_digits = std::min(integer_digits + 1, cap);
  }
  if (nonzero) position = integer_digits - 1;
  if (i < t.size() && t[i] == '.') {
    long long k = 0;
    for (++i; i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])); ++i) {
      k = std::min(k + 1, cap);
      if (!nonzero && t[i] != '0') {
        nonzero = true;
        position = -k;
      }
    }
  }
  if (!nonzero) return 0;
  long long exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    const bool negative = i < t.size() && t[i] == '-';
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    for (; i < t.size(); ++i) exponent = std::min(exponent * 10 + (t[i] - '0'), cap);
    if (negative) exponent = -exponent;
  }
  return position + exponent;
}

template <class Mpfr>
Mpfr parse_mpfr(std::string_view text) {
  check_syntax(text);
  constexpr long long far = 2000000000LL;  // beyond MPFR's exponent range either way
  const long long magnitude = decimal_magnitude(text);
  if (magnitude < -far) return text.front() == '-' ? Mpfr(-0.0) : Mpfr(0);  // underflow, as strtod
  if (magnitude > far) return checked_range(Mpfr(std::numeric_limits<double>::infinity()), text);
  return checked_range(Mpfr(std::string(text)), text);
}

}  // namespace

template <>
mpfr50 parse_real<mpfr50>(std::string_view text) {
  return parse_mpfr<mpfr50>(text);
}

template <>
mpfr_dynamic parse_real<mpfr_dynamic>(std::string_view text) {
  return parse_mpfr<mpfr_dynamic>(text);
}

template <>
std::string format_real<double>(const double& x) {
  return fmt::format("{:.17g}", x);
}

template <>
std::string format_real<long double>(const long double& x) {
  return fmt::format("{:.21g}", x);
}

template <>
std::string format_real<quad>(const quad& x) {
  return x.str(round_trip_digits<quad>(), std::ios_base::fmtflags{});
}

namespace {

// Boost 1.74 writes MPFR's -0 as "0", which parses back to +0: the sign is written here, as
// double, long double and quad write it.
template <class Mpfr>
std::string format_mpfr(const Mpfr& x) {
  if (x == 0 && boost::multiprecision::signbit(x)) return "-0";
  return x.str(round_trip_digits<Mpfr>(), std::ios_base::fmtflags{});
}

}  // namespace

template <>
std::string format_real<mpfr50>(const mpfr50& x) {
  return format_mpfr(x);
}

}  // namespace chatter

namespace chatter {

template <>
std::string format_real<mpfr_dynamic>(const mpfr_dynamic& x) {
  return format_mpfr(x);
}

decimal_prefix common_decimal_prefix(const std::string& a, const std::string& b) {
  std::size_t n = 0;
  while (n < a.size() && n < b.size() && a[n] == b[n] && a[n] != 'e') ++n;
  decimal_prefix out{a.substr(0, n), 0};
  bool leading = true;
  for (char c : out.text) {
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++out.digits;
  }
  while (!out.text.empty() && out.text.back() == '.') out.text.pop_back();
  return out;
}

}  // namespace chatter

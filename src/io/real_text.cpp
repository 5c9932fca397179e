#include "chatter/io/real_text.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <type_traits>
#include <ios>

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

template <>
mpfr50 parse_real<mpfr50>(std::string_view text) {
  check_syntax(text);
  return checked_range(mpfr50(std::string(text)), text);
}

template <>
mpfr_dynamic parse_real<mpfr_dynamic>(std::string_view text) {
  check_syntax(text);
  return checked_range(mpfr_dynamic(std::string(text)), text);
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

template <>
std::string format_real<mpfr50>(const mpfr50& x) {
  return x.str(round_trip_digits<mpfr50>(), std::ios_base::fmtflags{});
}

}  // namespace chatter

namespace chatter {

template <>
std::string format_real<mpfr_dynamic>(const mpfr_dynamic& x) {
  return x.str(round_trip_digits<mpfr_dynamic>(), std::ios_base::fmtflags{});
}

}  // namespace chatter

#pragma once
// Precisions chosen at run time for the commands that compare two of them
// (return-number) or need more digits than the fixed types (threshold):
// double, long-double, quad, mpfr50 and mpfr:D, MPFR with D decimal digits.
#include <cstdint>
#include <string>
#include <string_view>

#include "chatter/error.hpp"
#include "chatter/real_types.hpp"

namespace chatter::cli {

// A precision named on the command line: the type and, for mpfr:D, the digits.
struct precision_choice {
  std::string name;  // double, long-double, quad, mpfr50 or mpfr
  unsigned digits10 = 0;  // mpfr:D and mpfr50 (50); 0 for the fixed types
};

inline constexpr unsigned mpfr_digits_min = 20;
inline constexpr unsigned mpfr_digits_max = 100000;

// "double" | "long-double" | "quad" | "mpfr50" | "mpfr:D"; option names the option in errors.
inline precision_choice parse_precision_choice(std::string_view option, std::string_view text) {
  const std::string t(text);
  if (text == "double" || text == "long-double" || text == "quad") return {t, 0};
  if (text == "mpfr50") return {"mpfr", 50};
  if (text.substr(0, 5) == "mpfr:") {
    const std::string_view digits = text.substr(5);
    std::uint64_t d = 0;
    bool ok = !digits.empty() && digits.size() <= 7;
    for (char c : digits) ok = ok && c >= '0' && c <= '9';
    if (ok) {
      for (char c : digits) d = 10 * d + static_cast<std::uint64_t>(c - '0');
    }
    if (!ok || d < mpfr_digits_min || d > mpfr_digits_max) {
      throw error(std::string(option) + " '" + t + "': mpfr:D needs a whole number of digits D from " +
                  std::to_string(mpfr_digits_min) + " to " + std::to_string(mpfr_digits_max));
    }
    return {"mpfr", static_cast<unsigned>(d)};
  }
  throw error(std::string(option) + " '" + t + "' is not one of double, long-double, quad, mpfr50, mpfr:D");
}

// Calls f.template operator()<Real>() with the type of the choice (mpfr: mpfr_dynamic; the
// caller sets its digits with precision_scope).
template <class F>
decltype(auto) with_precision_choice(const precision_choice& p, F&& f) {
  if (p.name == "double") return f.template operator()<double>();
  if (p.name == "long-double") return f.template operator()<long double>();
  if (p.name == "quad") return f.template operator()<quad>();
  return f.template operator()<mpfr_dynamic>();
}

// Significand bits of the choice.
inline int precision_choice_bits(const precision_choice& p) {
  if (p.name == "double") return 53;
  if (p.name == "long-double") return 64;
  if (p.name == "quad") return 113;
  return static_cast<int>(boost::multiprecision::detail::digits10_2_2(p.digits10));
}

}  // namespace chatter::cli

#pragma once
// The real types by name, as every front end spells them: double, long-double, quad, mpfr50, and
// where a computation allows them mpfr:D (MPFR with D decimal digits, set at run time) and auto
// (balls, proven). Bits come from std::numeric_limits, never assumed.
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "chatter/real_types.hpp"

namespace chatter {

struct precision_kind {
  const char* name;
  int bits;
};

inline const precision_kind fixed_precisions[] = {
    {"double", std::numeric_limits<double>::digits},
    {"long-double", std::numeric_limits<long double>::digits},
    {"quad", std::numeric_limits<quad>::digits},
    {"mpfr50", std::numeric_limits<mpfr50>::digits},
};

inline constexpr unsigned mpfr_digits_min = 20;
inline constexpr unsigned mpfr_digits_max = 100000;

struct precision_forms {
  bool mpfr_digits = false;  // mpfr:D
  bool proven = false;       // auto
};

// A precision named by the user.
struct precision_choice {
  std::string name;       // a fixed_precisions name, "mpfr" (mpfr:D) or "auto"
  unsigned digits10 = 0;  // mpfr:D: D; mpfr50: 50
  int bits = 0;           // significand bits (0 for auto)
  bool proven() const { return name == "auto"; }
};

// "NAME 'x' is not one of double, long-double, quad, mpfr50[, mpfr:D][, auto]" for other names.
precision_choice parse_precision(std::string_view name, std::string_view text, precision_forms forms);
// mpfr50 as mpfr:50, for the computations that run MPFR with its digits set at run time only.
precision_choice as_runtime_mpfr(precision_choice p);
// The names a computation accepts, comma-separated.
std::string precision_help(precision_forms forms);
// LOW,HIGH of a comparison: LOW double, long-double or quad; HIGH with more bits (mpfr:D allowed).
std::pair<precision_choice, precision_choice> parse_precision_pair(std::string_view name, std::string_view text);

// Calls f.template operator()<Real>() with the type of the choice; mpfr:D only where the
// computation allows it (Dynamic), as mpfr_dynamic whose digits the caller sets.
template <bool Dynamic = false, class F>
decltype(auto) with_precision(const precision_choice& p, F&& f) {
  if (p.name == "double") return f.template operator()<double>();
  if (p.name == "long-double") return f.template operator()<long double>();
  if (p.name == "quad") return f.template operator()<quad>();
  if constexpr (Dynamic) {
    if (p.name == "mpfr") return f.template operator()<mpfr_dynamic>();
  }
  if (p.name == "mpfr50") return f.template operator()<mpfr50>();
  throw std::logic_error("with_precision: '" + p.name + "' was not checked by parse_precision");
}

}  // namespace chatter

#include "chatter/io/precision_text.hpp"

#include <boost/multiprecision/detail/digits.hpp>

#include "chatter/error.hpp"
#include "chatter/io/argument_text.hpp"

namespace chatter {

precision_choice parse_precision(std::string_view option, std::string_view text, precision_forms forms) {
  for (const precision_kind& k : fixed_precisions) {
    if (text == k.name) return {k.name, text == "mpfr50" ? 50U : 0U, k.bits};
  }
  if (forms.proven && text == "auto") return {"auto", 0, 0};
  const std::string t(text);
  if (forms.mpfr_digits && text.substr(0, 5) == "mpfr:") {
    const std::string digits(text.substr(5));
    if (!whole_number_error(digits, mpfr_digits_min, mpfr_digits_max).empty()) {
      throw error(std::string(option) + " '" + t + "': mpfr:D needs a whole number of digits D from " +
                  std::to_string(mpfr_digits_min) + " to " + std::to_string(mpfr_digits_max));
    }
    const auto d = static_cast<unsigned>(std::stoul(digits));
    return {"mpfr", d, static_cast<int>(boost::multiprecision::detail::digits10_2_2(d))};
  }
  throw error(std::string(option) + " '" + t + "' is not one of " + precision_help(forms));
}

precision_choice as_runtime_mpfr(precision_choice p) {
  if (p.name == "mpfr50") p.name = "mpfr";
  return p;
}

std::string precision_help(precision_forms forms) {
  std::string list;
  for (const precision_kind& k : fixed_precisions) list += std::string(list.empty() ? "" : ", ") + k.name;
  if (forms.mpfr_digits) list += ", mpfr:D";
  if (forms.proven) list += ", auto";
  return list;
}

std::pair<precision_choice, precision_choice> parse_precision_pair(std::string_view option, std::string_view text) {
  const std::string name(option);
  const std::string t(text);
  const auto comma = text.find(',');
  if (comma == std::string_view::npos) {
    throw error(name + " '" + t + "': give two precisions LOW,HIGH, for example double,quad, or auto");
  }
  const precision_choice low = parse_precision(option, text.substr(0, comma), {});
  precision_choice high = parse_precision(option, text.substr(comma + 1), {.mpfr_digits = true});
  high = as_runtime_mpfr(high);
  if (low.name == "mpfr50") throw error(name + " '" + t + "': LOW must be double, long-double or quad");
  if (high.bits <= low.bits) throw error(name + " '" + t + "': HIGH must have more bits than LOW");
  return {low, high};
}

}  // namespace chatter

#include "chatter/io/argument_text.hpp"

#include <algorithm>
#include <charconv>

namespace chatter {

std::string whole_number_error(const std::string& text, std::int64_t lo, std::int64_t hi) {
  const std::string rule =
      "'" + text + "' is not a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  const std::string_view digits = !text.empty() && text[0] == '-' ? std::string_view(text).substr(1) : text;
  if (digits.empty() || (digits.size() > 1 && digits[0] == '0')) return rule;
  for (char c : digits) {
    if (c < '0' || c > '9') return rule;
  }
  std::int64_t x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || x < lo || x > hi) return rule;
  return {};
}

std::int64_t parse_whole(std::string_view name, const std::string& text, std::int64_t lo, std::int64_t hi) {
  const std::string why = whole_number_error(text, lo, hi);
  if (!why.empty()) throw error(std::string(name) + ": " + why);
  return std::stoll(text);
}

std::int64_t check_whole(std::string_view name, std::int64_t value, std::int64_t lo, std::int64_t hi) {
  return parse_whole(name, std::to_string(value), lo, hi);
}

std::size_t parse_choice(std::string_view name, std::string_view text, std::initializer_list<std::string_view> names) {
  std::size_t i = 0;
  std::string list;
  for (std::string_view n : names) {
    if (text == n) return i;
    list += (list.empty() ? "" : ", ") + std::string(n);
    ++i;
  }
  throw error(std::string(name) + ": '" + std::string(text) + "' is not one of " + list);
}

static_assert(to_string(zeno_policy::resolve) == zeno_policy_names[0] &&
              to_string(zeno_policy::stall) == zeno_policy_names[1] &&
              to_string(zeno_policy::underflow) == zeno_policy_names[2]);

std::string argument_name(argument_style style, std::string_view words) {
  std::string name(words);
  if (style == argument_style::option) return "--" + name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

zeno_policy parse_zeno_policy(std::string_view name, std::string_view text) {
  const std::size_t i = parse_choice(name, text, {zeno_policy_names[0], zeno_policy_names[1], zeno_policy_names[2]});
  return static_cast<zeno_policy>(i);
}

}  // namespace chatter

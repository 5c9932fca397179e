#include "cli_support.hpp"


namespace chatter::cli {

void add_precision_option(CLI::App& app, std::string& precision, bool with_auto) {
  std::vector<std::string> names = precision_names;
  if (with_auto) names.push_back("auto");
  app.add_option("--precision", precision,
                 with_auto ? "Real type of the computation and of parsing the input, or auto: proven on balls"
                           : "Real type of the computation and of parsing the input")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
}

std::vector<decimal_parameter> parse_decimal_values(std::string_view option, const std::string& text, bool grid_allowed,
                                                    bool (*valid)(const ball&), const char* rule) {
  const std::string name(option);
  std::vector<decimal_parameter> values;
  if (grid_allowed && text.find(':') != std::string::npos) {
    linear_grid<double> g{0, 0, 1};
    try {
      g = parse_grid<double>(text);  // the form, N and its rules
    } catch (const error& e) {
      throw error(name + ": " + e.what());
    }
    if (g.n > max_decimal_grid) {
      throw error(name + " '" + text + "': at most " + std::to_string(max_decimal_grid) +
                  " values with --precision auto (each is a proof of its own)");
    }
    const auto c1 = text.find(':');
    const auto c2 = text.find(':', c1 + 1);
    values = decimal_grid(text.substr(0, c1), text.substr(c1 + 1, c2 - c1 - 1), g.n);
  } else {
    parse_option<double>(option, text);  // the decimal syntax
    values = {{text, text, 0, 1}};
  }
  // Decimals of n digits are told apart from each other and from the bounds of the rules with about 3.4 n bits.
  const precision_scope<ball> scope(static_cast<unsigned>(text.size() + 20));
  const ball first = ball::from_decimal(values.front().first);
  const ball last = ball::from_decimal(values.front().last);
  if (!valid(first) || !valid(last)) throw error(name + " '" + text + "': " + rule);
  if (values.size() > 1 && !(first < last)) throw error(name + " '" + text + "': the range must run upwards, A < B");
  return values;
}

bool valid_r_enclosure(const ball& r) { return parameters<ball>::valid_r(r); }
bool lifts_off_enclosure(const ball& kappa) { return kappa > ball(1); }

}  // namespace chatter::cli

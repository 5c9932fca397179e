#include "options.hpp"

#include <charconv>

#include <fmt/format.h>

namespace chatter::cli {

namespace {

CLI::Validator whole_number(std::int64_t lo, std::int64_t hi) {
  return {[lo, hi](std::string& text) { return whole_number_error(text, lo, hi); },
          "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]"};
}

const CLI::Validator not_empty{
    [](std::string& text) { return text.empty() ? std::string("an empty value") : std::string(); }, ""};

}  // namespace

CLI::Option* add_count(CLI::App& app, const std::string& name, std::int64_t& value, std::int64_t lo, std::int64_t hi,
                       const std::string& help) {
  return app.add_option(name, value, help)->check(whole_number(lo, hi));
}

CLI::Option* add_count(CLI::App& app, const std::string& name, int& value, int lo, int hi, const std::string& help) {
  return app.add_option(name, value, help)->check(whole_number(lo, hi));
}

CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& value, const std::string& help) {
  return app.add_option(name, value, help)->check(not_empty);
}

CLI::Option* add_inputs(CLI::App& app, const std::string& name, std::vector<std::string>& value,
                        const std::string& help) {
  return app.add_option(name, value, help)->check(not_empty);
}

std::vector<std::string> list_parts(std::string_view option, const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (parts.back().empty()) {
      throw error((option.empty() ? "" : std::string(option) + " ") + "'" + text +
                  "': a list A[,B...] has no empty part");
    }
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

CLI::Option* add_choice(CLI::App& app, const std::string& name, std::string& value,
                        const std::vector<std::string>& names, const std::string& help) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return app.add_option(name, value, help)
      ->check(CLI::Validator(
          [names, list](std::string& text) {
            for (const std::string& n : names) {
              if (text == n) return std::string();
            }
            return "'" + text + "' is not one of " + list;
          },
          "{" + list + "}"));
}

CLI::Option* add_kappa(CLI::App& app, std::string& value, const std::string& help) {
  return add_text(app, "--kappa", value, help);
}

CLI::Option* add_r(CLI::App& app, std::string& value, const std::string& help) {
  return add_text(app, "--r", value, help);
}

CLI::Option* add_threads(CLI::App& app, int& value, const std::string& what) {
  return add_count(app, "--threads", value, 0, max_threads,
                   "Threads" + (what.empty() ? "" : " for " + what) +
                       ", 0 to 1024 (default 0: all cores); the result does not depend on it");
}

CLI::Option* add_part(CLI::App& app, std::string& value, const std::string& items) {
  return add_text(app, "--part", value,
                  "K/M: only the K-th of M consecutive blocks of the " + items +
                      " (the blocks' rows, joined in order, are the whole output)");
}

sweep_part parse_part(const std::string& text, std::int64_t n, const std::string& items) {
  if (text.empty()) return {};
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw error("--part '" + text + "': expected K/M, the K-th of M blocks (1 <= K <= M)");
  sweep_part p;
  p.m = parse_whole("--part", text.substr(slash + 1), 1, 1000000);
  p.k = parse_whole("--part", text.substr(0, slash), 1, p.m);
  if (p.m > n) {
    throw error("--part '" + text + "': " + std::to_string(p.m) + " blocks of " + std::to_string(n) + " " + items +
                ": at most one block per value");
  }
  return p;
}

void reject_plot_of_part(const std::string& plot, const sweep_part& part) {
  if (!plot.empty() && !part.whole()) {
    throw error("--plot '" + plot + "': draws the whole sweep, not a --part (draw it from the joined output)");
  }
}

namespace {
const std::vector<std::string> zeno_names(std::begin(zeno_policy_names), std::end(zeno_policy_names));
}  // namespace

CLI::Option* add_zeno(CLI::App& app, std::string& value, const std::string& help) {
  return add_choice(app, "--zeno", value, zeno_names, help)->capture_default_str();
}

CLI::Option* add_zeno_list(CLI::App& app, std::string& value, const std::string& help) {
  return app.add_option("--zeno", value, help)
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              for (const std::string& part : list_parts("", text)) {
                bool known = false;
                for (const std::string& n : zeno_names) known = known || part == n;
                if (!known) return "'" + part + "' is not one of resolve, stall, underflow";
              }
              return std::string();
            } catch (const error& e) {
              return std::string(e.what());
            }
          },
          "{resolve, stall, underflow}[,...]"))
      ->capture_default_str();
}

zeno_policy zeno_policy_named(std::string_view name) { return parse_zeno_policy("--zeno", name); }

CLI::Option* add_output(CLI::App& app, const std::string& name, std::string& value, const std::string& help) {
  return add_text(app, name, value, help);
}

std::string figure_rule(const std::string& path) {
  auto stem_with = [&](const std::string& e) {
    const auto slash = path.find_last_of('/');
    const std::size_t base = slash == std::string::npos ? 0 : slash + 1;
    return path.size() > base + e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (stem_with(".png") || stem_with(".svg")) return {};
  return "'" + path + "': a figure's file name must be a name ending in .png or .svg";
}

CLI::Option* add_figure(CLI::App& app, std::string& value, const std::string& help) {
  return app.add_option("--plot", value, help)->check(CLI::Validator(figure_rule, "FILE.png|FILE.svg"));
}

CLI::Option* add_max_digits(CLI::App& app, int& value, const std::string& when) {
  return add_count(app, "--max-digits", value, min_ladder_digits, max_ladder_digits,
                   when + ": the most decimal digits the ladder tries (" + std::to_string(min_ladder_digits) + " to " +
                       std::to_string(max_ladder_digits) + ")")
      ->capture_default_str();
}

std::string r_point_error(const std::string& text, std::int64_t points, double r, const std::string& why) {
  return points == 1 ? fmt::format("--r '{}': {}", text, why) : fmt::format("--r '{}' at r = {}: {}", text, r, why);
}

void reject_if_given(const CLI::App& app, const std::string& option, bool unused, const std::string& why) {
  if (unused && app.count(option) > 0) throw error(option + ": " + why);
}

CLI::Option* add_precision(CLI::App& app, std::string& value, precision_forms forms) {
  std::string help = "Real type of the computation and of parsing the input: " + precision_help(forms);
  if (forms.mpfr_digits) help += " (MPFR with D decimal digits)";
  if (forms.proven) help += "; auto: proven on balls";
  return app.add_option("--precision", value, help)
      ->check(CLI::Validator(
          [forms](std::string& text) {
            try {
              parse_precision("", text, forms);
              return std::string();
            } catch (const error& e) {
              return std::string(e.what()).substr(1);  // without the empty option name's space
            }
          },
          "PRECISION"))
      ->capture_default_str();
}

}  // namespace chatter::cli

#include "classify_command.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <ostream>
#include <string_view>

#include <fmt/format.h>

#include "chatter/analysis/window_classification.hpp"
#include "chatter/io/state_text.hpp"
#include "options.hpp"

namespace chatter::cli {

void setup_classify(CLI::App& app, classify_options& o) {
  add_inputs(app, "diagrams", o.diagrams, "Diagram CSV files as chatter bifurcation writes them")->required();
  add_text(app, "--kappa-min", o.kappa_min, "Classify only the trajectories with kappa >= this")->capture_default_str();
  add_count(app, "--max-period", o.max_period, 1, 1000, "Longest period tried, in impacts (1 to 1000)")
      ->capture_default_str();
  add_text(app, "--tolerance", o.tolerance, "Flight times within this (> 0) agree; at most this is zero flight time")
      ->capture_default_str();
  app.footer(
      "Reads each diagram ('kappa,ic,n,flight_time,phase,w,event', the rows of one trajectory together,\n"
      "n = 1..record) and classifies each trajectory with kappa >= --kappa-min by its recorded flight times:\n"
      "at zero flight time if all are at most --tolerance (an accumulation point), else periodic if for some\n"
      "period p <= --max-period (p < record) each flight time agrees within --tolerance with the one p impacts\n"
      "later, else scattered (the dark region of the paper's Figs. 4 and 5). Writes CSV\n"
      "'diagram,trajectories,scattered_percent,periodic_percent,zero_flight_time_percent', one row per file\n"
      "in the order given (diagram: the file's name without its folder; percentages to one decimal). Every file\n"
      "is read and checked before anything is written; a file with no trajectory at kappa >= --kappa-min is an\n"
      "error.");
}

namespace {

constexpr std::string_view diagram_header = "kappa,ic,n,flight_time,phase,w,event";
constexpr std::size_t diagram_fields = 7;

// The fields of a line split at commas.
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

std::vector<std::string> diagram_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw error("'" + path + "': cannot be read: " + std::strerror(errno));
  try {
    std::vector<std::string> lines = read_lines(in);
    if (in.bad()) throw error(std::string("reading failed: ") + std::strerror(errno));
    return lines;
  } catch (const error& e) {
    throw error("'" + path + "' " + e.what());
  }
}

// One diagram's tally. A trajectory's rows are consecutive with n = 1, 2, ...; every line that
// breaks the format is an error naming the file and the line.
window_tally classify_diagram(const std::string& path, double kappa_min, const window_rules& rules) {
  const std::vector<std::string> lines = diagram_lines(path);
  if (lines.empty() || lines[0] != diagram_header) {
    throw error("'" + path + "' line 1: expected the header '" + std::string(diagram_header) +
                "' of chatter bifurcation");
  }
  window_tally tally;
  std::vector<double> window;
  std::string key;  // kappa and ic of the trajectory being read
  bool keep = false;
  auto close = [&] {
    if (keep && !window.empty()) tally.add(classify_window<double>(window, rules));
    window.clear();
  };
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string where = "'" + path + "' line " + std::to_string(i + 1);
    const std::vector<std::string_view> f = fields(lines[i]);
    if (f.size() != diagram_fields) {
      throw error(where + ": expected " + std::to_string(diagram_fields) + " fields, found " +
                  std::to_string(f.size()));
    }
    const std::string this_key = std::string(f[0]) + "," + std::string(f[1]);
    std::int64_t n = 0;
    double kappa = 0, flight_time = 0;
    try {
      kappa = parse_real<double>(f[0]);
      n = parse_whole("n", std::string(f[2]), 1, std::numeric_limits<std::int64_t>::max());
      flight_time = parse_real<double>(f[3]);
    } catch (const error& e) {
      throw error(where + ": " + e.what());
    }
    if (this_key != key) {
      close();
      key = this_key;
      keep = kappa >= kappa_min;
    }
    if (n != static_cast<std::int64_t>(window.size()) + 1) {
      throw error(
          fmt::format("{}: n = {} where {} continues the trajectory kappa,ic = {}", where, n, window.size() + 1, key));
    }
    window.push_back(flight_time);
  }
  close();
  return tally;
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

void run_classify(const classify_options& o, std::ostream& out) {
  const double kappa_min = parse_checked<double>("--kappa-min", o.kappa_min, parameters<double>::valid_kappa,
                                                 parameters<double>::kappa_rule);
  const double tolerance = parse_checked<double>(
      "--tolerance", o.tolerance, [](double t) { return t > 0 && std::isfinite(t); }, "must be finite and > 0");
  const window_rules rules{.zero = tolerance, .max_period = o.max_period, .tolerance = tolerance};
  fmt::memory_buffer buffer;  // all files are read before anything is written
  fmt::format_to(std::back_inserter(buffer),
                 "diagram,trajectories,scattered_percent,periodic_percent,zero_flight_time_percent\n");
  for (const std::string& path : o.diagrams) {
    const window_tally t = classify_diagram(path, kappa_min, rules);
    if (t.total() == 0) throw error("'" + path + "': no trajectory with kappa >= --kappa-min " + o.kappa_min);
    fmt::format_to(std::back_inserter(buffer), "{},{},{:.1f},{:.1f},{:.1f}\n", base_name(path), t.total(),
                   t.percent(t.scattered), t.percent(t.periodic), t.percent(t.zero_flight_time));
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace chatter::cli

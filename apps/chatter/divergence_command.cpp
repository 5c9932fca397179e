#include "divergence_command.hpp"

#include <optional>
#include <ostream>
#include <vector>

#include <fmt/format.h>

#include "chatter/analysis/divergence.hpp"
#include "options.hpp"

namespace chatter::cli {

namespace {

// The states of every orbit are kept (a million mpfr50 states are about 100 MB).
constexpr std::int64_t max_compared_impacts = 1000000;

}  // namespace

void setup_divergence(CLI::App& app, divergence_options& o) {
  add_kappa(app, o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0)")->required();
  add_r(app, o.r)->required();
  add_text(app, "--tau", o.tau, "Initial impact phase (absolute)")->capture_default_str();
  add_text(app, "--w", o.w, "Initial post-impact velocity (>= 0)")->capture_default_str();
  add_count(app, "-n,--impacts", o.impacts, 1, max_compared_impacts, "Impacts to compare (1 to 1000000)")->required();
  add_zeno(app, o.zeno, "Accumulation points: resolve, stall or underflow");
  add_text(app, "--precision", o.precision,
           "Precisions compared, LOW[,LOW...]: double, long-double, quad, mpfr50; none with more bits than "
           "--against")
      ->capture_default_str();
  add_text(app, "--against", o.against, "The reference precision: double, long-double, quad, mpfr50 or mpfr:D")
      ->capture_default_str();
  add_text(app, "--thresholds", o.thresholds, "Phase differences T[,T...] (each > 0) whose first excess is reported")
      ->capture_default_str();
  app.footer(
      "Computes the orbit of -n impacts from (--tau, --w) in each precision of --precision and in --against (each\n"
      "parsing the decimals at its own precision, as chatter orbit does) and writes CSV\n"
      "'precision,against,first_impact_off_by_T...': per precision the first impact whose absolute phase differs\n"
      "from the reference's by more than T, or 'none in N' if all N impacts both computed agree within T. An\n"
      "impact only one of the two orbits reached (the other ended: rest, escape, stuck) counts as parted. A\n"
      "precision may have as many bits as --against: --precision quad --against quad is one computation twice,\n"
      "so every threshold is 'none in N'. The orbits are kept in memory: -n at most 1000000.");
}

namespace {

template <real_number Real>
std::vector<impact_state<Real>> computed_orbit(const divergence_options& o) {
  const zeno_map<Real> map(impact_map<Real>(parse_parameters<Real>(o.kappa, o.r)), zeno_policy_named(o.zeno));
  const impact_state<Real> x0{parse_option<Real>("--tau", o.tau), parse_velocity<Real>("--w", o.w)};
  return orbit_states(map, x0, o.impacts);
}

}  // namespace

void run_divergence(const divergence_options& o, std::ostream& out) {
  // Everything is read and checked before the first orbit is computed.
  const precision_choice against = as_runtime_mpfr(parse_precision("--against", o.against, {.mpfr_digits = true}));
  std::vector<precision_choice> lows;
  for (const std::string& p : list_parts("--precision", o.precision)) {
    lows.push_back(parse_precision("--precision", p, {}));
    if (lows.back().bits > against.bits) {
      throw error("--precision '" + p + "': has more bits than --against '" + o.against + "' (" +
                  std::to_string(lows.back().bits) + " > " + std::to_string(against.bits) + ")");
    }
  }
  std::vector<double> thresholds;
  const std::vector<std::string> threshold_texts = list_parts("--thresholds", o.thresholds);
  thresholds.reserve(threshold_texts.size());
  for (const std::string& t : threshold_texts) {
    thresholds.push_back(parse_checked<double>(
        "--thresholds", t, [](double x) { return x > 0 && std::isfinite(x); }, "a threshold must be finite and > 0"));
  }
  parse_parameters<double>(o.kappa, o.r);
  parse_option<double>("--tau", o.tau);
  parse_velocity<double>("--w", o.w);

  const precision_scope<mpfr_dynamic> scope(against.name == "mpfr" ? against.digits10 : 50U);
  with_precision<true>(against, [&]<class Reference>() {
    const std::vector<impact_state<Reference>> reference = computed_orbit<Reference>(o);
    fmt::memory_buffer buffer;
    fmt::format_to(std::back_inserter(buffer), "precision,against");
    for (const std::string& t : threshold_texts)
      fmt::format_to(std::back_inserter(buffer), ",first_impact_off_by_{}", t);
    buffer.push_back('\n');
    for (const precision_choice& low : lows) {
      with_precision(low, [&]<class Real>() {
        if constexpr (std::numeric_limits<Real>::digits <= std::numeric_limits<Reference>::digits ||
                      runtime_precision<Reference>::value) {
          const std::vector<impact_state<Real>> orbit = computed_orbit<Real>(o);
          const std::size_t both = std::min(orbit.size(), reference.size()) - 1;
          fmt::format_to(std::back_inserter(buffer), "{},{}", low.name, o.against);
          for (const std::optional<std::int64_t>& n : first_divergence(orbit, reference, thresholds)) {
            if (n) {
              fmt::format_to(std::back_inserter(buffer), ",{}", *n);
            } else {
              fmt::format_to(std::back_inserter(buffer), ",none in {}", both);
            }
          }
          buffer.push_back('\n');
        } else {
          throw std::logic_error("divergence: the bits were checked above");
        }
      });
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  });
}

}  // namespace chatter::cli

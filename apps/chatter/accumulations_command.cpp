#include "accumulations_command.hpp"

#include <ostream>
#include <vector>

#include <fmt/format.h>

#include "chatter/analysis/accumulation_tally.hpp"
#include "options.hpp"

namespace chatter::cli {

void setup_accumulations(CLI::App& app, accumulations_options& o) {
  add_kappa(app, o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0)")->required();
  add_r(app, o.r)->required();
  add_text(app, "--tau", o.tau, "Initial impact phase (absolute)")->capture_default_str();
  add_text(app, "--w", o.w, "Initial post-impact velocity (>= 0)")->capture_default_str();
  add_count(app, "-n,--impacts", o.impacts, 1, 1000000000000, "Impacts per policy (1 to 1e12)")->required();
  add_zeno_list(app, o.zeno, "Policies P[,P...], each resolve, stall or underflow");
  add_precision(app, o.precision);
  app.footer(
      "Iterates P from (--tau, --w) for -n impacts under each policy of --zeno, in that order, and writes CSV\n"
      "'policy,impacts_computed,accumulations,first_tau_inf,final_event': the impacts computed (fewer than -n\n"
      "when the orbit ends: stall stops at its first accumulation point, event stuck), the steps that ended in an\n"
      "accumulation point, the absolute phase tau_inf of the first ('none' without one) and the event of the\n"
      "last step (or rest, escape: what ended the orbit).");
}

void run_accumulations(const accumulations_options& o, std::ostream& out) {
  const precision_choice precision = parse_precision("--precision", o.precision, {});
  const std::vector<std::string> policies = list_parts("--zeno", o.zeno);
  with_precision(precision, [&]<class Real>() {
    const impact_map<Real> map(parse_parameters<Real>(o.kappa, o.r));
    const impact_state<Real> x0{parse_option<Real>("--tau", o.tau), parse_velocity<Real>("--w", o.w)};
    fmt::memory_buffer buffer;
    fmt::format_to(std::back_inserter(buffer), "policy,impacts_computed,accumulations,first_tau_inf,final_event\n");
    for (const std::string& policy : policies) {
      const accumulation_tally<Real> t =
          tally_accumulations(zeno_map<Real>(map, zeno_policy_named(policy)), x0, o.impacts);
      fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{}\n", policy, t.impacts, t.accumulations,
                     t.first_tau_inf ? format_real(*t.first_tau_inf) : std::string("none"), to_string(t.last));
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  });
}

}  // namespace chatter::cli

#include "orbit_command.hpp"

#include <memory>
#include <ostream>
#include <vector>

#include <fmt/format.h>

#include "chatter/analysis/proven_orbit.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {

void setup_orbit(CLI::App& app, orbit_options& o) {
  add_kappa(app, o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0)")->required();
  add_r(app, o.r)->required();
  add_text(app, "--tau", o.tau, "Initial impact phase (absolute)")->capture_default_str();
  add_text(app, "--w", o.w, "Initial post-impact velocity (>= 0)")->capture_default_str();
  add_count(app, "-n,--impacts", o.impacts, 1, 1000000000000, "Number of impacts to compute (1 to 1e12)")->required();
  app.add_flag("--inverse", o.inverse, "Iterate the backward map P^-1");
  app.add_flag("--summary", o.summary, "Write one line: impacts computed and the final state");
  add_zeno(app, o.zeno, "Accumulation points of the forward map: resolve, stall or underflow");
  add_precision(app, o.precision, {.proven = true});
  add_max_digits(app, o.max_digits);
  add_figure(app, o.plot, "Draw the impacts in the (tau mod 1, w) plane as PNG or SVG");
  app.footer(
      "Writes CSV 'n,tau,w,flight_time,event,tail_impacts', row 0 being the initial state. An accumulation point\n"
      "is one row (event 'accumulation', or 'stuck' with --zeno stall): tau is tau_inf, w = 0, flight_time the\n"
      "duration of the summed chattering tail, tail_impacts the impacts of that tail a double iteration would take\n"
      "before underflowing. The orbit ends early at events rest, escape and stuck; --summary then reports the\n"
      "impacts actually computed.\n"
      "\n"
      "--precision auto computes the orbit on balls (Arb): kappa, r, tau and w are the decimals as typed,\n"
      "enclosed at the working precision (never rounded through double); every decision of every step is made\n"
      "on enclosures, and the digits are doubled until all n steps are decided with at least 17 correct digits\n"
      "(up to --max-digits; n at most 100000). Every digit printed is proven (to one unit in the last) and each\n"
      "value is followed by its radius: 'n,tau,tau_radius,w,w_radius,flight_time,flight_time_radius,event,\n"
      "tail_impacts'. With --summary the line adds 'digits=D proven=0|1'. --zeno underflow is refused there:\n"
      "it is a floating-point artefact.");
}

namespace {

std::vector<double> reduced_phases(const std::vector<step_result<ball>>& steps, const ball& tau0) {
  std::vector<double> out{static_cast<double>(tau0) - std::floor(static_cast<double>(tau0))};
  for (const step_result<ball>& s : steps) {
    const double t = static_cast<double>(s.state.tau);
    out.push_back(t - std::floor(t));
  }
  return out;
}

void run_proven(const orbit_options& o, std::ostream& out) {
  check_proven_orbit("-n", o.impacts, "--zeno", zeno_policy_named(o.zeno), "--precision");
  proven_orbit_request q;
  q.kappa = parse_decimal_value("--kappa", o.kappa, valid_kappa_enclosure, parameters<double>::kappa_rule);
  q.r = parse_decimal_value("--r", o.r, valid_r_enclosure, parameters<double>::r_rule);
  q.tau = parse_decimal_value("--tau", o.tau, any_enclosure, "");
  q.w = parse_decimal_value("--w", o.w, valid_velocity_enclosure, velocity_rule);
  q.impacts = o.impacts;
  q.policy = zeno_policy_named(o.zeno);
  q.inverse = o.inverse;
  q.max_digits = o.max_digits;
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  const proven_orbit p = compute_proven_orbit(q);
  const precision_scope<ball> scope(static_cast<unsigned>(p.digits));
  if (figure_file) {
    std::vector<double> velocities{q.w.estimate()};
    for (const step_result<ball>& s : p.steps) velocities.push_back(static_cast<double>(s.state.w));
    double top = 0;
    for (double w : velocities) top = std::max(top, w);
    plot::figure f(fmt::format("impacts proven on balls: \u03ba = {}, r = {}, from ({}, {}), {} impacts", o.kappa, o.r,
                               o.tau, o.w, p.steps.size()),
                   {0, 1, "\u03c4 mod 1"}, {-0.02 * (top + 0.01), 1.05 * top + 0.01, "w"});
    f.points(reduced_phases(p.steps, q.tau.enclose()), velocities, {0.1, 0.25, 0.8}, 1.5);
    save_figure(f, *figure_file);
  }
  if (o.summary) {
    out << fmt::format("impacts={} tau={} w={} event={} digits={} proven={}\n", p.end.steps,
                       proven_value_text(p.end.state.tau), proven_value_text(p.end.state.w), to_string(p.end.last),
                       p.digits, p.proven ? 1 : 0);
  } else {
    fmt::memory_buffer buffer;
    fmt::format_to(
        std::back_inserter(buffer),
        "n,tau,tau_radius,w,w_radius,flight_time,flight_time_radius,event,tail_impacts\n0,{},{},{},{},0,0,start,0\n",
        o.tau, radius_text(q.tau.enclose()), o.w, radius_text(q.w.enclose()));
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      const step_result<ball>& s = p.steps[i];
      fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{},{},{},{},{}\n", i + 1, proven_value_text(s.state.tau),
                     radius_text(s.state.tau), proven_value_text(s.state.w), radius_text(s.state.w),
                     proven_value_text(s.flight_time), radius_text(s.flight_time), to_string(s.what), s.tail_impacts);
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
  if (!p.proven) std::cerr << "orbit: not proven at " << p.digits << " digits: " << p.reason << '\n';
}

}  // namespace

void run_orbit(const orbit_options& o, std::ostream& out, const CLI::App& app) {
  const precision_choice precision = parse_precision("--precision", o.precision, {.proven = true});
  reject_if_given(app, "--zeno", o.inverse, "accumulation points are met by the forward map only, not with --inverse");
  reject_if_given(app, "--max-digits", !precision.proven(), ladder_limit_rule("--precision"));
  if (precision.proven()) return run_proven(o, out);
  with_precision(precision, [&]<class Real>() {
    const impact_map<Real> map(parse_parameters<Real>(o.kappa, o.r));
    const impact_state<Real> x0{parse_option<Real>("--tau", o.tau), parse_velocity<Real>("--w", o.w)};
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    std::vector<double> phases, velocities;
    auto keep = [&](const impact_state<Real>& x) {
      if (!figure_file) return;
      using std::floor;
      phases.push_back(static_cast<double>(x.tau - floor(x.tau)));
      velocities.push_back(static_cast<double>(x.w));
    };
    auto draw = [&] {
      if (!figure_file) return;
      double top = 0;
      for (double w : velocities) top = std::max(top, w);
      plot::figure f(fmt::format("impacts: \u03ba = {}, r = {}, from ({}, {}), {} impacts", o.kappa, o.r, o.tau, o.w,
                                 velocities.size()),
                     {0, 1, "\u03c4 mod 1"}, {-0.02 * (top + 0.01), 1.05 * top + 0.01, "w"});
      f.points(phases, velocities, {0.1, 0.25, 0.8}, 1.5);
      save_figure(f, *figure_file);
    };
    const zeno_map<Real> forward(map, zeno_policy_named(o.zeno));
    progress_bar bar("orbit");
    auto report = [&](std::int64_t n) {
      if ((n & 0xFFFF) == 0) bar.update(n, o.impacts);
    };
    auto step = [&](const impact_state<Real>& x) { return o.inverse ? map.backward(x) : forward(x); };
    if (o.summary) {
      keep(x0);
      const orbit_end<Real> end =
          iterate_periodic<Real>(step, x0, o.impacts, [&](std::int64_t n, const step_result<Real>& r) {
            keep(r.state);
            report(n);
          });
      draw();
      bar.finish();
      out << fmt::format("impacts={} tau={} w={} event={}\n", end.steps, format_real(end.state.tau),
                         format_real(end.state.w), to_string(end.last));
      return;
    }
    keep(x0);
    fmt::memory_buffer buffer;
    fmt::format_to(std::back_inserter(buffer), "n,tau,w,flight_time,event,tail_impacts\n0,{},{},0,start,0\n",
                   format_real(x0.tau), format_real(x0.w));
    iterate_periodic<Real>(step, x0, o.impacts, [&](std::int64_t n, const step_result<Real>& r) {
      keep(r.state);
      report(n);
      fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{},{}\n", n, format_real(r.state.tau),
                     format_real(r.state.w), format_real(r.flight_time), to_string(r.what), r.tail_impacts);
      if (buffer.size() > (1U << 20)) {
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
      }
    });
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    draw();
  });
}

}  // namespace chatter::cli

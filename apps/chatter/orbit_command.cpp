#include "orbit_command.hpp"

#include <fmt/format.h>

#include <memory>
#include <ostream>
#include <vector>

#include "chatter/plot/figure.hpp"
#include "cli_support.hpp"
#include "output_file.hpp"

namespace chatter::cli {

void setup_orbit(CLI::App& app, orbit_options& o) {
  app.add_option("--kappa", o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0)")->required();
  app.add_option("--r", o.r, "Restitution coefficient, 0 < r < 1")->required();
  app.add_option("--tau", o.tau, "Initial impact phase (absolute)")->capture_default_str();
  app.add_option("--w", o.w, "Initial post-impact velocity (>= 0)")->capture_default_str();
  app.add_option("-n,--impacts", o.impacts, "Number of impacts to compute (>= 1)")
      ->required()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000000}));
  app.add_flag("--inverse", o.inverse, "Iterate the backward map P^-1");
  app.add_flag("--summary", o.summary, "Write one line: impacts computed and the final state");
  app.add_option("--zeno", o.zeno, "Accumulation points (forward only): resolve, stall or underflow")
      ->check(CLI::IsMember({"resolve", "stall", "underflow"}))
      ->capture_default_str();
  add_precision_option(app, o.precision);
  app.add_option("--plot", o.plot, "Draw the impacts in the (tau mod 1, w) plane as PNG or SVG");
  app.footer(
      "Writes CSV 'n,tau,w,flight_time,event,tail_impacts', row 0 being the initial state. An accumulation point\n"
      "is one row (event 'accumulation', or 'stuck' with --zeno stall): tau is tau_inf, w = 0, flight_time the\n"
      "duration of the summed chattering tail, tail_impacts the impacts of that tail a double iteration would take\n"
      "before underflowing. The orbit ends early at events rest, escape and stuck; --summary then reports the\n"
      "impacts actually computed.");
}

void run_orbit(const orbit_options& o, std::ostream& out) {
  with_precision(o.precision, [&]<class Real>() {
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
    auto step = [&](const impact_state<Real>& x) { return o.inverse ? map.backward(x) : forward(x); };
    if (o.summary) {
      keep(x0);
      const orbit_end<Real> end = iterate_periodic<Real>(
          step, x0, o.impacts, [&](std::int64_t, const step_result<Real>& r) { keep(r.state); });
      draw();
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

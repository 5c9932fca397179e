#include "orbit_command.hpp"

#include <fmt/format.h>

#include <ostream>

#include "cli_support.hpp"

namespace chatter::cli {

void setup_orbit(CLI::App& app, orbit_options& o) {
  app.add_option("--kappa", o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0)")->required();
  app.add_option("--r", o.r, "Restitution coefficient, 0 < r < 1")->required();
  app.add_option("--tau", o.tau, "Initial impact phase (absolute)")->capture_default_str();
  app.add_option("--w", o.w, "Initial post-impact velocity (>= 0)")->capture_default_str();
  app.add_option("-n,--impacts", o.impacts, "Number of impacts to compute (>= 1)")
      ->required()
      ->check(CLI::PositiveNumber);
  app.add_flag("--inverse", o.inverse, "Iterate the backward map P^-1");
  app.add_flag("--summary", o.summary, "Write one line: impacts computed and the final state");
  add_precision_option(app, o.precision);
  app.footer(
      "Writes CSV 'n,tau,w,flight_time,event', row 0 being the initial state. The orbit ends early if the ball\n"
      "comes to rest for good (event 'rest'); --summary then reports the impacts actually computed.");
}

void run_orbit(const orbit_options& o, std::ostream& out) {
  with_precision(o.precision, [&]<class Real>() {
    const impact_map<Real> map(parse_parameters<Real>(o.kappa, o.r));
    const impact_state<Real> x0{parse_option<Real>("--tau", o.tau), parse_velocity<Real>("--w", o.w)};
    const direction d = o.inverse ? direction::backward : direction::forward;
    auto step = [&](const impact_state<Real>& x) { return map.step(x, d); };
    if (o.summary) {
      const orbit_end<Real> end = iterate<Real>(step, x0, o.impacts);
      out << fmt::format("impacts={} tau={} w={} event={}\n", end.steps, format_real(end.state.tau),
                         format_real(end.state.w), to_string(end.last));
      return;
    }
    fmt::memory_buffer buffer;
    fmt::format_to(std::back_inserter(buffer), "n,tau,w,flight_time,event\n0,{},{},0,start\n", format_real(x0.tau),
                   format_real(x0.w));
    iterate<Real>(step, x0, o.impacts, [&](std::int64_t n, const step_result<Real>& r) {
      fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{}\n", n, format_real(r.state.tau),
                     format_real(r.state.w), format_real(r.flight_time), to_string(r.what));
      if (buffer.size() > (1U << 20)) {
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
      }
    });
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  });
}

}  // namespace chatter::cli

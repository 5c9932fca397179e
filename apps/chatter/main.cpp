// chatter: the command line. Each subcommand has an options struct, a setup
// function and a run function; exceptions become exit codes here alone:
// 0 success, 2 bad input (one 'error:' line on standard error), 3 internal error.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include "chatter/error.hpp"
#include "bifurcation_command.hpp"
#include "discontinuity_command.hpp"
#include "icr_command.hpp"
#include "interrupt_cleanup.hpp"
#include "lambda_command.hpp"
#include "manifold_command.hpp"
#include "map_command.hpp"
#include "orbit_command.hpp"
#include "periodic_command.hpp"
#include "return_number_command.hpp"
#include "simulate_command.hpp"
#include "threshold_command.hpp"

int main(int argc, char** argv) {
  using namespace chatter::cli;
  CLI::App app{"chatter: exact nonsmooth dynamics of the harmonically excited bouncing ball"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  map_options map;
  setup_map(*app.add_subcommand("map", "One step of the impact map P (or P^-1) for states read from stdin"), map);
  orbit_options orbit;
  CLI::App* orbit_app = app.add_subcommand("orbit", "The impact sequence from one state");
  setup_orbit(*orbit_app, orbit);
  bifurcation_options bifurcation;
  setup_bifurcation(*app.add_subcommand("bifurcation", "Brute-force bifurcation diagram over a kappa grid"), bifurcation);
  lambda_options lambda;
  setup_lambda(*app.add_subcommand("lambda", "The lambda-map, its fixed point and the invariant parabola"), lambda);
  periodic_options periodic;
  setup_periodic(*app.add_subcommand("periodic", "Period-1 orbits with integer flight times and their bifurcations"),
                 periodic);
  manifold_options manifold;
  setup_manifold(*app.add_subcommand("manifold", "The invariant manifold from the detachment point (tau_D, 0)"), manifold);
  discontinuity_options discontinuity;
  setup_discontinuity(*app.add_subcommand("discontinuity", "The discontinuity sets B^k and F^k and their crossings"),
                      discontinuity);
  icr_options icr;
  setup_icr(*app.add_subcommand("icr", "The invariant chattering region: its border, membership, pre-images"), icr);
  simulate_options simulate;
  setup_simulate(*app.add_subcommand("simulate", "The motion in time: event-driven (exact) or Moreau time-stepping"),
                 simulate);

  return_number_options return_number;
  CLI::App* return_number_app =
      app.add_subcommand("return-number", "Return number R(kappa) of the detachment trajectory, with its reliability");
  setup_return_number(*return_number_app, return_number);
  threshold_options threshold;
  CLI::App* threshold_app = app.add_subcommand("threshold", "The threshold kappa_hat(r) and its curve");
  setup_threshold(*threshold_app, threshold);

  install_interrupt_cleanup();
  try {
    app.parse(argc, argv);
    if (app.got_subcommand("map")) run_map(map, std::cin, std::cout);
    if (app.got_subcommand("orbit")) run_orbit(orbit, std::cout, *orbit_app);
    if (app.got_subcommand("simulate")) run_simulate(simulate, std::cout);
    if (app.got_subcommand("bifurcation")) run_bifurcation(bifurcation, std::cout);
    if (app.got_subcommand("periodic")) run_periodic(periodic, std::cout);
    if (app.got_subcommand("lambda")) run_lambda(lambda, std::cout);
    if (app.got_subcommand("manifold")) run_manifold(manifold, std::cout);
    if (app.got_subcommand("discontinuity")) run_discontinuity(discontinuity, std::cout);
    if (app.got_subcommand("icr")) run_icr(icr, std::cin, std::cout);
    if (app.got_subcommand("return-number")) run_return_number(return_number, std::cout, *return_number_app);
    if (app.got_subcommand("threshold")) run_threshold(threshold, std::cout, *threshold_app);
    // Output that did not reach its file is a failed run, not a silent success.
    std::cout.flush();
    if (!std::cout) throw chatter::error(std::string("writing standard output failed: ") + std::strerror(errno));
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const chatter::error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << '\n';
    return 3;
  }
}

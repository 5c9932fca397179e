// chatter: the command line. Each subcommand has an options struct, a setup
// function and a run function; exceptions become exit codes here alone:
// 0 success, 2 bad input (one 'error:' line on standard error), 3 internal error.
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "accumulations_command.hpp"
#include "bifurcation_command.hpp"
#include "build_info.hpp"
#include "chatter/error.hpp"
#include "chatter/scalar_isa.hpp"
#include "classify_command.hpp"
#include "discontinuity_command.hpp"
#include "divergence_command.hpp"
#include "icr_command.hpp"
#include "interrupt_cleanup.hpp"
#include "lambda_command.hpp"
#include "manifold_command.hpp"
#include "map_command.hpp"
#include "orbit_command.hpp"
#include "output_file.hpp"
#include "periodic_command.hpp"
#include "return_map_command.hpp"
#include "return_number_command.hpp"
#include "run_team.hpp"
#include "simulate_command.hpp"
#include "threshold_command.hpp"

namespace {

// A first argument that is neither an option nor a subcommand is named, with the choices.
void reject_unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return;
  const std::string first = argv[1];
  if (first == "-h" || first == "--help" || first == "--help-all" || first == "--version") return;
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) return;
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  if (first[0] == '-')
    throw chatter::error("'" + first + "' is not an option of chatter; give a subcommand first: " + names);
  throw chatter::error("'" + first + "' is not a subcommand; give one of " + names);
}

// Arguments no option of the subcommand takes, quoted, with where to look.
std::string unexpected_arguments(const CLI::App& app) {
  std::string where = "chatter";
  std::vector<std::string> extras = app.remaining();
  for (const CLI::App* sub : app.get_subcommands()) {
    where += " " + sub->get_name();
    for (const std::string& a : sub->remaining()) extras.push_back(a);
  }
  std::string list;
  for (const std::string& a : extras) list += (list.empty() ? "'" : ", '") + a + "'";
  return list + (extras.size() == 1 ? " is" : " are") + " not an option or value of " + where + " (see " + where +
         " --help)";
}

// An error line quotes the values it names; a value of a megabyte is shown by its ends and length.
std::string shortened(const std::string& message) {
  constexpr std::size_t longest = 80;
  std::string out;
  std::size_t i = 0;
  while (i < message.size()) {
    const std::size_t open = message.find('\'', i);
    const std::size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
    if (close == std::string::npos) {
      out += message.substr(i);
      break;
    }
    const std::size_t length = close - open - 1;
    out += message.substr(i, open + 1 - i);
    if (length > longest) {
      out += message.substr(open + 1, 40) + "..." + message.substr(close - 20, 20) + "' (" + std::to_string(length) +
             " characters";
      out += ")";
      i = close + 1;
      continue;
    }
    out += message.substr(open + 1, length + 1);
    i = close + 1;
  }
  return out.size() > 4 * longest + 200 ? out.substr(0, 4 * longest + 200) + "..." : out;
}

// CHATTER_SCALAR_ISA=baseline or x86-64-v3 chooses the build of the scalar map's steps
// (chatter/scalar_isa.hpp), to compare them: the results are the same.
void apply_scalar_isa_environment() {
  const char* name = std::getenv("CHATTER_SCALAR_ISA");
  if (name == nullptr || *name == '\0') return;
  for (const chatter::scalar_isa isa : {chatter::scalar_isa::baseline, chatter::scalar_isa::x86_64_v3}) {
    if (chatter::to_string(isa) == name) return chatter::use_scalar_map_isa(isa);
  }
  throw chatter::error(std::string("CHATTER_SCALAR_ISA='") + name + "' must be baseline or x86-64-v3");
}

int run_cli(int argc, char** argv) {
  using namespace chatter::cli;
  CLI::App app{"chatter: exact nonsmooth dynamics of the harmonically excited bouncing ball"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  app.set_version_flag("--version", version_line(), "The version and the git commit this program was built from");

  map_options map;
  setup_map(*app.add_subcommand("map", "One step of the impact map P (or P^-1) for states read from stdin"), map);
  orbit_options orbit;
  CLI::App* orbit_app = app.add_subcommand("orbit", "The impact sequence from one state");
  setup_orbit(*orbit_app, orbit);
  accumulations_options accumulations;
  setup_accumulations(
      *app.add_subcommand("accumulations", "The accumulation points one orbit meets under each --zeno policy"),
      accumulations);
  bifurcation_options bifurcation;
  CLI::App* bifurcation_app = app.add_subcommand("bifurcation", "Brute-force bifurcation diagram over a kappa grid");
  setup_bifurcation(*bifurcation_app, bifurcation);
  classify_options classify;
  setup_classify(
      *app.add_subcommand("classify", "Shares of a brute-force diagram: scattered, periodic, at zero flight time"),
      classify);
  divergence_options divergence;
  setup_divergence(
      *app.add_subcommand("divergence", "Where an orbit computed in lower precisions parts from a reference"),
      divergence);
  lambda_options lambda;
  setup_lambda(*app.add_subcommand("lambda", "The lambda-map, its fixed point and the invariant parabola"), lambda);
  periodic_options periodic;
  setup_periodic(*app.add_subcommand("periodic", "Period-1 orbits with integer flight times and their bifurcations"),
                 periodic);
  manifold_options manifold;
  setup_manifold(*app.add_subcommand("manifold", "The invariant manifold from the detachment point (tau_D, 0)"),
                 manifold);
  discontinuity_options discontinuity;
  setup_discontinuity(*app.add_subcommand("discontinuity", "The discontinuity sets B^k and F^k and their crossings"),
                      discontinuity);
  icr_options icr;
  setup_icr(*app.add_subcommand("icr", "The invariant chattering region: its border, membership, pre-images"), icr);
  simulate_options simulate;
  CLI::App* simulate_app =
      app.add_subcommand("simulate", "The motion in time: event-driven (exact) or Moreau time-stepping");
  setup_simulate(*simulate_app, simulate);

  return_number_options return_number;
  CLI::App* return_number_app =
      app.add_subcommand("return-number", "Return number R(kappa) of the detachment trajectory, with its reliability");
  setup_return_number(*return_number_app, return_number);
  threshold_options threshold;
  CLI::App* threshold_app = app.add_subcommand("threshold", "The threshold kappa_hat(r) and its curve");
  setup_threshold(*threshold_app, threshold);
  return_map_options return_map;
  setup_return_map(
      *app.add_subcommand("return-map", "Proven return numbers R(kappa, r) over a grid, above kappa_hat(r)"),
      return_map);

  install_interrupt_cleanup();
  set_invocation(argc, argv);
  try {
    reject_unknown_subcommand(app, argc, argv);
    app.parse(argc, argv);
    apply_scalar_isa_environment();
    for (const CLI::App* sub : app.get_subcommands()) require_shared_or_alone(sub->get_name());
    if (app.got_subcommand("map")) run_map(map, std::cin, std::cout);
    if (app.got_subcommand("orbit")) run_orbit(orbit, std::cout, *orbit_app);
    if (app.got_subcommand("simulate")) run_simulate(simulate, std::cout, *simulate_app);
    if (app.got_subcommand("accumulations")) run_accumulations(accumulations, std::cout);
    if (app.got_subcommand("bifurcation")) run_bifurcation(bifurcation, std::cout, *bifurcation_app);
    if (app.got_subcommand("classify")) run_classify(classify, std::cout);
    if (app.got_subcommand("divergence")) run_divergence(divergence, std::cout);
    if (app.got_subcommand("periodic")) run_periodic(periodic, std::cout);
    if (app.got_subcommand("lambda")) run_lambda(lambda, std::cout);
    if (app.got_subcommand("manifold")) run_manifold(manifold, std::cout);
    if (app.got_subcommand("discontinuity")) run_discontinuity(discontinuity, std::cout);
    if (app.got_subcommand("icr")) run_icr(icr, std::cin, std::cout);
    if (app.got_subcommand("return-number")) run_return_number(return_number, std::cout, *return_number_app);
    if (app.got_subcommand("threshold")) run_threshold(threshold, std::cout, *threshold_app);
    if (app.got_subcommand("return-map")) run_return_map(return_map, std::cout);
    // Output that did not reach its file is a failed run, not a silent success.
    std::cout.flush();
    if (!std::cout) throw chatter::error(std::string("writing standard output failed: ") + std::strerror(errno));
    // Every output complete: now, and only now, the files take their places (rank 0's alone).
    if (writes_output()) {
      publish_outputs();
    } else {
      discard_outputs();
    }
    return end_run(0, false, "");
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    const std::string line = "error: " + shortened(unexpected_arguments(app));
    std::cerr << line << '\n';
    return end_run(2, false, line);
  } catch (const CLI::ParseError& e) {
    const std::string line = "error: " + shortened(e.what());
    std::cerr << line << '\n';
    return end_run(2, false, line);
  } catch (const chatter::error& e) {
    discard_outputs();
    const std::string line = "error: " + shortened(e.what());
    std::cerr << line << '\n';
    return end_run(2, false, line);
  } catch (const std::exception& e) {
    discard_outputs();
    const std::string line = "error: internal: " + shortened(e.what());
    std::cerr << line << '\n';
    return end_run(3, true, line);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // What escapes run_cli (a failure while the options are declared) is still one line and exit 3.
  try {
    chatter::cli::join_team(argc, argv);
    return run_cli(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "error: internal: an unknown exception\n";
  }
  return 3;
}

#pragma once
// This run's processes: the program alone, or the MPI ranks when an MPI launcher (mpirun, srun)
// started it and the program was built with MPI. Every rank parses the same options and does
// the same checks; the sweeps share their items among the ranks; rank 0 alone writes standard
// output, standard error and files, so that the output is that of one process.
#include <cstdint>
#include <string>
#include <string_view>

#include "chatter/sweep/process_team.hpp"

namespace chatter::cli {

// First thing in main: joins the MPI team if launched by one, and silences the other ranks.
void join_team(int& argc, char**& argv);

// The team, or nullptr when the program runs alone.
process_team* run_team();

// This process writes the run's output: it runs alone or is rank 0.
bool writes_output();

// The threads option's count on this process, with the team for the sweep to share.
sweep_workers sweep_workers_for(int threads_option);

// Rank 0's failure in a step that it alone takes (opening its output files), made every rank's
// so that the whole team fails alike: its message, empty if it succeeded. Every rank calls it at
// the same point, outside sweeps; alone, `mine`.
std::string rank0_failure(const std::string& mine);

// The exit status of the run, after rank 0 wrote its error line if it failed: alone, `status`;
// on a team of several processes, the highest of every rank's, agreed among them before they
// leave. Another rank's internal failure, its own, first writes `line` to its standard error. A
// failure that some rank does not meet (it may be waiting for this one in a sweep) stops every
// rank instead.
int end_run(int status, bool internal, const std::string& line);

// The sweeps share their work among the processes; for any other subcommand, an error when
// several processes run.
void require_shared_or_alone(std::string_view subcommand);

// For a sweep of `items` `what` ("kappa values"): an error when there are more processes.
void require_work_for_team(std::int64_t items, std::string_view what);

}  // namespace chatter::cli

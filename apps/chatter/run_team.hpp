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

// Ends a failed run on a team of several processes, after rank 0 wrote the error line: rank 0's
// failure (with its outputs, or one every rank meets) stops every rank, since the others may be
// waiting for it in a sweep; another rank's internal failure, its own, does the same after
// writing `line` to its standard error. Returns where the run is alone, or for another rank's
// broken contract, which every rank meets alike.
void end_failed_run(int status, bool internal, const std::string& line);

// The sweeps share their work among the processes; for any other subcommand, an error when
// several processes run.
void require_shared_or_alone(std::string_view subcommand);

// For a sweep of `items` `what` ("kappa values"): an error when there are more processes.
void require_work_for_team(std::int64_t items, std::string_view what);

}  // namespace chatter::cli

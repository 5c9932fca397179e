#include "run_team.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <memory>
#include <streambuf>
#include <string>

#include "chatter/error.hpp"
#include "chatter/sweep/parallel.hpp"
#ifdef CHATTER_WITH_MPI
#include "chatter/sweep/mpi_team.hpp"
#endif

namespace chatter::cli {
namespace {

#ifdef CHATTER_WITH_MPI
// Where the other ranks' standard output and error go.
class null_buffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// The standard error of a rank other than 0, kept for its own internal failure.
std::streambuf*& real_error_stream() {
  static std::streambuf* buffer = nullptr;
  return buffer;
}
#endif

#ifdef CHATTER_WITH_MPI
using team_type = mpi_team;
#else
using team_type = process_team;  // never made
#endif

std::unique_ptr<team_type>& team() {
  static std::unique_ptr<team_type> t;
  return t;
}

}  // namespace

void join_team([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef CHATTER_WITH_MPI
  if (!mpi_team::launched()) return;
  team() = std::make_unique<mpi_team>(argc, argv);
  if (team()->rank() != 0) {
    static null_buffer silent;
    std::cout.rdbuf(&silent);
    real_error_stream() = std::cerr.rdbuf(&silent);
  }
#endif
}

std::string rank0_failure(const std::string& mine) {
#ifdef CHATTER_WITH_MPI
  if (team() && team()->size() > 1) return team()->from_rank0(mine);
#endif
  return mine;
}

int end_run(int status, [[maybe_unused]] bool internal, [[maybe_unused]] const std::string& line) {
#ifdef CHATTER_WITH_MPI
  if (!team() || team()->size() == 1) return status;
  if (team()->rank() != 0 && internal) {
    std::ostream(real_error_stream()) << line << " (rank " << team()->rank() << ")\n";
  }
  std::cerr.flush();
  // Long enough for every rank to meet an error that all meet alike (the options, a failing
  // item), far shorter than a sweep that the other ranks may be stuck in.
  constexpr std::chrono::seconds grace{5};
  return team()->agree_exit_status(status, grace);
#else
  return status;
#endif
}

process_team* run_team() { return team().get(); }

bool writes_output() { return !team() || team()->rank() == 0; }

sweep_workers sweep_workers_for(int threads_option) { return {thread_count(threads_option), run_team()}; }

void require_shared_or_alone(std::string_view subcommand) {
  constexpr std::array<std::string_view, 4> shared{"bifurcation", "return-number", "threshold", "return-map"};
  if (std::find(shared.begin(), shared.end(), subcommand) != shared.end()) return;
  if (team() && team()->size() > 1) {
    throw error(std::string(subcommand) + " runs on one process: of the subcommands, mpirun -np " +
                std::to_string(team()->size()) + " shares only bifurcation, return-number, threshold and return-map");
  }
}

void require_work_for_team(std::int64_t items, std::string_view what) {
  if (team() && team()->size() > items) {
    throw error("mpirun -np " + std::to_string(team()->size()) + ": more processes than the " + std::to_string(items) +
                " " + std::string(what) + " to share");
  }
}

}  // namespace chatter::cli

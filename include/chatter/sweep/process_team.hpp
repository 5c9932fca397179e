#pragma once
// The processes a sweep's items are shared among: MPI ranks (sweep/mpi_team.hpp), each with its
// threads. The team hands out items from one counter shared by all processes, so that a
// process that drew cheap items draws more (the cost of one kappa varies a thousandfold), and
// then exchanges the results, so that every process holds all of them, as one process alone
// would have computed them: output written by any one of them is the same for any number of
// processes and threads.
#include <cstdint>
#include <string>
#include <vector>

namespace chatter {

// What went wrong in one item of a sweep, agreed by the whole team: the failure with the lowest
// item index, so that every process (and a run on one process) reports the same.
struct item_failure {
  enum class kind { none, broken_contract, internal };
  kind what = kind::none;
  std::int64_t index = -1;
  std::string message;
};

class process_team {
 public:
  virtual ~process_team() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Starts a sweep of n items (all processes call it, in the same order of sweeps).
  virtual void begin_sweep(std::int64_t n) = 0;
  // The next unclaimed item of the sweep, or n when none is left; any thread may call it.
  virtual std::int64_t claim() = 0;
  // Every process's encoded results (all processes call it): element p is process p's bytes.
  // `failure` is this process's first failure; on return it is the team's.
  virtual std::vector<std::string> exchange(const std::string& mine, item_failure& failure) = 0;
};

// Threads of this process and, where the sweep runs on several processes, their team. Made from
// a thread count alone, a sweep runs in this process.
struct sweep_workers {
  unsigned threads = 1;
  process_team* team = nullptr;

  sweep_workers(unsigned thread_count) : threads(thread_count) {}  // NOLINT(google-explicit-constructor)
  sweep_workers(unsigned thread_count, process_team* t) : threads(thread_count), team(t) {}
  bool shared() const { return team != nullptr && team->size() > 1; }
};

}  // namespace chatter

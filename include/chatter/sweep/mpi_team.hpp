#pragma once
// The MPI ranks of a run started by mpirun (or srun) as a process_team: rank 0 keeps the counter
// of a sweep's items and, in a thread of its own, answers the other ranks' claims; results are
// exchanged by all-gathers. (One-sided atomics would need rank 0 to enter MPI to progress,
// which it does not while it computes an item.) Built as the library chatter_mpi where MPI is
// found.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "chatter/sweep/process_team.hpp"

namespace chatter {

class mpi_team final : public process_team {
 public:
  // Whether this process was started by an MPI launcher: mpirun's, PMI's or PMIx's variables.
  // Without one the program runs alone and never initialises MPI.
  static bool launched();

  // MPI_Init_thread (MPI_THREAD_SERIALIZED: on rank 0 only the claims' server calls MPI during
  // a sweep, elsewhere every call goes through the team's lock); MPI_Finalize on destruction.
  mpi_team(int& argc, char**& argv);
  ~mpi_team() override;
  mpi_team(const mpi_team&) = delete;
  mpi_team& operator=(const mpi_team&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void begin_sweep(std::int64_t n) override;
  std::int64_t claim() override;
  std::vector<std::string> exchange(const std::string& mine, item_failure& failure) override;

  // Rank 0's `mine`, given to every rank (all call it at the same point, outside sweeps).
  std::string from_rank0(std::string mine);

  // The run's exit status agreed by every rank, the highest of their `status`es, at the end of
  // a run, whether it succeeded or failed: then every rank leaves through MPI_Finalize, and
  // mpirun exits with that status. (mpirun's own teardown after MPI_Abort now and then crashes
  // or hangs; the agreement keeps MPI_Abort to the runs that need it.) A rank whose run
  // succeeded waits for the others however long they take; a failed one waits `grace` and
  // then, as when it fails inside a sweep, whose other ranks may be waiting for it there, ends
  // the whole run by MPI_Abort.
  int agree_exit_status(int status, std::chrono::milliseconds grace);

  // Ends the whole run from any rank (an error on one rank only, or a signal).
  [[noreturn]] static void abort(int status);

 private:
  void serve_claims();  // rank 0, during a sweep: until every other rank said it is done
  // The exit status's own communicator, which no sweep's collective matches (MPI's handle, kept
  // out of this header so that it compiles without mpi.h).
  struct exit_channel;
  std::unique_ptr<exit_channel> exit_;
  bool in_sweep_ = false;
  int rank_ = 0;
  int size_ = 1;
  std::int64_t n_ = 0;
  std::atomic<std::int64_t> next_{0};  // rank 0: the next unclaimed item
  std::thread server_;                 // rank 0, during a sweep
  std::mutex guard_;                   // the other ranks' MPI calls
};

}  // namespace chatter

#pragma once
// The MPI ranks of a run started by mpirun (or srun) as a process_team: items are claimed from
// a counter on rank 0 by one-sided atomics (MPI_Fetch_and_op), results exchanged by
// all-gathers. Built as the library chatter_mpi where MPI is found.
#include <cstdint>
#include <memory>
#include <mutex>

#include "chatter/sweep/process_team.hpp"

namespace chatter {

class mpi_team final : public process_team {
 public:
  // Whether this process was started by an MPI launcher: mpirun's, PMI's or PMIx's variables.
  // Without one the program runs alone and never initialises MPI.
  static bool launched();

  // MPI_Init_thread (MPI_THREAD_SERIALIZED: every MPI call goes through the team's lock);
  // MPI_Finalize on destruction.
  mpi_team(int& argc, char**& argv);
  ~mpi_team() override;
  mpi_team(const mpi_team&) = delete;
  mpi_team& operator=(const mpi_team&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void begin_sweep(std::int64_t n) override;
  std::int64_t claim() override;
  std::vector<std::string> exchange(const std::string& mine, item_failure& failure) override;

  // Ends the whole run from any rank (an error on one rank only, or a signal).
  [[noreturn]] static void abort(int status);

 private:
  struct window;
  int rank_ = 0;
  int size_ = 1;
  std::int64_t n_ = 0;
  std::mutex guard_;
  std::unique_ptr<window> counter_;
};

}  // namespace chatter

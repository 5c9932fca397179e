#include "chatter/sweep/mpi_team.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <mpi.h>

namespace chatter {

namespace {

// The messages of the claims: another rank asks, rank 0 answers with an item, a rank says it
// has claimed its last.
constexpr int claim_tag = 1;
constexpr int item_tag = 2;
constexpr int done_tag = 3;

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

struct mpi_team::exit_channel {
  MPI_Comm comm = MPI_COMM_NULL;
};

bool mpi_team::launched() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

mpi_team::mpi_team(int& argc, char**& argv) {
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_SERIALIZED) throw std::runtime_error("MPI: the library does not serve threads");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  exit_ = std::make_unique<exit_channel>();
  check(MPI_Comm_dup(MPI_COMM_WORLD, &exit_->comm), "MPI_Comm_dup");
}

mpi_team::~mpi_team() {
  if (server_.joinable()) server_.join();
  if (exit_ && exit_->comm != MPI_COMM_NULL) MPI_Comm_free(&exit_->comm);
  MPI_Finalize();
}

void mpi_team::begin_sweep(std::int64_t n) {
  const std::lock_guard<std::mutex> lock(guard_);
  MPI_Barrier(MPI_COMM_WORLD);  // the last sweep is over everywhere
  n_ = n;
  in_sweep_ = true;
  if (rank_ == 0) {
    next_ = 0;
    if (size_ > 1) server_ = std::thread([this] { serve_claims(); });
  }
}

void mpi_team::serve_claims() {
  int done = 0;
  while (done < size_ - 1) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
    if (waiting == 0) {
      // Items take milliseconds to minutes: a claim may wait this long, and the server costs
      // no core while the ranks compute.
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    char empty = 0;
    MPI_Recv(&empty, 0, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == done_tag) {
      ++done;
    } else {
      const std::int64_t i = std::min(next_.fetch_add(1), n_);
      MPI_Send(&i, 1, MPI_INT64_T, status.MPI_SOURCE, item_tag, MPI_COMM_WORLD);
    }
  }
}

std::int64_t mpi_team::claim() {
  if (rank_ == 0) return std::min(next_.fetch_add(1), n_);
  const std::lock_guard<std::mutex> lock(guard_);
  char empty = 0;
  std::int64_t i = 0;
  MPI_Send(&empty, 0, MPI_CHAR, 0, claim_tag, MPI_COMM_WORLD);
  MPI_Recv(&i, 1, MPI_INT64_T, 0, item_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return i;
}

std::vector<std::string> mpi_team::exchange(const std::string& mine, item_failure& failure) {
  const std::lock_guard<std::mutex> lock(guard_);
  // Claims are over: this rank's threads have stopped; rank 0's server stops when all have.
  if (rank_ != 0) {
    char empty = 0;
    MPI_Send(&empty, 0, MPI_CHAR, 0, done_tag, MPI_COMM_WORLD);
  } else if (server_.joinable()) {
    server_.join();
  }
  in_sweep_ = false;
  // The failure of the lowest index: every rank's, then the owner's message to all.
  const std::int64_t none = INT64_MAX;
  const std::int64_t my_index = failure.what == item_failure::kind::none ? none : failure.index;
  std::vector<std::int64_t> indices(static_cast<std::size_t>(size_));
  MPI_Allgather(&my_index, 1, MPI_INT64_T, indices.data(), 1, MPI_INT64_T, MPI_COMM_WORLD);
  int owner = -1;
  for (int p = 0; p < size_; ++p) {
    if (indices[static_cast<std::size_t>(p)] != none &&
        (owner < 0 || indices[static_cast<std::size_t>(p)] < indices[static_cast<std::size_t>(owner)])) {
      owner = p;
    }
  }
  if (owner >= 0) {
    int kind = static_cast<int>(failure.what);
    std::string message = failure.message;
    std::int64_t length = static_cast<std::int64_t>(message.size());
    MPI_Bcast(&kind, 1, MPI_INT, owner, MPI_COMM_WORLD);
    MPI_Bcast(&length, 1, MPI_INT64_T, owner, MPI_COMM_WORLD);
    message.resize(static_cast<std::size_t>(length));
    MPI_Bcast(message.data(), static_cast<int>(length), MPI_CHAR, owner, MPI_COMM_WORLD);
    failure = {static_cast<item_failure::kind>(kind), indices[static_cast<std::size_t>(owner)], message};
    return {};
  }
  // The results: sizes, then the bytes (each rank's part below 2 GiB: MPI counts are int).
  const auto my_size = static_cast<std::int64_t>(mine.size());
  std::vector<std::int64_t> sizes(static_cast<std::size_t>(size_));
  MPI_Allgather(&my_size, 1, MPI_INT64_T, sizes.data(), 1, MPI_INT64_T, MPI_COMM_WORLD);
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  std::int64_t total = 0;
  for (int p = 0; p < size_; ++p) {
    if (sizes[static_cast<std::size_t>(p)] > INT_MAX || total > INT_MAX - sizes[static_cast<std::size_t>(p)]) {
      throw std::runtime_error("MPI: the results of one sweep exceed 2 GiB (split the grid)");
    }
    counts[static_cast<std::size_t>(p)] = static_cast<int>(sizes[static_cast<std::size_t>(p)]);
    offsets[static_cast<std::size_t>(p)] = static_cast<int>(total);
    total += sizes[static_cast<std::size_t>(p)];
  }
  std::string bytes(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(mine.data(), static_cast<int>(my_size), MPI_CHAR, bytes.data(), counts.data(), offsets.data(),
                 MPI_CHAR, MPI_COMM_WORLD);
  std::vector<std::string> parts;
  parts.reserve(static_cast<std::size_t>(size_));
  for (int p = 0; p < size_; ++p) {
    parts.push_back(bytes.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(p)]),
                                 static_cast<std::size_t>(counts[static_cast<std::size_t>(p)])));
  }
  return parts;
}

std::string mpi_team::from_rank0(std::string mine) {
  const std::lock_guard<std::mutex> lock(guard_);
  auto length = static_cast<std::int64_t>(mine.size());
  MPI_Bcast(&length, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  mine.resize(static_cast<std::size_t>(length));
  MPI_Bcast(mine.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
  return mine;
}

int mpi_team::agree_exit_status(int status, std::chrono::milliseconds grace) {
  // Inside a sweep the other ranks wait in its collectives or for claims that rank 0's server
  // thread answers; MPI_THREAD_SERIALIZED leaves no room for another call beside that thread.
  if (in_sweep_) abort(status);
  int agreed = status;
  MPI_Request request = MPI_REQUEST_NULL;
  check(MPI_Iallreduce(&status, &agreed, 1, MPI_INT, MPI_MAX, exit_->comm, &request), "MPI_Iallreduce");
  if (status == 0) {
    MPI_Wait(&request, MPI_STATUS_IGNORE);
    return agreed;
  }
  const auto deadline = std::chrono::steady_clock::now() + grace;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done != 0) return agreed;
    if (std::chrono::steady_clock::now() > deadline) abort(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void mpi_team::abort(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

}  // namespace chatter

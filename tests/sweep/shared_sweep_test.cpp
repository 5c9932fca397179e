// shared_for and shared_results on a team of processes, played here by threads of one process
// sharing a counter and an exchange: every item once somewhere, every result everywhere, the
// results those of a run alone, and a failing item failing every process alike.
#include "chatter/sweep/shared_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace chatter {
namespace {

// What the processes of a fake team share.
struct hub {
  explicit hub(int processes)
      : size(processes),
        sync(processes),
        parts(static_cast<std::size_t>(processes)),
        failures(static_cast<std::size_t>(processes)) {}
  int size;
  std::barrier<> sync;
  std::atomic<std::int64_t> counter{0};
  std::int64_t n = 0;
  std::vector<std::string> parts;
  std::vector<item_failure> failures;
};

class thread_team final : public process_team {
 public:
  thread_team(hub& h, int rank) : hub_(h), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return hub_.size; }
  void begin_sweep(std::int64_t n) override {
    hub_.sync.arrive_and_wait();
    if (rank_ == 0) {
      hub_.counter = 0;
      hub_.n = n;
    }
    hub_.sync.arrive_and_wait();
  }
  std::int64_t claim() override {
    const std::int64_t i = hub_.counter.fetch_add(1);
    return i < hub_.n ? i : hub_.n;
  }
  std::vector<std::string> exchange(const std::string& mine, item_failure& failure) override {
    hub_.parts[static_cast<std::size_t>(rank_)] = mine;
    hub_.failures[static_cast<std::size_t>(rank_)] = failure;
    hub_.sync.arrive_and_wait();
    for (const item_failure& f : hub_.failures) {
      if (f.what != item_failure::kind::none && (failure.what == item_failure::kind::none || f.index < failure.index)) {
        failure = f;
      }
    }
    std::vector<std::string> all = hub_.parts;
    hub_.sync.arrive_and_wait();  // everyone has read before the next sweep writes
    return all;
  }

 private:
  hub& hub_;
  int rank_;
};

// body(team, p) on each of `processes` fake processes, each a thread, until all have returned.
template <class Body>
void for_each_process(int processes, Body body) {
  hub h(processes);
  std::vector<std::thread> ranks;
  ranks.reserve(static_cast<std::size_t>(processes));
  for (int p = 0; p < processes; ++p) {
    ranks.emplace_back([&, p] {
      thread_team team(h, p);
      body(team, p);
    });
  }
  for (std::thread& t : ranks) t.join();
}

constexpr auto no_progress = [](std::int64_t, std::int64_t) {};

// f(i, p) on `processes` fake processes of `threads` threads each; every process's results.
template <class F>
std::vector<std::vector<double>> on_team(int processes, unsigned threads, std::int64_t n, F f,
                                         std::vector<std::int64_t>* computed_by = nullptr) {
  std::vector<std::vector<double>> results(static_cast<std::size_t>(processes));
  std::vector<std::atomic<std::int64_t>> owner(static_cast<std::size_t>(n));
  for_each_process(processes, [&](thread_team& team, int p) {
    results[static_cast<std::size_t>(p)] = shared_results<double>(
        n, sweep_workers(threads, &team),
        [&](std::int64_t i) {
          owner[static_cast<std::size_t>(i)].store(p);
          return f(i, p);
        },
        no_progress);
  });
  if (computed_by) {
    for (auto& o : owner) computed_by->push_back(o.load());
  }
  return results;
}

TEST(SharedSweep, EveryProcessHoldsTheResultsOfARunAlone) {
  const auto f = [](std::int64_t i, int) { return std::sin(static_cast<double>(i)) / 3; };
  const std::vector<double> alone = shared_results<double>(
      500, sweep_workers(2U), [&](std::int64_t i) { return f(i, 0); }, no_progress);
  std::vector<std::int64_t> owner;
  const auto slow = [&](std::int64_t i, int p) {
    std::this_thread::sleep_for(std::chrono::microseconds(50));  // long enough for every process to start
    return f(i, p);
  };
  const auto team = on_team(3, 2, 500, slow, &owner);
  for (const std::vector<double>& r : team) EXPECT_EQ(r, alone);
  // Items are drawn from the shared counter: each process computed some.
  for (int p = 0; p < 3; ++p) EXPECT_GT(std::count(owner.begin(), owner.end(), p), 0) << p;
}

TEST(SharedSweep, ASlowerProcessDrawsFewerItems) {
  // Process 0 takes a millisecond an item, process 1 no time: a static split would give each
  // half; the shared counter gives the fast one nearly all.
  std::vector<std::int64_t> owner;
  on_team(
      2, 1, 200,
      [](std::int64_t, int p) {
        if (p == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return 0.0;
      },
      &owner);
  EXPECT_LT(std::count(owner.begin(), owner.end(), 0), 50);
}

TEST(SharedSweep, AFailingItemFailsEveryProcessWithTheLowestIndex) {
  std::vector<std::string> messages(2);
  std::vector<std::int64_t> indices(2, -1);
  for_each_process(2, [&](thread_team& team, int p) {
    try {
      shared_results<double>(
          100, sweep_workers(1U, &team),
          [](std::int64_t i) -> double {
            if (i == 37 || i == 61) throw error("item " + std::to_string(i) + " is bad");
            return 0;
          },
          no_progress);
    } catch (const item_error& e) {
      messages[static_cast<std::size_t>(p)] = e.what();
      indices[static_cast<std::size_t>(p)] = e.index();
    }
  });
  // Both saw a failure, the same one; which of 37 and 61 it is depends on who ran past 37 first,
  // but the two processes agree.
  EXPECT_EQ(messages[0], messages[1]);
  EXPECT_EQ(indices[0], indices[1]);
  EXPECT_TRUE(indices[0] == 37 || indices[0] == 61) << indices[0];
  EXPECT_EQ(messages[0], "item " + std::to_string(indices[0]) + " is bad");
}

TEST(SharedSweep, AnInternalFailureIsNotABrokenContract) {
  std::vector<int> internal(2, 0);
  for_each_process(2, [&](thread_team& team, int p) {
    try {
      shared_results<double>(
          10, sweep_workers(1U, &team),
          [](std::int64_t i) -> double { throw std::logic_error("bug " + std::to_string(i)); }, no_progress);
    } catch (const error&) {
    } catch (const std::runtime_error& e) {
      internal[static_cast<std::size_t>(p)] = std::string(e.what()).rfind("bug ", 0) == 0 ? 1 : 0;
    }
  });
  EXPECT_EQ(internal, std::vector<int>({1, 1}));
}

}  // namespace
}  // namespace chatter

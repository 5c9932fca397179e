// parallel_for: every item once, results by slot whatever the thread count, progress in order,
// the first failure rethrown after the others stop, and MPFR's per-thread caches released.
#include "chatter/sweep/parallel.hpp"

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/real.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

constexpr auto no_progress = [](std::int64_t) {};

TEST(ParallelFor, RunsEveryItemExactlyOnce) {
  for (const unsigned threads : {1U, 2U, 3U, 8U}) {
    constexpr std::int64_t n = 10000;
    std::vector<std::atomic<int>> calls(n);
    parallel_for(
        n, threads, [&](std::int64_t i) { calls[i].fetch_add(1); }, no_progress);
    for (std::int64_t i = 0; i < n; ++i) ASSERT_EQ(calls[i].load(), 1) << "item " << i << ", threads " << threads;
  }
}

TEST(ParallelFor, ResultsGoToTheirSlotWhateverTheThreadCount) {
  // Items of very different cost (as kappa values near and far from a threshold are), so that
  // threads take them in different orders from run to run.
  auto run = [](unsigned threads) {
    std::vector<double> out(300);
    parallel_for(
        static_cast<std::int64_t>(out.size()), threads,
        [&](std::int64_t i) {
          double x = 1;
          for (std::int64_t k = 0; k < (i % 7) * 20000; ++k) x = x * 0.999999 + 1e-7;
          out[i] = x + static_cast<double>(i);
        },
        no_progress);
    return out;
  };
  const std::vector<double> one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(5), one);
}

TEST(ParallelFor, ReportsProgressInOrderUpToTheCount) {
  for (const unsigned threads : {1U, 4U}) {
    std::vector<std::int64_t> seen;
    parallel_for(
        1000, threads, [](std::int64_t) {}, [&](std::int64_t done) { seen.push_back(done); });
    ASSERT_EQ(seen.size(), 1000U);
    for (std::size_t k = 0; k < seen.size(); ++k) ASSERT_EQ(seen[k], static_cast<std::int64_t>(k + 1));
  }
}

TEST(ParallelFor, RethrowsTheFirstFailureAndStopsTakingItems) {
  constexpr std::int64_t n = 1000000;
  std::atomic<std::int64_t> ran{0};
  EXPECT_THROW(parallel_for(
                   n, 2,
                   [&](std::int64_t i) {
                     ran.fetch_add(1);
                     if (i == 10) throw std::runtime_error("item 10");
                   },
                   no_progress),
               std::runtime_error);
  EXPECT_LT(ran.load(), n);  // the other thread stops after its current item
}

TEST(ParallelFor, NoItemsNoCalls) {
  int calls = 0;
  parallel_for(
      0, 4, [&](std::int64_t) { ++calls; }, [&](std::int64_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ThreadCount, ZeroMeansEveryHardwareThread) {
  EXPECT_EQ(thread_count(3), 3U);
  EXPECT_EQ(thread_count(0), std::max(1U, std::thread::hardware_concurrency()));
  EXPECT_GE(thread_count(-1), 1U);
}

TEST(ParallelFor, ThreadsComputingInMpfrFreeTheirCaches) {
  // Each pool thread fills MPFR's per-thread constant caches (pi at this precision); the pool
  // releases them as the thread ends. Under the sanitize preset LeakSanitizer fails this test
  // if it does not.
  std::vector<mpfr_dynamic> out(8);
  parallel_for(
      static_cast<std::int64_t>(out.size()), 4,
      [&](std::int64_t i) { out[i] = boost::multiprecision::sin(pi<mpfr_dynamic>() / (i + 1)); }, no_progress);
  EXPECT_EQ(out[1], boost::multiprecision::sin(pi<mpfr_dynamic>() / 2));
}

}  // namespace
}  // namespace chatter

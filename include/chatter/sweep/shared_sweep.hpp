#pragma once
// A sweep over items 0..n-1 on the threads of this process or, with a team, on every process of
// it (process_team.hpp): each item is computed once, somewhere, and then every process holds
// every result, as if it had computed them all itself.
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/sweep/parallel.hpp"
#include "chatter/sweep/process_team.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

// work(i) fills result slot i; encode(writer, i) writes slot i, decode(reader, i) reads it back
// into slot i on the other processes. progress(done, n) on each process, done counting the
// items claimed by the whole team. A failing item fails the sweep on every process alike: the
// failure of the lowest index, rethrown as item_error (a chatter::error; its message as thrown)
// or, for any other exception, std::runtime_error.
template <class Work, class Progress, class Encode, class Decode>
void shared_for(std::int64_t n, const sweep_workers& workers, Work&& work, Progress&& progress, Encode&& encode,
                Decode&& decode) {
  if (!workers.shared()) {
    parallel_for(n, workers.threads, work, [&](std::int64_t done) { progress(done, n); });
    return;
  }
  process_team& team = *workers.team;
  team.begin_sweep(n);
  std::mutex guard;
  std::vector<std::int64_t> mine;  // guarded
  item_failure failure;            // guarded: this process's failure of the lowest index
  std::int64_t claimed = 0;        // guarded: the team's claims seen here, for progress
  const unsigned threads = static_cast<unsigned>(std::min<std::int64_t>(workers.threads, std::max<std::int64_t>(n, 1)));
  parallel_claims(
      threads,
      [&]() -> std::int64_t {
        const std::int64_t i = team.claim();
        const std::lock_guard<std::mutex> lock(guard);
        if (i < n) claimed = std::max(claimed, i + 1);
        return i < n && failure.what == item_failure::kind::none ? i : -1;
      },
      [&](std::int64_t i) {
        item_failure f;
        try {
          work(i);
        } catch (const error& e) {
          f = {item_failure::kind::broken_contract, i, e.what()};
        } catch (const std::exception& e) {
          f = {item_failure::kind::internal, i, e.what()};
        }
        const std::lock_guard<std::mutex> lock(guard);
        if (f.what == item_failure::kind::none) {
          mine.push_back(i);
        } else if (failure.what == item_failure::kind::none || f.index < failure.index) {
          failure = f;
        }
      },
      [&](std::int64_t) { progress(claimed, n); });
  wire_writer w;
  for (std::int64_t i : mine) {
    w.raw(i);
    encode(w, i);
  }
  const std::vector<std::string> all = team.exchange(w.bytes(), failure);
  if (failure.what == item_failure::kind::broken_contract) throw item_error(failure.index, failure.message);
  if (failure.what == item_failure::kind::internal) throw std::runtime_error(failure.message);
  for (int p = 0; p < team.size(); ++p) {
    if (p == team.rank()) continue;
    wire_reader r(all[static_cast<std::size_t>(p)]);
    while (!r.done()) {
      std::int64_t i = 0;
      r.raw(i);
      decode(r, i);
    }
  }
}

// The common case: results[i] = item(i), and each result travels by put and get.
template <class Result, class Item, class Progress>
std::vector<Result> shared_results(std::int64_t n, const sweep_workers& workers, Item&& item, Progress&& progress,
                                   Result blank = Result{}) {
  std::vector<Result> results(static_cast<std::size_t>(n), blank);
  shared_for(
      n, workers, [&](std::int64_t i) { results[static_cast<std::size_t>(i)] = item(i); }, progress,
      [&](wire_writer& w, std::int64_t i) { put(w, results[static_cast<std::size_t>(i)]); },
      [&](wire_reader& r, std::int64_t i) { get(r, results[static_cast<std::size_t>(i)]); });
  return results;
}

}  // namespace chatter

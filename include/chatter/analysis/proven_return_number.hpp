#pragma once
// The return number R proven on balls (design.md section 5), climbing a precision ladder.
//
// One run follows the detachment trajectory (return_number.hpp) with the impact map over balls
// at a working precision: kappa and r are the decimals the user typed, enclosed at that
// precision. Every decision up to the answer (each flight's piece logic and proven root, each
// accumulation point's proven tail, the chattering region's test, the period's detachment
// instant) is made on enclosures, or the run is undecided and says which decision it was; an
// undecided run proves nothing, and two precisions that agree are never taken for a proof.
//
// The ladder. A chaotic transient loses a roughly constant number of digits per impact, so the
// digits a run needs grow with R, which is unknown. The first rung is estimated from a double
// run (its R, right or not, is the scale of the transient); where the double run does not
// return, at 0.75 digits per impact over R_max impacts (what balls lose on long transients).
// Each undecided run doubles the digits, up to a ceiling, so the runs below the deciding one
// cost less than it does; but never beyond what the failed run's rate of loss says R_max
// impacts need, with a margin (a no-return must go all the way).
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "chatter/analysis/return_number.hpp"
#include "chatter/ball.hpp"
#include "chatter/sweep/shared_sweep.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

// A parameter given in decimals: the value A, or the point A + i (B - A) / (N - 1) of the grid
// A:B:N, enclosed at the working precision from the decimals themselves (never through double).
struct decimal_parameter {
  std::string first;
  std::string last;  // equal to first for a single value
  std::int64_t index = 0;
  std::int64_t count = 1;

  ball enclose() const;     // at this thread's ball precision
  double estimate() const;  // the nearest double, for the first rung and figures
};

// The points of the grid first:last:count.
std::vector<decimal_parameter> decimal_grid(const std::string& first, const std::string& last, std::int64_t count);

struct proven_return {
  return_status status = return_status::undecided;
  bool proven = false;       // status decided with every decision on balls
  std::int64_t R = -1;       // returned
  ball tau_inf;              // returned: the first accumulation point, enclosed
  std::int64_t period = 0;   // returned: excitation periods of the motion with repeated chattering
  std::int64_t impacts = 0;  // explicit impacts of the deciding (or last) run
  int digits = 0;            // working decimal digits of that run
  int runs = 0;              // rungs of the ladder climbed
  std::string reason;        // undecided: the decision that was not settled, and where
};

constexpr auto wire_members(const proven_return*) {
  using T = proven_return;
  return std::tuple{&T::status,  &T::proven, &T::R,    &T::tau_inf, &T::period,
                    &T::impacts, &T::digits, &T::runs, &T::reason};
}

// One run at `digits` decimal digits (on this thread).
proven_return proven_return_number_at(const decimal_parameter& kappa, const decimal_parameter& r,
                                      std::int64_t max_return, int digits);

struct precision_ladder {
  int max_digits = 20000;  // the last rung; a run needing more stays undecided
  int start_digits = 0;    // 0: estimated from a double run
};

// The first rung for this kappa: 30 digits plus 0.6 per impact of the double run's R, or 0.75
// per impact of R_max where it does not return.
int estimated_start_digits(const decimal_parameter& kappa, const decimal_parameter& r, std::int64_t max_return);

// The rung after a run at `digits` that failed after `impacts` impacts: twice its digits, or
// fewer where its loss per impact says that fewer carry `needed` impacts (1.15 times that loss),
// but at least a quarter more.
int next_rung_digits(int digits, std::int64_t impacts, std::int64_t needed);
// For the return number: R_max impacts and the return's own.
int next_rung_digits(const proven_return& failed, std::int64_t max_return);

// Digits that a run carrying `impacts` impacts at `loss_per_impact` digits each needs, with the
// decisions' own margin.
int ladder_digits_for(double loss_per_impact, std::int64_t impacts);

proven_return proven_return_number(const decimal_parameter& kappa, const decimal_parameter& r, std::int64_t max_return,
                                   const precision_ladder& ladder);

// Over a grid of kappa (each > 1) on the workers' threads and processes, results by grid index;
// progress(done, total).
template <class Progress>
std::vector<proven_return> proven_return_number_sweep(const std::vector<decimal_parameter>& kappa,
                                                      const decimal_parameter& r, std::int64_t max_return,
                                                      const precision_ladder& ladder, const sweep_workers& workers,
                                                      Progress&& progress) {
  return shared_results<proven_return>(
      static_cast<std::int64_t>(kappa.size()), workers,
      [&](std::int64_t i) { return proven_return_number(kappa[static_cast<std::size_t>(i)], r, max_return, ladder); },
      progress);
}

}  // namespace chatter

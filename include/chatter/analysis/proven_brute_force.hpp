#pragma once
// The brute-force diagram (brute_force.hpp) proven on balls (design.md section 5): each
// trajectory from the double diagram's initial condition (exact dyadic doubles, so exact balls)
// under resolve or stall, with kappa and r the decimals as typed, enclosed at the working
// precision. A trajectory is proven when every step of its transient and record was decided on
// enclosures and every recorded flight time, phase and velocity is enclosed within the stated
// resolution; then its values are right to that resolution. Otherwise the precision ladder of
// proven_return_number.hpp climbs (from an estimate for the impacts to be carried, each failed
// run's loss of digits per impact telling the next rung) up to its last rung; a trajectory
// still failing there is undecided, with the reason and the impact where it failed.
//
// Beside it, the double diagram's trajectory (bit for bit what brute_force<double> records) is
// compared with the proven one: where they agree within a tolerance the double diagram shows
// the dynamics, where they do not it shows rounding.
#include <cstdint>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "chatter/analysis/brute_force.hpp"
#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/window_classification.hpp"
#include "chatter/ball.hpp"
#include "chatter/sweep/shared_sweep.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

struct proven_brute_force_settings {
  std::vector<decimal_parameter> kappa;  // the grid points, in order
  decimal_parameter r;
  std::int64_t transient = 1000;
  std::int64_t record = 10;
  std::int64_t initial_conditions = 10;
  zeno_policy zeno = zeno_policy::resolve;  // resolve or stall (underflow is a floating-point artefact)
  std::uint64_t seed = 1;
  double w0_max = 5.0;
  double resolution = 1e-10;  // the largest radius of a proven flight time, phase or velocity
  precision_ladder ladder;    // start_digits 0: estimated from the impacts to be carried
};

struct proven_trajectory {
  std::vector<diagram_point<ball>> points;  // proven: the record (an early end repeated as in brute_force.hpp)
  bool proven = false;
  int digits = 0;            // working decimal digits of the deciding (or last) run
  int runs = 0;              // rungs of the ladder climbed
  std::int64_t impacts = 0;  // impacts of the last run that were decided and accurate
  std::string reason;        // undecided: why, and at which impact
};

constexpr auto wire_members(const proven_trajectory*) {
  using T = proven_trajectory;
  return std::tuple{&T::points, &T::proven, &T::digits, &T::runs, &T::impacts, &T::reason};
}

// One run of trajectory (k, ic) at `digits` decimal digits (on this thread).
proven_trajectory proven_trajectory_at(const proven_brute_force_settings& s, std::int64_t k, std::int64_t ic,
                                       int digits);

// The first rung: the digits for transient + record impacts at 0.1 digits lost per impact (a
// trajectory soon on a periodic orbit or at rest loses fewer; the ladder finds the rest).
int estimated_trajectory_digits(const proven_brute_force_settings& s);

// The ladder for trajectory (k, ic).
proven_trajectory proven_brute_force_trajectory(const proven_brute_force_settings& s, std::int64_t k, std::int64_t ic);

// The settings' rules (throws chatter::error): transient >= 0, record >= 1, initial conditions
// >= 1, no underflow policy, resolution > 0.
void check_proven_brute_force(const proven_brute_force_settings& s);

// Trajectory t = kappa index * M + ic at index t, computed on the workers' threads and
// processes one kappa an item (the same results for any count of either); progress(done, total)
// after each kappa.

template <class Progress>
std::vector<proven_trajectory> proven_brute_force(const proven_brute_force_settings& s, const sweep_workers& workers,
                                                  Progress&& progress) {
  check_proven_brute_force(s);
  const std::vector<std::vector<proven_trajectory>> rows = shared_results<std::vector<proven_trajectory>>(
      static_cast<std::int64_t>(s.kappa.size()), workers,
      [&](std::int64_t k) {
        std::vector<proven_trajectory> row;
        for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
          row.push_back(proven_brute_force_trajectory(s, k, ic));
        }
        return row;
      },
      progress);
  std::vector<proven_trajectory> out;
  out.reserve(rows.size() * static_cast<std::size_t>(s.initial_conditions));
  for (const auto& row : rows) out.insert(out.end(), row.begin(), row.end());
  return out;
}

// ---------------------------------------------------------------- against the double diagram

// Whether the double diagram's record of a trajectory shows its dynamics: proven, and every
// recorded flight time of the double run within `tolerance` of the proven one.
bool double_agrees(const proven_trajectory& proven, std::span<const diagram_point<double>> plain, double tolerance);

// The trajectories counted: proven or not; the double diagram's dark (scattered) ones split
// into those it shows right (dynamics), wrong (rounding) and those not proven; and the proven
// diagram's own dark ones.
struct dark_region_tally {
  std::int64_t trajectories = 0;
  std::int64_t proven = 0;
  std::int64_t double_dark = 0;
  std::int64_t double_dark_dynamics = 0;
  std::int64_t double_dark_rounding = 0;
  std::int64_t double_dark_undecided = 0;
  std::int64_t proven_dark = 0;
  std::int64_t agreeing = 0;  // double_agrees, of every trajectory, dark or not

  // One trajectory, its double record beside it, with the window rules of the classification.
  void add(const proven_trajectory& proven, std::span<const diagram_point<double>> plain, const window_rules& rules);
};

}  // namespace chatter

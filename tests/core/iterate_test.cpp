#include "chatter/iterate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/counted_map.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

// A counted map is the kind of map it wraps: a zeno_dynamics only where that is one.
static_assert(zeno_dynamics<counted_zeno_map<double>, double>);
static_assert(discrete_map<counted_map<backward_map<double>>, double>);
static_assert(!zeno_dynamics<counted_map<backward_map<double>>, double>);

TEST(Iterate, HandsEveryImpactToTheObserverInOrder) {
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  std::vector<impact_state<double>> seen;
  const orbit_end<double> end =
      iterate<double>(forward_map<double>{map}, {0.0, 1.0}, 50, [&](std::int64_t n, const step_result<double>& r) {
        EXPECT_EQ(n, static_cast<std::int64_t>(seen.size()) + 1);
        seen.push_back(r.state);
      });
  ASSERT_EQ(seen.size(), 50U);
  EXPECT_EQ(end.steps, 50);
  EXPECT_EQ(end.state, seen.back());
  // The same as stepping by hand.
  impact_state<double> x{0.0, 1.0};
  for (const impact_state<double>& y : seen) {
    x = map.forward(x).state;
    EXPECT_EQ(x, y);
  }
}

TEST(Iterate, PowerAndInversePowerCancel) {
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const impact_state<double> x{0.2, 2.0};
  const impact_state<double> y = power(map, x, 5);
  const impact_state<double> back = power(map, y, -5);
  // Five steps of a map that expands by up to ~10 per step near its stretching regions.
  EXPECT_NEAR(back.tau, x.tau, 1e-9);
  EXPECT_NEAR(back.w, x.w, 1e-9);
  EXPECT_EQ(power(map, x, 0), x);
}

TEST(Iterate, EndsWhenTheBallComesToRest) {
  const impact_map<double> map(parameters<double>(0.5, 0.8));
  const orbit_end<double> end = iterate<double>(forward_map<double>{map}, {0.3, 0.0}, 1000);
  EXPECT_EQ(end.steps, 0);
  EXPECT_EQ(end.last, event::rest);
}

TEST(Iterate, PeriodicIterationKeepsThePhaseResolution) {
  // From tau = 10^6 + 0.25 (exact in double) the absolute phase has ulp 1.2e-10; on the
  // reduced phase the orbit is the one from 0.25 shifted by 10^6 periods, to the
  // rounding of that final addition.
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  std::vector<double> near_zero, far;
  iterate_periodic<double>(forward_map<double>{map}, {0.25, 1.0}, 30,
                           [&](std::int64_t, const step_result<double>& r) { near_zero.push_back(r.state.tau); });
  const orbit_end<double> end =
      iterate_periodic<double>(forward_map<double>{map}, {1e6 + 0.25, 1.0}, 30,
                               [&](std::int64_t, const step_result<double>& r) { far.push_back(r.state.tau - 1e6); });
  ASSERT_EQ(far.size(), near_zero.size());
  for (std::size_t i = 0; i < far.size(); ++i) EXPECT_NEAR(far[i], near_zero[i], 2e-10);
  EXPECT_EQ(end.steps, 30);
  // Plain iteration from there drifts off within these 30 chaotic impacts.
  const orbit_end<double> plain = iterate<double>(forward_map<double>{map}, {1e6 + 0.25, 1.0}, 30);
  EXPECT_GT(std::abs(plain.state.tau - end.state.tau), 1e-6);
}

TEST(Iterate, ObserverCanStopTheOrbit) {
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const orbit_end<double> end = iterate<double>(forward_map<double>{map}, {0.0, 1.0}, 1000,
                                                [](std::int64_t n, const step_result<double>&) { return n < 7; });
  EXPECT_EQ(end.steps, 7);
}

TEST(Iterate, ReducedStepsShowTheMapsFrame) {
  // From an absolute phase 5.25: each step as the map computed it on the reduced phase, and its
  // absolute end the same number the plain observer sees.
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const impact_state<double> start{5.25, 1.0};
  std::vector<impact_state<double>> plain;
  iterate_periodic<double>(forward_map<double>{map}, start, 40,
                           [&](std::int64_t, const step_result<double>& r) { plain.push_back(r.state); });
  std::vector<reduced_step<double>> steps;
  const orbit_end<double> end = iterate_periodic<double>(forward_map<double>{map}, start, 40,
                                                         [&](const reduced_step<double>& s) { steps.push_back(s); });
  ASSERT_EQ(steps.size(), plain.size());
  EXPECT_EQ(end.state, plain.back());
  double previous = start.tau;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const reduced_step<double>& s = steps[i];
    EXPECT_EQ(s.n, static_cast<std::int64_t>(i) + 1);
    EXPECT_GE(s.from.tau, 0.0);
    EXPECT_LT(s.from.tau, 1.0);
    EXPECT_EQ(s.periods, std::floor(previous)) << i;
    EXPECT_EQ(s.absolute(s.from.tau), previous) << i;
    const step_result<double> own = map.forward(s.from);  // the map's own result, unreduced
    EXPECT_EQ(s.result.state, own.state) << i;
    EXPECT_EQ(s.result.flight_time, own.flight_time) << i;
    EXPECT_EQ(s.absolute(s.result.state.tau), plain[i].tau) << i;
    EXPECT_EQ(s.result.state.w, plain[i].w) << i;
    previous = plain[i].tau;
  }
}

TEST(Iterate, ReducedStepsSeeTheStepThatEndsTheOrbit) {
  // kappa < 1: from rest the ball never lifts off; the plain observer sees no step, the reduced one
  // sees the rest that ended the orbit (the motion in time draws it as contact up to its end).
  const impact_map<double> map(parameters<double>(0.5, 0.8));
  int plain = 0;
  iterate_periodic<double>(forward_map<double>{map}, {2.3, 0.0}, 10,
                           [&](std::int64_t, const step_result<double>&) { ++plain; });
  EXPECT_EQ(plain, 0);
  std::vector<reduced_step<double>> steps;
  const orbit_end<double> end = iterate_periodic<double>(forward_map<double>{map}, {2.3, 0.0}, 10,
                                                         [&](const reduced_step<double>& s) { steps.push_back(s); });
  ASSERT_EQ(steps.size(), 1U);
  EXPECT_EQ(steps[0].result.what, event::rest);
  EXPECT_EQ(steps[0].periods, 2.0);
  EXPECT_EQ(end.steps, 0);
  EXPECT_EQ(end.last, event::rest);
}

TEST(Iterate, AReducedStepObserverCanStopTheOrbit) {
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const orbit_end<double> end = iterate_periodic<double>(forward_map<double>{map}, {0.0, 1.0}, 100,
                                                         [](const reduced_step<double>& s) { return s.n < 7; });
  EXPECT_EQ(end.steps, 7);
}

// Equal values, zeros of the same sign: the same number in these fixed-precision types.
template <class Real>
bool same(const Real& a, const Real& b) {
  using std::signbit;
  return a == b && signbit(a) == signbit(b);
}

// iterate_periodic_after against iterate_periodic with the first steps ignored: the same observed
// steps and end to the last bit. Returns the steps computed.
template <class Real>
std::int64_t hidden_steps_change_nothing(double kappa, zeno_policy policy, impact_state<Real> start, std::int64_t quiet,
                                         std::int64_t steps) {
  std::int64_t calls = 0;
  const zeno_map<Real> zeno{impact_map<Real>{parameters<Real>(Real(kappa), Real(0.8))}, policy};
  const counted_zeno_map<Real> map{&zeno, &calls};
  std::vector<std::pair<std::int64_t, step_result<Real>>> plain, after;
  const orbit_end<Real> plain_end =
      iterate_periodic<Real>(map, start, steps, [&](std::int64_t n, const step_result<Real>& r) {
        if (n > quiet) plain.emplace_back(n, r);
      });
  calls = 0;
  const orbit_end<Real> end = iterate_periodic_after<Real>(
      map, start, quiet, steps, [&](std::int64_t n, const step_result<Real>& r) { after.emplace_back(n, r); });
  EXPECT_EQ(after.size(), plain.size()) << kappa;
  for (std::size_t i = 0; i < std::min(after.size(), plain.size()); ++i) {
    const step_result<Real>& a = after[i].second;
    const step_result<Real>& b = plain[i].second;
    EXPECT_EQ(after[i].first, plain[i].first);
    EXPECT_TRUE(same(a.state.tau, b.state.tau) && same(a.state.w, b.state.w) && same(a.flight_time, b.flight_time) &&
                a.what == b.what && a.tail_impacts == b.tail_impacts)
        << kappa << " step " << after[i].first;
  }
  EXPECT_TRUE(same(end.state.tau, plain_end.state.tau) && same(end.state.w, plain_end.state.w)) << kappa;
  EXPECT_EQ(end.steps, plain_end.steps) << kappa;
  EXPECT_EQ(end.last, plain_end.last) << kappa;
  return calls;
}

TEST(Iterate, HiddenStepsPassOverExactCyclesWithTheSameOrbit) {
  // kappa = 1.1: the period-3 orbit of long flights, exact in double within a few hundred impacts.
  EXPECT_LT(hidden_steps_change_nothing<double>(1.1, zeno_policy::resolve, {0.0, 1.0}, 100000, 100010), 2000);
  // kappa = 1.25, from far in time: the whole periods of the passed cycles are counted.
  EXPECT_LT(hidden_steps_change_nothing<double>(1.25, zeno_policy::resolve, {1e6 + 0.25, 3.0}, 50000, 50007), 5000);
  // Under underflow, with repeated chattering; stall ends at its first accumulation point.
  hidden_steps_change_nothing<double>(1.1, zeno_policy::underflow, {0.3, 0.2}, 20000, 20010);
  hidden_steps_change_nothing<double>(1.8, zeno_policy::stall, {0.0, 1.0}, 5000, 5010);
  // Chaos (no state recurs in these steps), a rest below kappa = 1, and no steps after the hidden ones.
  EXPECT_EQ(hidden_steps_change_nothing<double>(2.0, zeno_policy::resolve, {0.1, 2.0}, 3000, 3010), 3010);
  hidden_steps_change_nothing<double>(0.5, zeno_policy::resolve, {0.3, 1.0}, 1000, 1010);
  hidden_steps_change_nothing<double>(1.1, zeno_policy::resolve, {0.0, 1.0}, 5000, 5000);
  hidden_steps_change_nothing<double>(1.1, zeno_policy::resolve, {0.0, 1.0}, 9000, 5000);
}

TEST(Iterate, HiddenStepsPassOverExactCyclesInEveryFixedPrecision) {
  EXPECT_LT(hidden_steps_change_nothing<long double>(1.1, zeno_policy::resolve, {0.0, 1.0}, 20000, 20010), 4000);
  EXPECT_LT(hidden_steps_change_nothing<quad>(1.1, zeno_policy::resolve, {quad(0), quad(1)}, 8000, 8010), 6000);
  EXPECT_LT(hidden_steps_change_nothing<mpfr50>(1.1, zeno_policy::resolve, {mpfr50(0), mpfr50(1)}, 4000, 4010), 3000);
}

}  // namespace
}  // namespace chatter

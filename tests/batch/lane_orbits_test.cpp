// The lanes (batch/lane_orbits.hpp) against the scalar iteration, bit for bit: every kept step
// (state, flight time, event, evaluations) and every orbit's end. Reference: iterate_periodic on
// zeno_map<double>, or on P^-1 for backward orbits, the iteration the lanes reproduce.
#include "chatter/batch/lane_orbits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/analysis/brute_force.hpp"
#include "chatter/chatter.hpp"
#include "chatter/counted_map.hpp"
#include "core/grazing_set.hpp"

namespace {

using namespace chatter;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct run_result {
  std::vector<step_result<double>> kept;
  std::vector<std::int64_t> kept_count;
  std::vector<orbit_end<double>> ends;
  std::vector<std::int64_t> computed;
  std::vector<std::int64_t> scalar;
};

run_result on_lanes(lane_isa isa, const std::vector<lane_orbit>& orbits, std::int64_t after, std::int64_t slots) {
  run_result r{std::vector<step_result<double>>(orbits.size() * static_cast<std::size_t>(slots)),
               std::vector<std::int64_t>(orbits.size()), std::vector<orbit_end<double>>(orbits.size()),
               std::vector<std::int64_t>(orbits.size(), -1), std::vector<std::int64_t>(orbits.size(), -1)};
  lane_orbits(static_cast<std::int64_t>(orbits.size()), orbits.data(),
              {after, slots, r.kept.data(), r.kept_count.data(), r.ends.data(), r.computed.data(), r.scalar.data()},
              isa);
  return r;
}

// The scalar iteration of one orbit, in its direction.
template <class Observer>
orbit_end<double> scalar_orbit(const lane_orbit& o, Observer&& observer) {
  if (o.dir == direction::forward) return iterate_periodic<double>(*o.map, o.start, o.steps, observer);
  return iterate_periodic<double>(backward_map<double>{o.map->map()}, o.start, o.steps, observer);
}

// Compares each orbit with iterate_periodic; returns the number of differing orbits.
int differing_orbits(lane_isa isa, const std::vector<lane_orbit>& orbits, std::int64_t after, std::int64_t slots) {
  const run_result lanes = on_lanes(isa, orbits, after, slots);
  int differing = 0;
  for (std::size_t i = 0; i < orbits.size(); ++i) {
    std::vector<step_result<double>> kept;
    const orbit_end<double> end = scalar_orbit(orbits[i], [&](std::int64_t n, const step_result<double>& r) {
      if (n > after && n <= after + slots) kept.push_back(r);
    });
    bool same = lanes.kept_count[i] == static_cast<std::int64_t>(kept.size());
    for (std::size_t j = 0; same && j < kept.size(); ++j) {
      const step_result<double>& a = kept[j];
      const step_result<double>& b = lanes.kept[i * static_cast<std::size_t>(slots) + j];
      same = same_bits(a.state.tau, b.state.tau) && same_bits(a.state.w, b.state.w) &&
             same_bits(a.flight_time, b.flight_time) && a.what == b.what && a.evaluations == b.evaluations &&
             a.tail_impacts == b.tail_impacts;
    }
    const orbit_end<double>& e = lanes.ends[i];
    same = same && same_bits(e.state.tau, end.state.tau) && same_bits(e.state.w, end.state.w) && e.steps == end.steps &&
           e.last == end.last;
    if (!same) ++differing;
  }
  return differing;
}

TEST(LaneIsa, TheWidestIsOneThisProcessorRuns) {
  EXPECT_TRUE(runs_lanes(lane_isa::none));
  EXPECT_TRUE(runs_lanes(widest_lanes()));
  EXPECT_EQ(lane_orbits_available(), widest_lanes() != lane_isa::none);
  if (runs_lanes(lane_isa::x86_64_v4)) {
    EXPECT_TRUE(runs_lanes(lane_isa::x86_64_v3));  // v4 includes v3
    EXPECT_EQ(widest_lanes(), lane_isa::x86_64_v4);
  }
  for (lane_isa isa : {lane_isa::x86_64_v3, lane_isa::x86_64_v4}) {
    if (!runs_lanes(isa)) {
      EXPECT_THROW(lane_orbits(0, nullptr, {0, 1, nullptr, nullptr, nullptr}, isa), error);
    }
  }
  EXPECT_EQ(to_string(lane_isa::x86_64_v3), "x86-64-v3");
  EXPECT_EQ(to_string(lane_isa::x86_64_v4), "x86-64-v4");
}

// Each test on the lanes of each instruction set that this processor runs.
class LaneOrbits : public ::testing::TestWithParam<lane_isa> {
 protected:
  void SetUp() override {
    if (!runs_lanes(GetParam())) GTEST_SKIP() << "this processor does not run the lanes of " << to_string(GetParam());
  }
};

INSTANTIATE_TEST_SUITE_P(Levels, LaneOrbits, ::testing::Values(lane_isa::x86_64_v3, lane_isa::x86_64_v4),
                         [](const ::testing::TestParamInfo<lane_isa>& level) {
                           return level.param == lane_isa::x86_64_v3 ? std::string("x86_64_v3")
                                                                     : std::string("x86_64_v4");
                         });

// Orbits over Fig. 5's range of kappa (below 1 the ball never lifts off; above, chaos and
// chattering): `starts` from each of `kappas` kappas, orbit ic of a kappa steps_of(ic) long.
struct fig5_orbits {
  std::vector<zeno_map<double>> maps;
  std::vector<lane_orbit> orbits;

  template <class StepsOf>
  fig5_orbits(zeno_policy policy, std::int64_t kappas, std::int64_t starts, StepsOf steps_of) {
    brute_force_settings<double> s;
    s.kappa = linear_grid<double>{0.3, 2.2, kappas};
    s.r = 0.8;
    for (std::int64_t k = 0; k < s.kappa.n; ++k) {
      maps.emplace_back(impact_map<double>{parameters<double>(s.kappa[k], s.r)}, policy);
    }
    for (std::int64_t k = 0; k < s.kappa.n; ++k) {
      for (std::int64_t ic = 0; ic < starts; ++ic) {
        orbits.push_back({&maps[static_cast<std::size_t>(k)], brute_force_initial_condition(s, ic), steps_of(ic)});
      }
    }
  }
};

// Under each accumulation policy, every step kept, so a lane's first wrong bit shows at once.
TEST_P(LaneOrbits, EveryStepOfFig5OrbitsIsTheScalarOnes) {
  for (zeno_policy policy : {zeno_policy::resolve, zeno_policy::stall, zeno_policy::underflow}) {
    const fig5_orbits o(policy, 24, 5, [](std::int64_t) { return std::int64_t{3000}; });
    EXPECT_EQ(differing_orbits(GetParam(), o.orbits, 0, 3000), 0) << "policy " << static_cast<int>(policy);
  }
}

// A diagram's run: the transient hidden, so the lanes pass over the exact cycles that the orbits
// settle on (cycle_watch.hpp); the kept steps and ends against iterate_periodic, which takes
// every step. Orbits of 3000 + 10 steps, and some of 3000: the last hidden step ends them.
TEST_P(LaneOrbits, OrbitsPastHiddenCyclesAreTheScalarOnes) {
  for (zeno_policy policy : {zeno_policy::resolve, zeno_policy::underflow}) {
    const fig5_orbits o(policy, 40, 4, [](std::int64_t ic) { return std::int64_t{ic == 3 ? 3000 : 3010}; });
    EXPECT_EQ(differing_orbits(GetParam(), o.orbits, 3000, 10), 0) << "policy " << static_cast<int>(policy);
  }
}

// The lanes pass over the same cycles as iterate_periodic_after: each orbit's computed steps are
// the scalar count, and on Fig. 5's periodic windows they are far fewer than the orbit's steps.
TEST_P(LaneOrbits, PassOverTheCyclesTheScalarIterationPassesOver) {
  const fig5_orbits o(zeno_policy::resolve, 40, 4, [](std::int64_t) { return std::int64_t{3010}; });
  const run_result lanes = on_lanes(GetParam(), o.orbits, 3000, 10);
  std::int64_t steps = 0;
  std::int64_t computed = 0;
  for (std::size_t i = 0; i < o.orbits.size(); ++i) {
    const lane_orbit& orbit = o.orbits[i];
    std::int64_t scalar = 0;
    iterate_periodic_after<double>(counted_zeno_map<double>{orbit.map, &scalar}, orbit.start, 3000, orbit.steps,
                                   [](std::int64_t, const step_result<double>&) {});
    EXPECT_EQ(lanes.computed[i], scalar) << "orbit " << i;
    steps += orbit.steps;
    computed += lanes.computed[i];
  }
  EXPECT_LT(computed, steps / 2);  // most of Fig. 5's orbits settle on an exact cycle
}

// The share of the computed steps that the lanes handed to the scalar map.
double handed_back(const run_result& r) {
  std::int64_t computed = 0;
  std::int64_t scalar = 0;
  for (std::size_t i = 0; i < r.computed.size(); ++i) {
    computed += r.computed[i];
    scalar += r.scalar[i];
  }
  return static_cast<double>(scalar) / static_cast<double>(computed);
}

// P^-1 on lanes: backward orbits from Fig. 5's starts (their velocities grow by 1 / r a step, so
// their flights grow long), and one step back from each state of forward orbits, forward and
// backward orbits of the same maps interleaved, so that lanes change direction. The lanes take
// nearly all of these steps themselves.
TEST_P(LaneOrbits, BackwardOrbitsAreTheScalarOnes) {
  const fig5_orbits o(zeno_policy::underflow, 24, 5, [](std::int64_t) { return std::int64_t{40}; });
  std::vector<lane_orbit> backward = o.orbits;
  for (lane_orbit& orbit : backward) orbit.dir = direction::backward;
  EXPECT_EQ(differing_orbits(GetParam(), backward, 0, 40), 0);
  EXPECT_LT(handed_back(on_lanes(GetParam(), backward, 0, 40)), 0.02);

  std::vector<lane_orbit> mixed;
  for (const lane_orbit& orbit : o.orbits) {
    iterate_periodic<double>(*orbit.map, orbit.start, 30, [&](std::int64_t, const step_result<double>& r) {
      // Directions in a pattern of 3, so that each lane meets both in turn.
      for (int j = 0; j < 2; ++j) {
        mixed.push_back({orbit.map, r.state, 1, mixed.size() % 3 == 0 ? direction::forward : direction::backward});
      }
    });
  }
  EXPECT_EQ(differing_orbits(GetParam(), mixed, 0, 1), 0);
  EXPECT_LT(handed_back(on_lanes(GetParam(), mixed, 0, 1)), 0.2);
}

// Starts the lanes hand to the scalar map (w = 0, D and A phases, a far flight, an escape, a
// grazing-prone kappa = 1 exactly), whole periods in tau, and orbits of 0 and 1 steps.
TEST_P(LaneOrbits, OddStartsAndLengthsAreTheScalarOnes) {
  std::vector<zeno_map<double>> maps;
  for (double kappa : {1.0, 1.3, 1.8, 4.5}) {
    maps.emplace_back(impact_map<double>{parameters<double>(kappa, 0.8)}, zeno_policy::resolve);
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<lane_orbit> orbits;
  for (const zeno_map<double>& z : maps) {
    const phase_geometry<double>& g = z.phases();
    for (const impact_state<double>& x : std::vector<impact_state<double>>{{g.tau_d, 0.0},
                                                                           {g.tau_a, 0.5},
                                                                           {g.tau_d + 7, 1e-3},
                                                                           {0.25, 0.0},
                                                                           {0.1, 300.0},
                                                                           {-5.75, 2.0},
                                                                           {0.6, 1e20}}) {
      for (std::int64_t steps : {0, 1, 400}) orbits.push_back({&z, x, steps});
    }
    for (int i = 0; i < 40; ++i) orbits.push_back({&z, {4 * u(rng) - 2, std::pow(10.0, 6 * u(rng) - 5)}, 500});
  }
  EXPECT_EQ(differing_orbits(GetParam(), orbits, 0, 500), 0);
  // A step from rest (a stick, or no flight at all) is the scalar map's; the flights that follow
  // are mostly the lanes'.
  const run_result lanes = on_lanes(GetParam(), orbits, 0, 500);
  for (std::size_t i = 0; i < orbits.size(); ++i) {
    if (orbits[i].steps == 1 && orbits[i].start.w == 0) {
      EXPECT_EQ(lanes.scalar[i], 1) << "orbit " << i;
    }
  }
  EXPECT_LT(handed_back(lanes), 0.1);
}

// One step of P on lanes against the 50-digit map (as tests/core/impact_map_precision_test.cpp
// holds double to it): random states, and states 1e-9 in w below and above the grazing set
// B^1 = P^-1(tau, 0), where P is discontinuous (below the ball dips under the table and lands with
// w ~ 1e-4 near tau; above it flies on to a much later impact; core/grazing_set.hpp).
TEST_P(LaneOrbits, OneStepAgreesWithFiftyDigitsOnRandomStatesAndNextToTheGrazingSet) {
  struct probe {
    double kappa;
    impact_state<double> x;
    double grazing_tau;  // 0: a random state
    bool dips;
  };
  std::vector<probe> probes;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double kappa : {0.8, 1.1, 1.3, 1.8, 3.0}) {
    for (int i = 0; i < 60; ++i) probes.push_back({kappa, {2 * u(rng) - 1, 4 * u(rng)}, 0, false});
  }
  for (double kappa : {1.25, 1.8, 2.5}) {
    for (const testing_support::grazing_point& b : testing_support::grazing_set_points(kappa)) {
      for (double dw : {-1e-9, 1e-9}) probes.push_back({kappa, {b.start.tau, b.start.w + dw}, b.tau_g, dw < 0});
    }
  }
  std::vector<zeno_map<double>> maps;
  maps.reserve(probes.size());
  std::vector<lane_orbit> orbits;
  for (const probe& p : probes) {
    maps.emplace_back(impact_map<double>{parameters<double>(p.kappa, 0.8)}, zeno_policy::underflow);
    orbits.push_back({&maps.back(), p.x, 1});
  }
  const run_result lanes = on_lanes(GetParam(), orbits, 0, 1);
  int dips = 0;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const probe& p = probes[i];
    ASSERT_EQ(lanes.kept_count[i], 1);
    const step_result<double>& got = lanes.kept[i];
    const impact_map<mpfr50> exact(parameters<mpfr50>(mpfr50(p.kappa), mpfr50(0.8)));
    const step_result<mpfr50> ref = exact.forward({mpfr50(p.x.tau), mpfr50(p.x.w)});
    // 256 eps relative to the flight, times the conditioning 1 / w' of a near-grazing landing.
    const double tol = 256 * 0x1p-52 * std::max(1.0, 1.0 / static_cast<double>(ref.state.w));
    const std::string where = "kappa=" + std::to_string(p.kappa) + " tau=" + std::to_string(p.x.tau);
    EXPECT_EQ(got.what, ref.what) << where;
    EXPECT_LT(std::abs(got.flight_time - static_cast<double>(ref.flight_time)),
              tol * (1 + static_cast<double>(ref.flight_time)))
        << where;
    EXPECT_LT(std::abs(got.state.w - static_cast<double>(ref.state.w)), tol * (1 + static_cast<double>(ref.state.w)))
        << where;
    if (p.grazing_tau != 0) {
      const bool dipped = std::abs(got.state.tau - p.grazing_tau) < 1e-3;
      EXPECT_EQ(dipped, p.dips) << where;
      dips += dipped ? 1 : 0;
    }
  }
  EXPECT_EQ(dips, 21);
}

// The diagram itself, on the widest lanes and on the scalar iteration, with threads.
TEST(LaneDiagram, BruteForceDiagramIsTheScalarOne) {
  if (!lane_orbits_available()) GTEST_SKIP() << "this processor runs no lanes: lane_orbits is the scalar one";
  brute_force_settings<double> s;
  s.kappa = linear_grid<double>{0.9, 2.0, 30};
  s.r = 0.8;
  s.transient = 500;
  s.record = 7;
  s.initial_conditions = 3;
  const brute_force_diagram<double> lanes = brute_force(s, sweep_workers{2}, [](std::int64_t, std::int64_t) {});
  s.lanes = false;
  const brute_force_diagram<double> scalar = brute_force(s, sweep_workers{1}, [](std::int64_t, std::int64_t) {});
  ASSERT_EQ(lanes.points.size(), scalar.points.size());
  int differing = 0;
  for (std::size_t i = 0; i < lanes.points.size(); ++i) {
    const diagram_point<double>& a = lanes.points[i];
    const diagram_point<double>& b = scalar.points[i];
    if (!same_bits(a.flight_time, b.flight_time) || !same_bits(a.phase, b.phase) || !same_bits(a.w, b.w) ||
        a.what != b.what) {
      ++differing;
    }
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace

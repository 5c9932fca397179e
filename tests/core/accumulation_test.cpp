#include "chatter/accumulation.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/iterate.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

// The pure map in quad, iterated until w < 1e-40: about 400 impacts past the
// start, after which the rest of the tail (w / (c (1 - r)) < 1e-39) is negligible.
quad exact_accumulation_time(double kappa, double r, const impact_state<double>& x) {
  const impact_map<quad> map{parameters<quad>(quad(kappa), quad(r))};
  impact_state<quad> y{quad(x.tau), quad(x.w)};
  for (int n = 0; n < 100000 && y.w > quad(1e-40); ++n) {
    const step_result<quad> s = map.forward(y);
    EXPECT_EQ(s.what, event::flight);
    y = s.state;
  }
  return y.tau;
}

struct chattering_start {
  double kappa;
  double tau;
  double w;
};
// States in S whose chattering ends well inside the same sticking phase.
const chattering_start starts[] = {{0.5, 0.1, 1e-2},  {0.5, 0.9, 3e-3}, {1.1, 0.1, 1e-2}, {1.1, 0.3, 5e-3},
                                   {1.8, 0.05, 2e-3}, {1.8, 0.3, 1e-2}, {3.0, 0.2, 1e-3}, {1.8, 12.35, 4e-3}};

template <real_number Real>
step_result<Real> first_accumulation(const zeno_map<Real>& z, const impact_state<Real>& x) {
  step_result<Real> found{};
  iterate<Real>(z, x, 100000, [&](std::int64_t, const step_result<Real>& s) {
    found = s;
    return s.what != event::accumulation && s.what != event::stuck;
  });
  return found;
}

TEST(Accumulation, TailAgreesWithALongExactIterationInQuad) {
  for (const chattering_start& c : starts) {
    const quad exact = exact_accumulation_time(c.kappa, 0.8, {c.tau, c.w});
    const zeno_map<double> z{impact_map<double>{parameters<double>(c.kappa, 0.8)}, zeno_policy::resolve};
    const step_result<double> a = first_accumulation(z, {c.tau, c.w});
    ASSERT_EQ(a.what, event::accumulation);
    EXPECT_EQ(a.state.w, 0.0);
    EXPECT_LT(std::abs(static_cast<double>(quad(a.state.tau) - exact)), 1e-12) << c.kappa << " " << c.tau;
    // The tail stands for the ~3000 impacts a double iteration would take to underflow.
    EXPECT_GT(a.tail_impacts, 2500);
    // In quad itself the tail is summed where q^2 < 2e-34: agreement to rounding of tau.
    const zeno_map<quad> zq{impact_map<quad>{parameters<quad>(quad(c.kappa), quad(0.8))}, zeno_policy::resolve};
    const step_result<quad> aq = first_accumulation(zq, {quad(c.tau), quad(c.w)});
    EXPECT_LT(static_cast<double>(abs(aq.state.tau - exact)), 1e-30) << c.kappa << " " << c.tau;
  }
}

TEST(Accumulation, SecondOrderTailBeatsTheLeadingTerm) {
  // At a w where q ~ 1e-3 the leading term w / (c (1 - r)) is off by ~q T; the
  // second-order tail by ~q^2 T. Reference: the quad iteration.
  const double kappa = 1.8, r = 0.8, tau = 0.3, w = 1e-4;
  const parameters<double> p(kappa, r);
  const double c = phase_function(kappa, tau);
  const double leading = w / (c * (1 - r));
  const double exact = static_cast<double>(exact_accumulation_time(kappa, r, {tau, w}) - quad(tau));
  const double q = 2 * M_PI * kappa * w / (c * c);
  // chattering_tail refuses a state this shallow in double (the last line); the sum it takes
  // deeper down is compared here, where both orders' errors are far above rounding.
  const double second = second_order_tail(p, impact_state<double>{tau, w});
  EXPECT_GT(std::abs(leading - exact), 0.1 * q * exact);
  EXPECT_LT(std::abs(second - exact), 10 * q * q * exact);
  EXPECT_EQ(chattering_tail(p, impact_state<double>{tau, w}), 0.0);  // too shallow for double
}

TEST(Accumulation, RestingBallAtKappaAtMostOneNeverLeaves) {
  for (double kappa : {0.0, 0.5, 1.0}) {
    const zeno_map<double> z{impact_map<double>{parameters<double>(kappa, 0.8)}, zeno_policy::resolve};
    // A low bounce in S chatters to rest (from (0, 1) at kappa = 1 the ball would
    // instead settle on the stable period-1 orbit).
    const orbit_end<double> end = iterate<double>(z, {0.1, 0.05}, 100000);
    EXPECT_EQ(end.last, event::rest) << kappa;
    EXPECT_EQ(end.state.w, 0.0);
    EXPECT_LT(end.steps, 1000);
    EXPECT_EQ(z(end.state).what, event::rest);
  }
}

TEST(Accumulation, EveryStickingAccumulationContinuesFromTheDetachmentPoint) {
  // The paper's argument (section 1): after chattering the ball rests, then lifts
  // off at tau_D with w = 0, so what follows is the same every time.
  const double kappa = 1.8;
  const zeno_map<double> z{impact_map<double>{parameters<double>(kappa, 0.8)}, zeno_policy::resolve};
  const double tau_d = z.map().phases().tau_d;
  const step_result<double> reference = z.map().forward({tau_d, 0.0});
  std::vector<step_result<double>> after;
  bool previous_was_accumulation = false;
  iterate<double>(z, {0.0, 1.0}, 20000, [&](std::int64_t, const step_result<double>& s) {
    if (previous_was_accumulation) after.push_back(s);
    previous_was_accumulation = s.what == event::accumulation;
  });
  ASSERT_GT(after.size(), 20U);
  for (const step_result<double>& s : after) {
    EXPECT_EQ(s.what, event::stick);
    EXPECT_EQ(s.state.w, reference.state.w);  // bit for bit
    EXPECT_EQ(s.flight_time, reference.flight_time);
    const double lift = s.state.tau - s.flight_time;
    EXPECT_NEAR(lift - std::floor(lift), tau_d, 1e-11);
  }
}

TEST(Accumulation, StallIsAbsorbingAtTheSameLimit) {
  const impact_map<double> map{parameters<double>(1.8, 0.8)};
  const zeno_map<double> stall{map, zeno_policy::stall};
  const zeno_map<double> resolve{map, zeno_policy::resolve};
  const orbit_end<double> end = iterate<double>(stall, {0.0, 1.0}, 100000);
  EXPECT_EQ(end.last, event::stuck);
  EXPECT_EQ(end.state.w, 0.0);
  EXPECT_EQ(end.state.tau, first_accumulation(resolve, {0.0, 1.0}).state.tau);
  EXPECT_EQ(power(map, end.state, 0), end.state);
}

TEST(Accumulation, UnderflowTakesThousandsOfImpactsAndNeverSticksAtASubnormal) {
  const impact_map<double> map{parameters<double>(1.8, 0.8)};
  const zeno_map<double> underflow{map, zeno_policy::underflow};
  std::int64_t last = 0;
  std::vector<std::int64_t> episode;
  iterate<double>(underflow, {0.0, 1.0}, 40000, [&](std::int64_t n, const step_result<double>& s) {
    EXPECT_FALSE(s.state.w > 0 && s.state.w < std::numeric_limits<double>::min()) << "subnormal at " << n;
    if (s.what == event::accumulation) {
      episode.push_back(n - last);
      last = n;
    }
  });
  ASSERT_GE(episode.size(), 3U);
  // ln(2.2e-308 / w0) / ln(0.8) ~ 3200 chattering impacts per episode, plus the flights between.
  for (std::size_t i = 1; i < episode.size(); ++i) EXPECT_GT(episode[i], 3000);
}

TEST(Accumulation, UnderflowEndsInEveryPrecision) {
  // quad underflows near 1e-4932 (~50000 impacts); MPFR is held to the same level.
  const zeno_map<mpfr50> z{impact_map<mpfr50>{parameters<mpfr50>(mpfr50("0.5"), mpfr50("0.8"))},
                           zeno_policy::underflow};
  const orbit_end<mpfr50> end = iterate<mpfr50>(z, {mpfr50(0), mpfr50("1e-4900")}, 1000000);
  EXPECT_EQ(end.last, event::rest);
  EXPECT_LT(end.steps, 1000);
}

TEST(Accumulation, NoPolicyProducesNaNOrHangs) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (zeno_policy policy : {zeno_policy::resolve, zeno_policy::stall, zeno_policy::underflow}) {
    for (double kappa : {0.9, 1.225, 1.5, 2.5}) {
      const zeno_map<double> z{impact_map<double>{parameters<double>(kappa, 0.8)}, policy};
      for (int i = 0; i < 5; ++i) {
        const orbit_end<double> end =
            iterate<double>(z, {u(rng), 5 * u(rng)}, 20000, [](std::int64_t, const step_result<double>& s) {
              EXPECT_TRUE(std::isfinite(s.state.tau) && std::isfinite(s.state.w) && s.state.w >= 0);
            });
        EXPECT_TRUE(std::isfinite(end.state.tau));
      }
    }
  }
}

}  // namespace
}  // namespace chatter

namespace chatter {
namespace {

TEST(Accumulation, RepeatedChatteringIsExactlyPeriodic) {
  // Above kappa_hat the detachment trajectory returns to chattering after a while;
  // each return starts from the same (tau_D, 0), so the motion is periodic with an
  // integer period (the paper's section 1). Iterated on the reduced phase this holds
  // bit for bit: every accumulation point has the same phase.
  for (double kappa : {1.3, 1.4, 1.8}) {
    const zeno_map<double> z{impact_map<double>{parameters<double>(kappa, 0.8)}, zeno_policy::resolve};
    std::vector<double> tau_inf;
    iterate_periodic<double>(z, {0.0, 0.0}, 200000, [&](std::int64_t, const step_result<double>& s) {
      if (s.what == event::accumulation) tau_inf.push_back(s.state.tau);
    });
    ASSERT_GE(tau_inf.size(), 3U) << kappa;
    const double period = tau_inf[1] - tau_inf[0];
    EXPECT_NEAR(period, std::round(period), 1e-9) << kappa;
    for (std::size_t i = 2; i < tau_inf.size(); ++i) {
      EXPECT_NEAR(tau_inf[i] - tau_inf[i - 1], period, 1e-9) << kappa << " episode " << i;
    }
  }
}

}  // namespace
}  // namespace chatter

namespace chatter {
namespace {

TEST(Accumulation, ChatteringThatWouldReachTheDetachmentDoesNotStick) {
  // Just before tau_D, c ~ c' d is small: a chattering sequence from d = 1e-3 before
  // D with w = 1e-5 would need about w / (c (1 - r)) ~ 8e-3 > d to accumulate, so it
  // lifts off still bouncing. resolve must follow it impact by impact (no
  // accumulation, no stick) through D; the exact (quad) map agrees.
  const double kappa = 1.4, r = 0.8;
  const zeno_map<double> z{impact_map<double>{parameters<double>(kappa, r)}, zeno_policy::resolve};
  const double tau_d = z.map().phases().tau_d;
  const impact_state<double> start{tau_d - 1e-3, 1e-5};
  bool passed_detachment = false;
  iterate_periodic<double>(z, start, 400, [&](std::int64_t, const step_result<double>& s) {
    if (passed_detachment) return false;
    EXPECT_NE(s.what, event::accumulation);
    EXPECT_NE(s.what, event::stick);
    passed_detachment = s.state.tau > tau_d;
    return true;
  });
  EXPECT_TRUE(passed_detachment);
  // The exact map in quad: bouncing all the way past tau_D, velocities nowhere near zero.
  const impact_map<quad> exact{parameters<quad>(quad(kappa), quad(r))};
  impact_state<quad> x{quad(start.tau), quad(start.w)};
  const quad d(tau_d);
  int n = 0;
  for (; n < 400 && x.tau <= d; ++n) {
    const step_result<quad> s = exact.forward(x);
    ASSERT_EQ(s.what, event::flight);
    EXPECT_GT(s.state.w, quad(1e-9));
    x = s.state;
  }
  EXPECT_GT(x.tau, d);
}

TEST(Accumulation, TheStepAsksForTheTailWhereverTheTailTestCouldTakeIt) {
  // zeno_map skips chattering_tail for velocities that its first, cheap test refuses. Around that
  // test's threshold w* = sqrt(eps) (1 + kappa)^2 / (2 pi kappa), at tau = 1/4 where c = 1 + kappa
  // and the later tests pass with it, the step must still take every tail the test takes: the
  // event and the state are chattering_tail's decision, w by w.
  const double eps = std::numeric_limits<double>::epsilon();
  for (double kappa : {0.3, 1.1, 1.8, 7.0}) {
    const parameters<double> p(kappa, 0.8);
    const zeno_map<double> z{impact_map<double>{p}, zeno_policy::resolve};
    const double threshold = std::sqrt(eps) * (1 + kappa) * (1 + kappa) / (two_pi<double>() * kappa);
    int taken = 0;
    int refused = 0;
    for (double w = threshold / 4; w < 4 * threshold; w = std::nextafter(w * 1.0001, 1.0)) {
      const impact_state<double> x{0.25, w};
      const double tail = chattering_tail(p, x);
      const step_result<double> s = z(x);
      if (tail > 0) {
        ++taken;
        EXPECT_EQ(s.what, event::accumulation) << kappa << " " << w;
        EXPECT_EQ(s.state.tau, x.tau + tail) << kappa << " " << w;
      } else {
        ++refused;
        EXPECT_EQ(s.state.tau, z.map().forward(x).state.tau) << kappa << " " << w;
      }
    }
    // The grid straddles the threshold: both answers occur.
    EXPECT_GT(taken, 1000) << kappa;
    EXPECT_GT(refused, 1000) << kappa;
  }
}

}  // namespace
}  // namespace chatter

#include "chatter/time/moreau.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/time/motion.hpp"

namespace chatter {
namespace {

// Impact times of the event-driven motion from (xi0, w0), resolve policy.
std::vector<double> event_impacts(double kappa, double r, double gap0, double w0, double t_end) {
  const zeno_map<double> z{impact_map<double>{parameters<double>(kappa, r)}, zeno_policy::resolve};
  motion<double> m{parameters<double>(kappa, r)};
  std::vector<double> times;
  simulate_events(m, z, 0.0, gap0, w0, t_end, [&](const impact_state<double>&, const step_result<double>& s) {
    if (s.what == event::flight || s.what == event::stick || s.what == event::grazing) times.push_back(s.state.tau);
  });
  return times;
}

std::vector<double> moreau_impacts(double kappa, double r, double gap0, double w0, double t_end, double h) {
  const moreau_scheme<double> scheme(parameters<double>(kappa, r), h);
  moreau_bookkeeping<double> book;
  std::vector<double> times;
  const auto steps = static_cast<std::int64_t>(std::ceil(t_end / h));
  scheme.run({0, gap0, w0}, steps, [&](const moreau_state<double>& s) {
    if (book.record(s)) times.push_back(scheme.time(s.k));
  });
  return times;
}

TEST(Moreau, FreeFlightIsSecondOrder) {
  // No contact: the scheme is the trapezoidal rule on w and xi. Error at t = 0.5 from
  // xi0 = 1, w0 = 2 (the ball is high above the table) against the closed-form flight.
  const double kappa = 1.4;
  const flight_constants<double> k(kappa);
  const flight<double> exact(k, 2.0, 0.0, 1.0, 1.0);
  std::vector<double> errors;
  for (double h : {1e-2, 5e-3, 2.5e-3}) {
    const moreau_scheme<double> scheme(parameters<double>(kappa, 0.8), h);
    const moreau_state<double> end = scheme.run({0, 1.0, 2.0}, std::llround(0.5 / h), [](const auto&) {});
    errors.push_back(std::abs(end.gap - exact.at(0.5).gap) + std::abs(end.velocity - exact.at(0.5).velocity));
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.2);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 2.0, 0.2);
}

TEST(Moreau, ImpactTimesConvergeToTheEventDrivenMotionAtFirstOrder) {
  // kappa = 0.9, r = 0.8 from xi0 = 0.5, w0 = 0: the first 6 impacts of a bouncing
  // that decays into chattering (at kappa = 1.1 the same drop meets a sensitive
  // near-grazing flight by the fourth impact, which amplifies the error 100-fold).
  // Mean impact-time error at h, h/2, h/4, h/8.
  const double kappa = 0.9, r = 0.8;
  const std::vector<double> exact = event_impacts(kappa, r, 0.5, 0.0, 8.0);
  ASSERT_GE(exact.size(), 6U);
  std::vector<double> errors;
  for (double h : {4e-4, 2e-4, 1e-4, 5e-5}) {
    const std::vector<double> got = moreau_impacts(kappa, r, 0.5, 0.0, 8.0, h);
    ASSERT_GE(got.size(), 6U);
    double sum = 0;
    for (int i = 0; i < 6; ++i) sum += std::abs(got[i] - exact[i]);
    errors.push_back(sum / 6);
  }
  // Least-squares slope of log(error) against log(h).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < 4; ++i) {
    const double x = -i * std::log(2.0), y = std::log(errors[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  EXPECT_GT(slope, 0.7) << errors[0] << " " << errors[3];
  EXPECT_LT(slope, 1.5) << errors[0] << " " << errors[3];
  EXPECT_LT(errors[3], 20 * 5e-5);  // measured: about 13 h, the constant of a first-order scheme through impacts
}

TEST(Moreau, PenetrationIsOfOrderH) {
  const double h = 1e-3;
  const moreau_scheme<double> scheme(parameters<double>(1.8, 0.8), h);
  double lowest = 0;
  double fastest = 0;
  scheme.run({0, 0.0, 1.0}, 200000, [&](const moreau_state<double>& s) {
    lowest = std::min(lowest, s.gap);
    fastest = std::max(fastest, std::abs(s.velocity));
  });
  EXPECT_LT(lowest, 0.0);           // the scheme does penetrate ...
  EXPECT_GT(lowest, -fastest * h);  // ... by less than one step at the largest speed
}

TEST(Moreau, AnImpactStepRemovesExactlyTheNewtonShareOfKineticEnergy) {
  // At a step whose impulse follows a flight step, the one-contact LCP gives
  // w_k+1 = -r w_k: the kinetic energy w^2 / 2 drops by the factor r^2 exactly.
  const double r = 0.8;
  const moreau_scheme<double> scheme(parameters<double>(1.4, r), 1e-4);
  moreau_bookkeeping<double> book;
  double before = 0;
  int impacts = 0;
  scheme.run({0, 0.3, 0.0}, 500000, [&](const moreau_state<double>& s) {
    if (book.record(s) && before < -1e-3) {
      EXPECT_DOUBLE_EQ(s.velocity, -r * before);
      EXPECT_NEAR(s.velocity * s.velocity, r * r * before * before, 1e-15);
      ++impacts;
    }
    before = s.velocity;
  });
  EXPECT_GT(impacts, 50);
}

TEST(Moreau, BallOnATableBelowOneGStaysInOneContactPhase) {
  const moreau_scheme<double> scheme(parameters<double>(0.7, 0.8), 1e-3);
  moreau_bookkeeping<double> book;
  scheme.run({0, 0.0, 0.0}, 10000, [&](const moreau_state<double>& s) { book.record(s); });
  EXPECT_EQ(book.impacts, 1);
  EXPECT_EQ(book.contact_phases, 1);
  EXPECT_EQ(book.run, 10000);
}

TEST(Moreau, RotatedForcingStaysExact) {
  // Over 10^6 steps the rotated sine (resynchronised every 64 steps) gives the same
  // free-flight velocity as the exact forcing summed directly.
  const double h = 1e-4;
  const moreau_scheme<double> scheme(parameters<double>(1.3, 0.8), h);
  const moreau_state<double> end = scheme.run({0, 1e9, 0.0}, 1000000, [](const auto&) {});
  long double direct = 0;
  for (std::int64_t k = 0; k < 1000000; ++k) direct += h * (scheme.forcing(k) + scheme.forcing(k + 1)) / 2;
  EXPECT_NEAR(end.velocity, static_cast<double>(direct), 1e-9);
}

TEST(Moreau, RejectsABadStep) {
  EXPECT_THROW(moreau_scheme<double>(parameters<double>(1.3, 0.8), 0.0), error);
  EXPECT_THROW(moreau_scheme<double>(parameters<double>(1.3, 0.8), -1e-3), error);
  EXPECT_THROW(moreau_scheme<double>(parameters<double>(1.3, 0.8), std::nan("")), error);
}

}  // namespace
}  // namespace chatter

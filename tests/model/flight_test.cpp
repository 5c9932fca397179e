#include "chatter/model/flight.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "chatter/real_types.hpp"

namespace chatter {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Reference: the paper's eq. (16) written directly in 1000-digit arithmetic.
// The terms are of order 1 and xi(s) is as small as 1e-600 here, so the
// cancellation needs ~620 digits; 1000 leave a wide margin.
using mpfr1000 =
    boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<1000>, boost::multiprecision::et_off>;
template <class Real = mpfr50>
Real direct_gap(double kappa, double tau, double v, double s) {
  const Real pi = boost::math::constants::pi<Real>();
  const Real k(kappa), t(tau), w(v), x(s);
  return w * x - x * x + k / (2 * pi * pi) * (sin(2 * pi * (t + x)) - sin(2 * pi * t) - 2 * pi * x * cos(2 * pi * t));
}

flight<double> make(const flight_constants<double>& k, double tau, double v) {
  return {k, v, std::sin(2 * M_PI * tau), std::cos(2 * M_PI * tau)};
}

TEST(Flight, GapRateHasFullRelativeAccuracyDownToTinyTimes) {
  // xi(s)/s near s = 0 is v - c s: the naive form loses everything below s ~ 1e-8.
  const flight_constants<double> k(1.8);
  for (double tau : {0.1, 0.3, 0.6, 0.9}) {
    for (int e = 0; e <= 300; e += 20) {
      const double v = std::pow(10.0, -e);
      const flight<double> f = make(k, tau, v);
      for (double frac : {0.3, 0.9, 2.0}) {
        const double s = frac * v;
        const mpfr1000 ref = direct_gap<mpfr1000>(1.8, tau, v, s) / mpfr1000(s);
        // Reference built from the double inputs, so only the evaluation is tested.
        const flight_point<double> p = f.at(s);
        const double scale = std::abs(v) + s;  // size of the terms of xi/s
        EXPECT_LT(std::abs(static_cast<double>((mpfr1000(p.gap_rate) - ref) / scale)), 16 * eps)
            << "tau=" << tau << " v=" << v << " s=" << s;
      }
    }
  }
}

TEST(Flight, DerivativesAreConsistent) {
  const flight_constants<double> k(1.4);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double tau = u(rng), v = 3 * u(rng), s = 0.01 + 2 * u(rng);
    const flight<double> f = make(k, tau, v);
    const double h = 1e-5;
    const flight_point<double> p = f.at(s), lo = f.at(s - h), hi = f.at(s + h);
    // Central differences: error O(h^2 xi''') ~ 1e-9.
    EXPECT_NEAR(p.velocity, (hi.gap - lo.gap) / (2 * h), 1e-8);
    EXPECT_NEAR(p.acceleration, (hi.velocity - lo.velocity) / (2 * h), 1e-8);
    EXPECT_NEAR(p.jerk, (hi.acceleration - lo.acceleration) / (2 * h), 1e-7);
    EXPECT_NEAR(p.acceleration, -2 * (1 + 1.4 * std::sin(2 * M_PI * (tau + s))), 1e-12);
    EXPECT_NEAR(p.gap, static_cast<double>(direct_gap(1.4, tau, v, s)), 16 * eps * f.gap_scale(s));
  }
}

TEST(Flight, DurationBoundIsPastEveryLanding) {
  const flight_constants<double> k(2.5);
  for (double tau : {0.0, 0.2, 0.55, 0.8}) {
    for (double v : {0.0, 0.5, 4.0}) {
      const flight<double> f = make(k, tau, v);
      const double bound = f.duration_bound();
      for (double s = bound; s < bound + 3; s += 0.01) EXPECT_LT(f.at(s).gap, 0.0) << s;
    }
  }
}

TEST(Flight, KnownPhaseEvaluationMatchesTheGeneralOne) {
  // At s with a known end phase the sincos is replaced by a rotation.
  const flight_constants<double> k(1.6);
  const double tau = 0.137, v = 1.3;
  const flight<double> f = make(k, tau, v);
  for (double s : {0.05, 0.2, 0.7, 1.9}) {
    const double end = 2 * M_PI * (tau + s);
    const flight_point<double> a = f.at(s), b = f.at_known_phase(s, std::sin(end), std::cos(end));
    EXPECT_NEAR(a.gap, b.gap, 16 * eps * f.gap_scale(s)) << s;
    EXPECT_NEAR(a.velocity, b.velocity, 32 * eps) << s;
    EXPECT_NEAR(a.acceleration, b.acceleration, 32 * eps) << s;
  }
}

TEST(Flight, VelocityCarriedOverAStepMatchesANewEvaluation) {
  const flight_constants<double> k(1.7);
  const flight<double> f = make(k, 0.41, 1.2);
  for (double s : {0.01, 0.3, 1.1}) {
    const flight_point<double> p = f.at(s);
    for (double d : {-1e-3, -1e-7, 1e-9, 1e-4, 0.2}) {
      EXPECT_NEAR(f.velocity_after(p, d), f.at(s + d).velocity, 8 * eps) << s << " " << d;
    }
  }
}

TEST(Flight, TableAtRestIsAParabola) {
  // kappa = 0: xi = v s - s^2 exactly (closed form).
  const flight_constants<double> k(0.0);
  const flight<double> f = make(k, 0.3, 2.0);
  EXPECT_DOUBLE_EQ(f.at(0.5).gap, 0.75);
  EXPECT_DOUBLE_EQ(f.at(0.5).velocity, 1.0);
  EXPECT_DOUBLE_EQ(f.at(0.5).acceleration, -2.0);
}

TEST(SinMinusIdentity, SeriesAndDirectFormAgreeAtTheSwitch) {
  const mpfr50 y("0.49999");
  const double ref = static_cast<double>((sin(y) - y) / y);
  EXPECT_NEAR(sin_minus_identity_over_identity(0.49999, std::sin(0.49999)), ref, 4 * eps * std::abs(ref));
  EXPECT_NEAR(sin_minus_identity_over_identity(0.5, std::sin(0.5)), static_cast<double>((sin(mpfr50(0.5)) - 0.5) / 0.5),
              8 * eps);
  EXPECT_EQ(sin_minus_identity_over_identity(1e-200, 1e-200), 0.0);  // -y^2/6 underflows: right to the last bit
}

// The series cut short where the later terms cannot move the sum (sin_series) is the whole
// series to the last bit: at random y over 40 binades and just around every cut.
template <class Real>
void expect_short_sums_exact() {
  const sin_series<Real>& series = sin_series_coefficients<Real>();
  auto full_sum = [&](const Real& y) {
    const Real y2 = y * y;
    Real sum = series.c.back();
    for (std::size_t k = series.c.size() - 1; k-- > 0;) sum = series.c[k] + y2 * sum;
    return Real(y2 * sum);
  };
  std::vector<Real> ys;
  std::mt19937_64 random(20261220);
  std::uniform_real_distribution<double> binade(-40, -1);
  for (int i = 0; i < 20000; ++i) ys.push_back(Real(std::exp2(binade(random))));
  std::uniform_real_distribution<double> nudge(-1e-3, 1e-3);
  for (const Real& t : series.exact_below) {
    using std::sqrt;
    for (int i = 0; i < 200; ++i) ys.push_back(Real(sqrt(t) * Real(1 + nudge(random))));
  }
  int short_sums = 0;
  for (const Real& y : ys) {
    if (y * y < series.exact_below.back()) ++short_sums;
    ASSERT_TRUE(sin_minus_identity_over_identity(y, Real(0)) == full_sum(y)) << static_cast<double>(y);
  }
  EXPECT_GT(short_sums, 1000);  // the cut is exercised
}

TEST(SinMinusIdentity, ShortSumsAreTheWholeSeriesToTheLastBit) {
  expect_short_sums_exact<double>();
  expect_short_sums_exact<long double>();
  expect_short_sums_exact<quad>();
}

}  // namespace
}  // namespace chatter

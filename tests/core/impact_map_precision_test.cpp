// One implementation, four precisions: double, long double and quad against the
// 50-digit MPFR map as reference, on random states and on the grazing set B^1.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"
#include "core/grazing_set.hpp"

namespace chatter {
namespace {

struct outcome {
  mpfr50 tau;
  mpfr50 w;
  mpfr50 flight_time;
  event what;
};

template <real_number Real>
outcome step_in(double kappa, double r, const impact_state<double>& x, direction d) {
  // Parameters and state are the same binary values in every precision, so only
  // the arithmetic differs.
  const impact_map<Real> map{parameters<Real>(Real(kappa), Real(r))};
  const step_result<Real> s = map.step({Real(x.tau), Real(x.w)}, d);
  auto up = [](const Real& v) { return mpfr50(parse_real<mpfr50>(format_real(v))); };
  return {up(s.state.tau), up(s.state.w), up(s.flight_time), s.what};
}

// Agreement to `digits_lost` below the type's epsilon, relative to the flight
// time; near-grazing landings are ill-conditioned by 1 / w_next (dtau'/dw ~ 1/w').
template <real_number Real>
void expect_agrees(const outcome& got, const outcome& ref, double slack, const std::string& where) {
  const double e = static_cast<double>(epsilon<Real>());
  const double cond = std::max(1.0, 1.0 / static_cast<double>(ref.w));
  const double tol = slack * e * cond;
  EXPECT_EQ(got.what, ref.what) << where;
  EXPECT_LT(static_cast<double>(abs(got.flight_time - ref.flight_time)), tol * static_cast<double>(1 + ref.flight_time))
      << precision_name<Real>() << " " << where;
  EXPECT_LT(static_cast<double>(abs(got.w - ref.w)), tol * static_cast<double>(1 + ref.w))
      << precision_name<Real>() << " " << where;
}

TEST(Precision, AllTypesAgreeOnRandomStates) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double kappa : {0.8, 1.1, 1.3, 1.8, 3.0}) {
    for (direction d : {direction::forward, direction::backward}) {
      for (int i = 0; i < 150; ++i) {
        const impact_state<double> x{2 * u(rng) - 1, 4 * u(rng)};
        const outcome ref = step_in<mpfr50>(kappa, 0.8, x, d);
        const std::string where = "kappa=" + std::to_string(kappa) + " tau=" + format_real(x.tau) +
                                  " w=" + format_real(x.w) + (d == direction::forward ? " P" : " P^-1");
        expect_agrees<double>(step_in<double>(kappa, 0.8, x, d), ref, 256, where);
        expect_agrees<long double>(step_in<long double>(kappa, 0.8, x, d), ref, 256, where);
        expect_agrees<quad>(step_in<quad>(kappa, 0.8, x, d), ref, 256, where);
      }
    }
  }
}

TEST(Precision, AllTypesAgreeNextToTheGrazingSet) {
  // B^1 (core/grazing_set.hpp): the states whose next impact grazes. One step of P is
  // discontinuous there; 1e-9 below it the ball dips under the table and lands
  // with w ~ 1e-4, 1e-9 above it flies past to a much later impact. Every
  // precision must land on the same side with the same numbers.
  int dips = 0;
  int passes = 0;
  for (double kappa : {1.25, 1.8, 2.5}) {
    for (const testing_support::grazing_point& b : testing_support::grazing_set_points(kappa)) {
      const double tau_g = b.tau_g;
      const double tau0 = b.start.tau;
      const double w0 = b.start.w;
      for (double dw : {-1e-9, 1e-9}) {
        const impact_state<double> x{tau0, w0 + dw};
        const outcome ref = step_in<mpfr50>(kappa, 0.8, x, direction::forward);
        const bool dipped = abs(ref.tau - mpfr50(tau_g)) < mpfr50(1e-3);
        (dipped ? dips : passes) += 1;
        EXPECT_EQ(dipped, dw < 0) << "kappa=" << kappa << " tau_g=" << tau_g;
        const std::string where =
            "kappa=" + std::to_string(kappa) + " tau_g=" + std::to_string(tau_g) + " dw=" + std::to_string(dw);
        expect_agrees<double>(step_in<double>(kappa, 0.8, x, direction::forward), ref, 256, where);
        expect_agrees<long double>(step_in<long double>(kappa, 0.8, x, direction::forward), ref, 256, where);
        expect_agrees<quad>(step_in<quad>(kappa, 0.8, x, direction::forward), ref, 256, where);
      }
      // On B^1 itself (to double's rounding) every precision lands at the grazing phase.
      const outcome on = step_in<double>(kappa, 0.8, {tau0, w0}, direction::forward);
      EXPECT_LT(static_cast<double>(abs(on.tau - mpfr50(tau_g))), 1e-6);
      EXPECT_LT(static_cast<double>(on.w), 1e-6);
    }
  }
  EXPECT_EQ(dips, 21);
  EXPECT_EQ(passes, 21);
}

TEST(Precision, FiftyDigitsRoundTrip) {
  const impact_map<mpfr50> map(parameters<mpfr50>(mpfr50("1.8"), mpfr50("0.8")));
  const impact_state<mpfr50> x{mpfr50("0.123"), mpfr50("1.7")};
  const step_result<mpfr50> f = map.forward(x);
  const step_result<mpfr50> b = map.backward(f.state);
  EXPECT_LT(abs(b.state.tau - x.tau), mpfr50("1e-45"));
  EXPECT_LT(abs(b.state.w - x.w), mpfr50("1e-45"));
}

}  // namespace
}  // namespace chatter

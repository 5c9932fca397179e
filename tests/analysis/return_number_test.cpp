// The return number R (paper, section 5, Fig. 12), its reliability check, the dynamic
// chattering-region test it rests on, and the run-time-precision MPFR type it needs.
//
// Reference values, all r = 0.8, computed with this library (follow_detachment_orbit) in
// quad, mpfr50 and mpfr_dynamic at 60, 100 and 200 digits, which all agree at kappa = 1.4:
// R = 43, tau_inf = 15.3610052028817393308..., period 15. At kappa = 1.8 they do not agree
// (737 in quad, 1451 mpfr50, 1274 / 866 / 347 at 60 / 100 / 200 digits; the proven period is
// 156): any period double gives there is an artefact of its rounding.
#include "chatter/analysis/return_number.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"

namespace chatter {
namespace {

TEST(MpfrDynamic, PrecisionFollowsTheThreadDefault) {
  const precision_scope<mpfr_dynamic> scope(60);
  EXPECT_EQ(precision_bits<mpfr_dynamic>(), 201);  // MPFR's bits for 60 digits
  EXPECT_LT(epsilon<mpfr_dynamic>(), mpfr_dynamic("1e-59"));
  EXPECT_GT(epsilon<mpfr_dynamic>(), mpfr_dynamic("1e-61"));
  EXPECT_EQ(round_trip_digits<mpfr_dynamic>(), 63);
  const mpfr_dynamic x = parse_real<mpfr_dynamic>("0.1234567890123456789012345678901234567890123456789012345678901");
  EXPECT_EQ(parse_real<mpfr_dynamic>(format_real(x)), x);
  {
    const precision_scope<mpfr_dynamic> inner(200);
    EXPECT_EQ(precision_bits<mpfr_dynamic>(), 666);
  }
  EXPECT_EQ(precision_bits<mpfr_dynamic>(), 201);  // restored
}

TEST(MpfrDynamic, MapAgreesWithMpfr50) {
  // Ten steps of P from a few states: 60 run-time digits against 50 compile-time ones.
  // The orbit is chaotic (a digit or so lost per step here), so 1e-40 leaves 10 digits of room.
  const precision_scope<mpfr_dynamic> scope(60);
  for (const char* kappa : {"1.1", "1.4", "1.8"}) {
    const impact_map<mpfr50> a{parameters<mpfr50>(mpfr50(kappa), mpfr50("0.8"))};
    const impact_map<mpfr_dynamic> b{parameters<mpfr_dynamic>(mpfr_dynamic(kappa), mpfr_dynamic("0.8"))};
    impact_state<mpfr50> x{mpfr50("0.1"), mpfr50("1.3")};
    impact_state<mpfr_dynamic> y{mpfr_dynamic("0.1"), mpfr_dynamic("1.3")};
    for (int n = 0; n < 10; ++n) {
      const step_result<mpfr50> sa = a.forward(x);
      const step_result<mpfr_dynamic> sb = b.forward(y);
      ASSERT_EQ(sa.what, sb.what) << kappa << " step " << n;
      x = sa.state;
      y = sb.state;
      EXPECT_LT(abs(mpfr_dynamic(format_real(x.tau)) - y.tau), mpfr_dynamic("1e-40")) << kappa << " step " << n;
      EXPECT_LT(abs(mpfr_dynamic(format_real(x.w)) - y.w), mpfr_dynamic("1e-40")) << kappa << " step " << n;
    }
  }
}

TEST(ChatteringRegion, RestAndObviousOutside) {
  const zeno_map<double> map{impact_map<double>{parameters<double>(1.4, 0.8)}, zeno_policy::resolve};
  const double tau_d = map.phases().tau_d;
  // At rest in S: in the region at once, no impact.
  const chattering_region_test<double> rest = chatters_before_detachment(map, {0.2, 0.0}, 100);
  EXPECT_TRUE(rest.in_region());
  EXPECT_EQ(rest.impacts, 0);
  EXPECT_EQ(rest.tau_inf, 0.2);
  EXPECT_DOUBLE_EQ(rest.detachment, tau_d);
  // A fast ball just after lift-off flies past the next detachment instant.
  const chattering_region_test<double> fast = chatters_before_detachment(map, {tau_d + 0.01, 3.0}, 100);
  EXPECT_EQ(fast.verdict, region_verdict::outside);
  EXPECT_DOUBLE_EQ(fast.detachment, tau_d + 1);
  // A slow ball early in S chatters down before tau_D.
  const chattering_region_test<double> slow = chatters_before_detachment(map, {0.0, 0.05}, 1000);
  EXPECT_TRUE(slow.in_region());
  EXPECT_EQ(slow.last, event::accumulation);
  EXPECT_GT(slow.tau_inf, 0.0);
  EXPECT_LT(slow.tau_inf, tau_d);
  // A budget too small to decide.
  EXPECT_EQ(chatters_before_detachment(map, {0.0, 0.05}, 3).verdict, region_verdict::undecided);
  EXPECT_THROW(
      chatters_before_detachment(
          zeno_map<double>{impact_map<double>{parameters<double>(0.9, 0.8)}, zeno_policy::resolve}, {0.0, 0.1}, 10),
      error);
}

TEST(ChatteringRegion, TheCallersPolicyDecides) {
  // Stall ends stuck where resolve rests: the same verdicts and tau_inf. Underflow, with no
  // accumulation point, is refused.
  const zeno_map<double> resolve{impact_map<double>{parameters<double>(1.4, 0.8)}, zeno_policy::resolve};
  const zeno_map<double> stall{resolve.map(), zeno_policy::stall};
  const double tau_d = resolve.phases().tau_d;
  for (const impact_state<double>& x : {impact_state<double>{0.0, 0.05}, impact_state<double>{tau_d + 0.01, 3.0},
                                        impact_state<double>{0.2, 0.0}, impact_state<double>{0.3, 0.2}}) {
    const chattering_region_test<double> r = chatters_before_detachment(resolve, x, 1000);
    const chattering_region_test<double> s = chatters_before_detachment(stall, x, 1000);
    EXPECT_EQ(s.verdict, r.verdict) << x.tau << " " << x.w;
    EXPECT_EQ(s.tau_inf, r.tau_inf) << x.tau << " " << x.w;
    EXPECT_EQ(s.impacts, r.impacts) << x.tau << " " << x.w;
  }
  const chattering_region_test<double> slow = chatters_before_detachment(stall, {0.0, 0.05}, 1000);
  EXPECT_TRUE(slow.in_region());
  EXPECT_EQ(slow.last, event::stuck);
  EXPECT_THROW(chatters_before_detachment(zeno_map<double>{resolve.map(), zeno_policy::underflow}, {0.0, 0.05}, 1000),
               error);
}

TEST(ReturnNumber, TheCallersPolicyDecides) {
  // The return is decided at the first accumulation point, which stall and resolve both reach.
  const impact_map<quad> map{parameters<quad>(quad(1.4), quad(0.8))};
  const detachment_return<quad> r = follow_detachment_orbit(zeno_map<quad>{map, zeno_policy::resolve}, 10000);
  const detachment_return<quad> s = follow_detachment_orbit(zeno_map<quad>{map, zeno_policy::stall}, 10000);
  EXPECT_EQ(s.status, return_status::returned);
  EXPECT_EQ(s.R, 43);
  EXPECT_EQ(s.R, r.R);
  EXPECT_EQ(s.tau_inf, r.tau_inf);
  EXPECT_EQ(s.period, r.period);
  EXPECT_EQ(s.impacts, r.impacts);
  EXPECT_THROW(follow_detachment_orbit(zeno_map<quad>{map, zeno_policy::underflow}, 10000), error);
  const return_number_result<double> low = return_number<double, quad>(1.4, 0.8, zeno_policy::stall, 10000);
  EXPECT_EQ(low.low.R, 43);
  const return_number_result<double> low_resolve = return_number<double, quad>(1.4, 0.8, zeno_policy::resolve, 10000);
  EXPECT_EQ(low.agreed, low_resolve.agreed);
  EXPECT_EQ(low.low.tau_inf, low_resolve.low.tau_inf);
  EXPECT_THROW((return_number<double, quad>(1.4, 0.8, zeno_policy::underflow, 10000)), error);
  auto none = [](std::int64_t, std::int64_t) {};
  EXPECT_THROW((return_number_sweep<double, quad>(std::vector<double>{1.3, 1.4, 1.5}, 0.8, zeno_policy::underflow, 10,
                                                  0, 1, none)),
               error);
}

TEST(ReturnNumber, ChattersDirectlyBelowThreshold) {
  for (double kappa : {1.1, 1.2}) {
    const return_number_result<double> r = return_number<double, quad>(kappa, 0.8, zeno_policy::resolve, 10000);
    EXPECT_TRUE(r.converged) << kappa;
    EXPECT_EQ(r.low.R, 0) << kappa;
    EXPECT_EQ(r.low.period, 1) << kappa;
    const double tau_d = phase_geometry<double>(kappa).tau_d;
    EXPECT_LT(r.low.tau_inf, tau_d + 1) << kappa;
  }
}

TEST(ReturnNumber, Kappa14AgreesWithTheDynamicRegionTest) {
  // Off-by-one guard: x_1 .. x_R are outside the ICR by the dynamic test, x_(R+1) inside.
  const zeno_map<quad> map{impact_map<quad>{parameters<quad>(quad(1.4), quad(0.8))}, zeno_policy::resolve};
  std::vector<impact_state<quad>> orbit;
  const detachment_return<quad> d = follow_detachment_orbit(map, 10000, [&](std::int64_t, const impact_state<quad>& x) {
    orbit.push_back(x);
    return true;
  });
  ASSERT_EQ(d.status, return_status::returned);
  ASSERT_EQ(d.R, 43);
  EXPECT_EQ(d.period, 15);
  EXPECT_NEAR(static_cast<double>(d.tau_inf), 15.36100520288174, 1e-12);
  for (std::int64_t j = 1; j <= d.R + 1; ++j) {
    const chattering_region_test<quad> t =
        chatters_before_detachment(map, orbit[static_cast<std::size_t>(j - 1)], 100000);
    EXPECT_EQ(t.in_region(), j == d.R + 1) << "x_" << j;
  }
}

TEST(ReturnNumber, BudgetBoundaryIsExact) {
  // R = 43 at kappa = 1.4: returned iff R_max >= 43.
  const zeno_map<quad> map{impact_map<quad>{parameters<quad>(quad(1.4), quad(0.8))}, zeno_policy::resolve};
  EXPECT_EQ(follow_detachment_orbit(map, 43).status, return_status::returned);
  EXPECT_EQ(follow_detachment_orbit(map, 42).status, return_status::no_return);
  EXPECT_EQ(follow_detachment_orbit(map, 0).status, return_status::no_return);
}

TEST(ReturnNumber, TheOrbitReturnsToTheDetachmentPointAfterThePeriod) {
  // iterate_periodic of the exact map from (tau_D, 0): after the accumulation the stick rule
  // lifts off at tau_D + period, and the impacts then repeat those of the first lap.
  const zeno_map<quad> z{impact_map<quad>{parameters<quad>(quad(1.4), quad(0.8))}, zeno_policy::resolve};
  const detachment_return<quad> d = follow_detachment_orbit(z, 10000);
  ASSERT_EQ(d.period, 15);
  const quad tau_d = z.phases().tau_d;
  std::vector<impact_state<quad>> lap;
  bool lifted = false;
  std::int64_t after = 0;
  iterate_periodic<quad>(z, {tau_d, quad(0)}, 100000, [&](std::int64_t, const step_result<quad>& s) {
    if (!lifted) {
      if (s.what == event::stick) {
        lifted = true;
        EXPECT_LT(abs(s.state.tau - s.flight_time - (tau_d + 15)), quad(1e-25));  // lift-off phase
        EXPECT_LT(abs(s.state.tau - 15 - lap.front().tau), quad(1e-25));
        EXPECT_LT(abs(s.state.w - lap.front().w), quad(1e-25));
        return true;
      }
      if (s.what == event::flight) lap.push_back(s.state);
      return true;
    }
    ++after;
    const impact_state<quad>& first = lap[static_cast<std::size_t>(after)];
    // The second lap parts from the first as chaos amplifies the rounding of the lift-off phase.
    if (after < 20) {
      EXPECT_LT(abs(s.state.tau - 15 - first.tau), quad(1e-15)) << after;
    }
    return after < 20;
  });
  EXPECT_TRUE(lifted);
}

TEST(ReturnNumber, ReliabilityAtKappa14And18) {
  // kappa = 1.4: double finds R = 43 too, but its orbit parts from quad's (tau_inf off by 0.02),
  // so it is not converged; quad against 60 digits is.
  const return_number_result<double> d = return_number<double, quad>(1.4, 0.8, zeno_policy::resolve, 10000);
  EXPECT_EQ(d.low.R, 43);
  EXPECT_FALSE(d.converged);
  EXPECT_GT(d.agreed, 10);
  EXPECT_LT(d.agreed, 43);
  const precision_scope<mpfr_dynamic> scope(60);
  const return_number_result<quad> q =
      return_number<quad, mpfr_dynamic>(quad(1.4), quad(0.8), zeno_policy::resolve, 10000);
  EXPECT_TRUE(q.converged);
  EXPECT_EQ(q.low.R, 43);
  EXPECT_EQ(q.high.R, 43);
  EXPECT_EQ(q.high.period, 15);
  // kappa = 1.8: the return (R = 147, period 156, proven at 1674 digits by return-number
  // --precision auto) lies beyond what double and quad can follow; they part, unconverged. Which
  // wrong values they give depends on the last bits of the landing solver, so only that is asserted.
  const return_number_result<double> e = return_number<double, quad>(1.8, 0.8, zeno_policy::resolve, 10000);
  EXPECT_FALSE(e.converged);
  EXPECT_THROW((return_number<quad, double>(quad(1.4), quad(0.8), zeno_policy::resolve, 10)), error);
}

TEST(ReturnNumber, ReportsProgressThroughBothOrbits) {
  // kappa = 1.24 (r = 0.8) has no return: none within 2000 impacts, proven (return-number
  // --precision auto --max-impacts 2000), and in double the detachment orbit settles on a periodic
  // orbit within 1000 impacts (chatter orbit --tau 0.6495 --w 0 gives the same state after 1000 and
  // 400000 impacts). The low orbit runs to R_max and reports at every 2^16 impacts; its result does
  // not depend on it.
  std::vector<double> reported;
  const return_number_result<double> a = return_number<double, long double>(1.24, 0.8, zeno_policy::resolve, 200000,
                                                                            [&](double f) { reported.push_back(f); });
  const return_number_result<double> b = return_number<double, long double>(1.24, 0.8, zeno_policy::resolve, 200000);
  EXPECT_EQ(a.low.status, return_status::no_return);
  EXPECT_EQ(b.low.status, a.low.status);
  EXPECT_EQ(b.agreed, a.agreed);
  ASSERT_EQ(reported.size(), 3U);  // impacts 65536, 131072, 196608 of the low orbit
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_NEAR(reported.back(), 196608.0 / 400002, 1e-12);
}

TEST(ReturnNumber, SweepDoesNotDependOnThreads) {
  const linear_grid<double> grid{1.3, 1.7, 24};
  auto none = [](std::int64_t, std::int64_t) {};
  const auto one =
      return_number_sweep<double, mpfr_dynamic>(grid.points(), 0.8, zeno_policy::resolve, 2000, 40, 1, none);
  const auto two =
      return_number_sweep<double, mpfr_dynamic>(grid.points(), 0.8, zeno_policy::resolve, 2000, 40, 2, none);
  ASSERT_EQ(one.size(), two.size());
  int converged = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].low.R, two[i].low.R);
    EXPECT_EQ(one[i].converged, two[i].converged);
    EXPECT_EQ(one[i].agreed, two[i].agreed);
    EXPECT_EQ(one[i].high.R, two[i].high.R);
    converged += one[i].converged;
  }
  EXPECT_GT(converged, 0);
  EXPECT_LT(converged, 24);
  EXPECT_THROW((return_number_sweep<double, quad>(std::vector<double>{1.0, 1.25, 1.5}, 0.8, zeno_policy::resolve, 10, 0,
                                                  1, none)),
               error);
}

}  // namespace
}  // namespace chatter

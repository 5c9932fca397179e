// The wire format: every value type a sweep's results hold comes back with the same bits (and,
// for MPFR and balls, the same precision and radius); a message cut short is an error.
#include "chatter/sweep/wire.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/return_number.hpp"

namespace chatter {
namespace {

template <class T>
T round_trip(const T& x) {
  wire_writer w;
  put(w, x);
  wire_reader r(w.bytes());
  T y{};
  get(r, y);
  EXPECT_TRUE(r.done());
  return y;
}

TEST(Wire, FloatingTypesKeepTheirBits) {
  for (double x : {0.1, -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()}) {
    const double y = round_trip(x);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y)) << x;
  }
  EXPECT_EQ(round_trip(static_cast<long double>(1) / 3), static_cast<long double>(1) / 3);
  EXPECT_EQ(round_trip(quad(1) / 3), quad(1) / 3);
  EXPECT_TRUE(std::isnan(round_trip(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Wire, MpfrValuesKeepTheirPrecisionAndBits) {
  EXPECT_EQ(round_trip(mpfr50(1) / 3), mpfr50(1) / 3);
  const precision_scope<mpfr_dynamic> scope(120);
  const mpfr_dynamic third = mpfr_dynamic(1) / 3;
  mpfr_dynamic back;
  {
    const precision_scope<mpfr_dynamic> other(20);  // the receiver's own default differs
    back = round_trip(third);
  }
  EXPECT_EQ(mpfr_get_prec(back.backend().data()), mpfr_get_prec(third.backend().data()));
  EXPECT_EQ(back, third);
}

TEST(Wire, BallsKeepMidpointAndRadius) {
  const precision_scope<ball> scope(60);
  const ball x = ball::from_decimal("0.8") / 3;
  const ball y = round_trip(x);
  EXPECT_TRUE(arb_equal(x.get(), y.get()));
  EXPECT_GT(arf_cmpabs_2exp_si(arb_midref(y.get()), -10), 0);
}

TEST(Wire, TextsMessagesAndVectors) {
  EXPECT_EQ(round_trip(std::string("return ,\n\0 x", 11)), std::string("return ,\n\0 x", 11));
  const char* none = nullptr;
  EXPECT_EQ(round_trip(none), nullptr);
  const char* message = "the decision not settled";
  const char* back = round_trip(message);
  EXPECT_STREQ(back, message);
  EXPECT_EQ(round_trip(message), back);  // the same text is kept once
  const std::vector<double> v{1.5, -2, 3e300};
  EXPECT_EQ(round_trip(v), v);
}

TEST(Wire, ResultStructsTravelMemberByMember) {
  return_number_result<quad> x{quad(1.4), {}, {}, true, 350};
  x.low = {return_status::returned, 43, quad(15.5) / 3, 15, 254, nullptr};
  x.high = {return_status::undecided, -1, quad(0), 0, 12, "a comparison of overlapping balls"};
  const return_number_result<quad> y = round_trip(x);
  EXPECT_EQ(y.kappa, x.kappa);
  EXPECT_EQ(y.low.R, 43);
  EXPECT_EQ(y.low.tau_inf, x.low.tau_inf);
  EXPECT_EQ(y.low.reason, nullptr);
  EXPECT_STREQ(y.high.reason, "a comparison of overlapping balls");
  EXPECT_EQ(y.high.status, return_status::undecided);
  EXPECT_TRUE(y.converged);
  EXPECT_EQ(y.agreed, 350);

  const precision_scope<ball> scope(40);
  proven_return p;
  p.status = return_status::returned;
  p.proven = true;
  p.R = 43;
  p.tau_inf = ball::from_decimal("15.357444607829237389703") / 1;
  p.digits = 56;
  p.reason = "none, with a comma";
  const proven_return q = round_trip(p);
  EXPECT_TRUE(arb_equal(q.tau_inf.get(), p.tau_inf.get()));
  EXPECT_EQ(q.reason, p.reason);
  EXPECT_EQ(q.digits, 56);
  EXPECT_TRUE(q.proven);
}

TEST(Wire, AMessageCutShortIsAnError) {
  wire_writer w;
  put(w, std::string("twelve bytes"));
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 1);
  wire_reader r(cut);
  std::string s;
  EXPECT_THROW(get(r, s), std::logic_error);
}

}  // namespace
}  // namespace chatter

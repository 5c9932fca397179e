// Where two computations of one orbit part: only the phases are compared, index by index, so
// identical orbits never part and a change of tau at impact k alone is found at k.
#include "chatter/analysis/divergence.hpp"

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"

namespace chatter {
namespace {

const std::vector<double> thresholds{1e-6, 1e-2};

// A made-up orbit whose phases are far from its impact numbers and velocities, so comparing
// the wrong column (n, or w) cannot look like comparing tau.
std::vector<impact_state<double>> made_up(std::size_t size) {
  std::vector<impact_state<double>> states;
  for (std::size_t n = 0; n < size; ++n)
    states.push_back({0.37 * static_cast<double>(n) + 0.1, 3.0 + static_cast<double>(n)});
  return states;
}

TEST(FirstDivergence, IdenticalOrbitsNeverPart) {
  const std::vector<impact_state<double>> a = made_up(50);
  for (const std::optional<std::int64_t>& first : first_divergence(a, a, thresholds)) EXPECT_FALSE(first);
}

TEST(FirstDivergence, AChangeOfTauAtImpactKIsFoundAtK) {
  for (std::size_t k : {1U, 7U, 49U}) {
    const std::vector<impact_state<double>> a = made_up(50);
    std::vector<impact_state<double>> b = a;
    b[k].tau += 1e-3;  // above the first threshold, below the second
    const std::vector<std::optional<std::int64_t>> first = first_divergence(a, b, thresholds);
    ASSERT_TRUE(first[0]) << k;
    EXPECT_EQ(*first[0], static_cast<std::int64_t>(k));
    EXPECT_FALSE(first[1]) << k;
  }
}

TEST(FirstDivergence, VelocitiesAndTheStartAreNotCompared) {
  const std::vector<impact_state<double>> a = made_up(20);
  std::vector<impact_state<double>> b = a;
  b[5].w += 1.0;
  b[0].tau += 1.0;  // the start is the same by construction; impacts are numbered from 1
  for (const std::optional<std::int64_t>& first : first_divergence(a, b, thresholds)) EXPECT_FALSE(first);
}

TEST(FirstDivergence, AnImpactOnlyOneOrbitReachedParts) {
  const std::vector<impact_state<double>> a = made_up(20);
  const std::vector<impact_state<double>> shorter(a.begin(), a.begin() + 12);
  for (const std::optional<std::int64_t>& first : first_divergence(a, shorter, thresholds)) {
    ASSERT_TRUE(first);
    EXPECT_EQ(*first, 12);
  }
}

TEST(FirstDivergence, TheDifferenceIsTakenInTheReference) {
  // 1 + 2^-60 is 1 in double: in the reference's precision the two phases differ by 2^-60.
  std::vector<impact_state<double>> a{{0, 1}, {1, 1}};
  std::vector<impact_state<mpfr50>> b{{0, 1}, {mpfr50(1) + pow(mpfr50(2), -60), 1}};
  EXPECT_EQ(first_divergence(a, b, {1e-19})[0], 1);
  EXPECT_FALSE(first_divergence(a, b, {1e-17})[0]);
}

// The chaotic orbit of the paper's setting: more bits keep it longer, and a precision against
// itself never parts.
TEST(FirstDivergence, MoreBitsFollowTheChaoticOrbitLonger) {
  auto orbit = [](auto kappa, auto r) {
    using Real = decltype(kappa);
    const zeno_map<Real> map(impact_map<Real>(parameters<Real>(kappa, r)), zeno_policy::resolve);
    return orbit_states(map, impact_state<Real>{Real(0), Real(1)}, 400);
  };
  const auto low = orbit(1.8, 0.8);
  const auto high = orbit(quad("1.8"), quad("0.8"));
  const auto reference = orbit(mpfr50("1.8"), mpfr50("0.8"));
  ASSERT_EQ(low.size(), 401U);
  ASSERT_EQ(reference.size(), 401U);
  EXPECT_FALSE(first_divergence(reference, reference, thresholds)[0]);
  const auto from_low = first_divergence(low, reference, thresholds);
  const auto from_high = first_divergence(high, reference, thresholds);
  ASSERT_TRUE(from_low[0] && from_low[1]);
  EXPECT_LT(*from_low[0], *from_low[1]);  // a tighter threshold is exceeded first
  EXPECT_GT(*from_low[0], 1);             // the first impacts agree to far more than 1e-6
  if (from_high[0]) {
    EXPECT_GT(*from_high[0], *from_low[0]);
  }
}

}  // namespace
}  // namespace chatter

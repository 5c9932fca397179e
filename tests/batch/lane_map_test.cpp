// The lanes' sine and cosine of pi x and their floor (src/batch/lane_map.hpp, lanes.hpp) on each
// instruction set against the scalar sin_cos_pi and std::floor, bit for bit, on arguments the
// orbits rarely give them: negative ones (quadrants below zero), the edges of the reduction, and
// the ones the lanes leave to the scalar map (|x| >= 2^50, not finite).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "batch/lane_map_probe.hpp"
#include "chatter/batch/lane_orbits.hpp"
#include "chatter/sin_cos_pi.hpp"

#if defined(CHATTER_HAVE_LANE_PROBES)
namespace {

using namespace chatter;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<double> arguments() {
  std::vector<double> x{0.0,
                        -0.0,
                        0.25,
                        -0.25,
                        0.5,
                        -0.5,
                        0.75,
                        -0.75,
                        1.0,
                        -1.0,
                        1.5,
                        -1.5,
                        2.0,
                        -2.0,
                        2.5,
                        -2.5,
                        0x1p50,
                        -0x1p50,
                        0x1p51,
                        -0x1p51,
                        1e300,
                        -1e300,
                        4.9e-324,
                        -4.9e-324,
                        2.2e-308,
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN()};
  // The neighbours of the quarter turns and of the largest reduced argument, both signs.
  for (double q : {0.125, 0.25, 0.375, 0.5, 1.75, 3.25, 1e6 + 0.25, 0x1p49 + 0.5, 0x1p50}) {
    for (double sign : {1.0, -1.0}) {
      double v = sign * q;
      for (int k = 0; k < 3; ++k) v = std::nextafter(v, 0.0);
      for (int k = 0; k < 6; ++k, v = std::nextafter(v, sign * 1e308)) x.push_back(v);
    }
  }
  std::mt19937_64 rng(20261221);
  for (double range : {2.0, 1e3, 1e6, 1e12, 0x1p50}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int k = 0; k < 20000; ++k) x.push_back(u(rng));
  }
  while (x.size() % detail::lane_count != 0) x.push_back(0.1);
  return x;
}

using probe = void (*)(detail::lane_probe&);

// The arguments whose lanes differ from the scalar results.
std::vector<double> differing(probe run) {
  const std::vector<double> x = arguments();
  std::vector<double> wrong;
  for (std::size_t at = 0; at < x.size(); at += detail::lane_count) {
    detail::lane_probe p{};
    for (int i = 0; i < detail::lane_count; ++i) p.x.v[i] = x[at + static_cast<std::size_t>(i)];
    run(p);
    for (int i = 0; i < detail::lane_count; ++i) {
      const double v = p.x.v[i];
      const bool outside = !(std::abs(v) < 0x1p50);
      bool same = p.outside.v[i] == outside;
      const double f = std::floor(v);
      same = same && (std::isnan(v) ? std::isnan(p.floor.v[i]) : same_bits(p.floor.v[i], f));
      if (!outside) {
        double s = 0;
        double c = 0;
        sin_cos_pi(v, s, c);
        same = same && same_bits(p.sin_pi.v[i], s) && same_bits(p.cos_pi.v[i], c);
      }
      if (!same) wrong.push_back(v);
    }
  }
  return wrong;
}

struct level {
  lane_isa isa;
  probe run;
};

class LaneMap : public ::testing::TestWithParam<level> {
 protected:
  void SetUp() override {
    if (!runs_lanes(GetParam().isa)) {
      GTEST_SKIP() << "this processor does not run the lanes of " << to_string(GetParam().isa);
    }
  }
};

INSTANTIATE_TEST_SUITE_P(Levels, LaneMap,
                         ::testing::Values(level{lane_isa::x86_64_v3, detail::probe_lanes_x86_64_v3},
                                           level{lane_isa::x86_64_v4, detail::probe_lanes_x86_64_v4}),
                         [](const ::testing::TestParamInfo<level>& l) {
                           return l.param.isa == lane_isa::x86_64_v3 ? std::string("x86_64_v3")
                                                                     : std::string("x86_64_v4");
                         });

TEST_P(LaneMap, SinCosPiAndFloorAreTheScalarOnes) {
  const std::vector<double> wrong = differing(GetParam().run);
  EXPECT_EQ(wrong.size(), 0U) << "the first: " << (wrong.empty() ? 0.0 : wrong.front());
}

}  // namespace
#endif

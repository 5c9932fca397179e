#include "chatter/scalar_isa.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/accumulation.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"

namespace chatter {
namespace {

// The instruction set a test chose, given back at its end.
class isa_scope {
 public:
  explicit isa_scope(scalar_isa isa) : before_(scalar_map_isa()) { use_scalar_map_isa(isa); }
  ~isa_scope() { use_scalar_map_isa(before_); }
  isa_scope(const isa_scope&) = delete;
  isa_scope& operator=(const isa_scope&) = delete;

 private:
  scalar_isa before_;
};

// A step's whole result, or the message of the error it threw.
struct outcome {
  std::uint64_t tau = 0;
  std::uint64_t w = 0;
  std::uint64_t flight_time = 0;
  event what = event::flight;
  int evaluations = 0;
  std::int64_t tail_impacts = 0;
  std::string error;

  bool operator==(const outcome&) const = default;
};

void PrintTo(const outcome& o, std::ostream* out) {
  *out << "tau bits " << std::hex << o.tau << " w bits " << o.w << " flight time bits " << o.flight_time << std::dec
       << " " << to_string(o.what) << " evaluations " << o.evaluations << " tail " << o.tail_impacts << " error '"
       << o.error << "'";
}

outcome of(const step_result<double>& r) {
  return {std::bit_cast<std::uint64_t>(r.state.tau),
          std::bit_cast<std::uint64_t>(r.state.w),
          std::bit_cast<std::uint64_t>(r.flight_time),
          r.what,
          r.evaluations,
          r.tail_impacts,
          {}};
}

template <class Step>
outcome run(Step&& step) {
  try {
    return of(step());
  } catch (const error& e) {
    outcome o;
    o.error = e.what();
    return o;
  }
}

// The states both builds are held to: random ones over several periods and velocities, and those
// where the map takes its rare ways (rest and sticks, subnormal and zero velocities, the phase
// boundaries and their neighbours, far flights, escapes, states that are not states).
std::vector<impact_state<double>> probe_states(const phase_geometry<double>& g) {
  std::vector<impact_state<double>> xs;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 4000; ++i) xs.push_back({20 * u(rng) - 10, 4 * u(rng) * u(rng)});
  for (int i = 0; i < 500; ++i) xs.push_back({u(rng), std::ldexp(u(rng), -static_cast<int>(60 * u(rng)))});
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (const double tau : {0.0, 0.25, 0.5, 0.75, g.tau_d, g.tau_a, std::nextafter(g.tau_d, 0.0),
                           std::nextafter(g.tau_d, 1.0), std::nextafter(g.tau_a, 0.0), std::nextafter(g.tau_a, 1.0)}) {
    for (const double w : {0.0, tiny, 1e-315, 1e-200, 1e-8, 0.3, 1.0, 40.0, 3e6}) xs.push_back({tau + 3, w});
  }
  xs.push_back({1e20, 1.0});
  xs.push_back({0.2, 1e30});
  xs.push_back({std::nan(""), 1.0});
  xs.push_back({0.2, -1.0});
  xs.push_back({0.2, std::numeric_limits<double>::infinity()});
  return xs;
}

TEST(ScalarIsa, TheBaselineAlwaysRuns) {
  EXPECT_TRUE(runs_scalar_isa(scalar_isa::baseline));
  EXPECT_TRUE(runs_scalar_isa(scalar_map_isa()));
  EXPECT_EQ(to_string(scalar_isa::baseline), "baseline");
  EXPECT_EQ(to_string(scalar_isa::x86_64_v3), "x86-64-v3");
}

TEST(ScalarIsa, TheWidestIsChosenAndAnotherCanBe) {
  const scalar_isa widest = runs_scalar_isa(scalar_isa::x86_64_v3) ? scalar_isa::x86_64_v3 : scalar_isa::baseline;
  EXPECT_EQ(scalar_map_isa(), widest);
  {
    const isa_scope baseline(scalar_isa::baseline);
    EXPECT_EQ(scalar_map_isa(), scalar_isa::baseline);
  }
  EXPECT_EQ(scalar_map_isa(), widest);
  if (!runs_scalar_isa(scalar_isa::x86_64_v3)) {
    EXPECT_THROW(use_scalar_map_isa(scalar_isa::x86_64_v3), error);
    EXPECT_EQ(scalar_map_isa(), scalar_isa::baseline);
  }
}

// The two builds of impact_map<double> are one map: every step, forward and backward, gives the
// same bits, the same event and the same count of evaluations (or the same error).
TEST(ScalarIsa, BothBuildsTakeTheSameSteps) {
  if (!runs_scalar_isa(scalar_isa::x86_64_v3)) GTEST_SKIP() << "this processor runs only the baseline";
  for (const double kappa : {0.0, 0.7, 1.0, 1.1, 1.8, 2.5, 7.0}) {
    for (const double r : {0.3, 0.8, 0.95}) {
      const impact_map<double> map(parameters<double>(kappa, r));
      int compared = 0;
      for (const impact_state<double>& x : probe_states(map.phases())) {
        for (const direction d : {direction::forward, direction::backward}) {
          auto step = [&] { return map.step(x, d); };
          outcome baseline;
          {
            const isa_scope scope(scalar_isa::baseline);
            baseline = run(step);
          }
          const isa_scope scope(scalar_isa::x86_64_v3);
          ASSERT_EQ(run(step), baseline) << "kappa " << kappa << " r " << r << " tau " << x.tau << " w " << x.w
                                         << " direction " << static_cast<int>(d);
          ++compared;
        }
      }
      EXPECT_GT(compared, 9000);
    }
  }
}

// Long orbits through chattering, accumulation points and sticks, where a single different bit
// would part the two orbits for good.
TEST(ScalarIsa, BothBuildsFollowTheSameOrbits) {
  if (!runs_scalar_isa(scalar_isa::x86_64_v3)) GTEST_SKIP() << "this processor runs only the baseline";
  for (const double kappa : {1.1, 1.8, 2.5, 4.0}) {
    const zeno_map<double> map{impact_map<double>{parameters<double>(kappa, 0.8)}, zeno_policy::resolve};
    auto orbit = [&](scalar_isa isa) {
      const isa_scope scope(isa);
      std::vector<outcome> steps;
      impact_state<double> x{0, 1};
      for (int n = 0; n < 20000; ++n) {
        const step_result<double> s = map(x);
        steps.push_back(of(s));
        x = s.state;
      }
      for (int n = 0; n < 2000; ++n) {  // and back, by P^-1
        const step_result<double> s = map.map().backward(x);
        steps.push_back(of(s));
        if (s.what == event::rest || s.what == event::escape) break;
        x = s.state;
      }
      return steps;
    };
    const std::vector<outcome> baseline = orbit(scalar_isa::baseline);
    const std::vector<outcome> wide = orbit(scalar_isa::x86_64_v3);
    ASSERT_EQ(wide.size(), baseline.size()) << kappa;
    for (std::size_t i = 0; i < wide.size(); ++i) ASSERT_EQ(wide[i], baseline[i]) << "kappa " << kappa << " step " << i;
  }
}

}  // namespace
}  // namespace chatter

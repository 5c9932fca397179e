#pragma once
// Brute-force bifurcation diagrams (paper, section 4): for each kappa of a grid and
// each of M initial conditions, iterate P (under an accumulation policy) through a
// transient, then record the next impacts: flight time, phase mod 1, velocity.
//
// Initial conditions are drawn from the seed alone: tau0 in [0, 1), w0 in [0, w0_max),
// the same M for every kappa. The period-1 orbit with flight time n has
// w* = 2 r n / (1 + r) (about 0.9 n at r = 0.8), so w0_max = 5 reaches the five
// integer-flight stripes of the paper's figures, where w0 = 1 would find only n = 1.
#include <algorithm>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

#include "chatter/accumulation.hpp"
#include "chatter/batch/lane_orbits.hpp"
#include "chatter/iterate.hpp"
#include "chatter/model/parameters.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/sweep/grid.hpp"
#include "chatter/sweep/parallel.hpp"
#include "chatter/sweep/shared_sweep.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

template <real_number Real>
struct brute_force_settings {
  linear_grid<Real> kappa;
  Real r;
  std::int64_t transient = 1000;
  std::int64_t record = 10;
  std::int64_t initial_conditions = 10;
  zeno_policy zeno = zeno_policy::resolve;
  std::uint64_t seed = 1;
  double w0_max = 5.0;
  // double: iterate on SIMD lanes where the processor has them (batch/lane_orbits.hpp), with the
  // same diagram to the last bit; false keeps to the scalar iteration (benchmarks compare them).
  bool lanes = true;
};

template <real_number Real>
struct diagram_point {
  Real flight_time;
  Real phase;  // tau mod 1 of the impact
  Real w;
  event what;
};

template <real_number Real>
struct brute_force_diagram {
  brute_force_settings<Real> settings;
  // Trajectory t = kappa index * M + ic owns points [t * record, (t + 1) * record).
  std::vector<diagram_point<Real>> points;

  const diagram_point<Real>& at(std::int64_t k, std::int64_t ic, std::int64_t n) const {
    return points[static_cast<std::size_t>((k * settings.initial_conditions + ic) * settings.record + n)];
  }
};

template <real_number Real>
impact_state<Real> brute_force_initial_condition(const brute_force_settings<Real>& s, std::int64_t ic) {
  const auto i = static_cast<std::uint64_t>(ic);
  return {Real(uniform01(s.seed, i, 0, 0)), Real(s.w0_max * uniform01(s.seed, i, 1, 0))};
}

// One trajectory into its slots. An orbit that ends early (stuck at an accumulation
// point under stall, or resting for good) stays where it ended: its remaining points
// repeat that state with flight time zero, as the pure map's iterates would. The transient is
// hidden, so an orbit that settles exactly on a cycle passes over the rest of it uncomputed
// (iterate_periodic_after): the same points, in the time of the steps until it settled.
template <real_number Real>
void brute_force_trajectory(const brute_force_settings<Real>& s, std::int64_t k, std::int64_t ic,
                            diagram_point<Real>* out) {
  const zeno_map<Real> z{impact_map<Real>{parameters<Real>(s.kappa[k], s.r)}, s.zeno};
  std::int64_t written = 0;
  const orbit_end<Real> end =
      iterate_periodic_after<Real>(z, brute_force_initial_condition(s, ic), s.transient, s.transient + s.record,
                                   [&](std::int64_t, const step_result<Real>& r) {
                                     out[written++] = {r.flight_time, reduce_phase(r.state.tau), r.state.w, r.what};
                                   });
  const Real phase = reduce_phase(end.state.tau);
  for (; written < s.record; ++written) out[written] = {Real(0), phase, end.state.w, end.last};
}

// The trajectories of kappas [k_begin, k_end) into their slots, on lanes: the same points as
// brute_force_trajectory's.
inline void brute_force_lanes(const brute_force_settings<double>& s, std::int64_t k_begin, std::int64_t k_end,
                              diagram_point<double>* points) {
  const std::int64_t ics = s.initial_conditions;
  std::vector<zeno_map<double>> maps;
  maps.reserve(static_cast<std::size_t>(k_end - k_begin));
  for (std::int64_t k = k_begin; k < k_end; ++k) {
    maps.emplace_back(impact_map<double>{parameters<double>(s.kappa[k], s.r)}, s.zeno);
  }
  const std::int64_t count = (k_end - k_begin) * ics;
  std::vector<lane_orbit> orbits;
  orbits.reserve(static_cast<std::size_t>(count));
  for (std::int64_t t = 0; t < count; ++t) {
    orbits.push_back(
        {&maps[static_cast<std::size_t>(t / ics)], brute_force_initial_condition(s, t % ics), s.transient + s.record});
  }
  std::vector<step_result<double>> kept(static_cast<std::size_t>(count * s.record));
  std::vector<std::int64_t> kept_count(static_cast<std::size_t>(count));
  std::vector<orbit_end<double>> ends(static_cast<std::size_t>(count));
  lane_orbits(count, orbits.data(), {s.transient, s.record, kept.data(), kept_count.data(), ends.data()});
  for (std::int64_t t = 0; t < count; ++t) {
    diagram_point<double>* out = points + (k_begin * ics + t) * s.record;
    const std::int64_t written = kept_count[static_cast<std::size_t>(t)];
    for (std::int64_t j = 0; j < written; ++j) {
      const step_result<double>& r = kept[static_cast<std::size_t>(t * s.record + j)];
      out[j] = {r.flight_time, reduce_phase(r.state.tau), r.state.w, r.what};
    }
    const orbit_end<double>& end = ends[static_cast<std::size_t>(t)];
    const double phase = reduce_phase(end.state.tau);
    for (std::int64_t j = written; j < s.record; ++j) out[j] = {0.0, phase, end.state.w, end.last};
  }
}

template <real_number Real>
constexpr auto wire_members(const diagram_point<Real>*) {
  using T = diagram_point<Real>;
  return std::tuple{&T::flight_time, &T::phase, &T::w, &T::what};
}

// Runs on the workers' threads and processes, one kappa an item, or on lanes a block of kappas
// with enough trajectories to keep them busy (the same diagram for any count of either);
// progress(done, total) after each item.
template <real_number Real, class Progress>
brute_force_diagram<Real> brute_force(const brute_force_settings<Real>& s, const sweep_workers& workers,
                                      Progress&& progress) {
  if (s.transient < 0 || s.record < 1 || s.initial_conditions < 1) {
    throw error("brute force: transient >= 0, record >= 1 and initial conditions >= 1");
  }
  brute_force_diagram<Real> d{s, {}};
  d.points.resize(static_cast<std::size_t>(s.kappa.n * s.initial_conditions * s.record));
  const auto row = static_cast<std::size_t>(s.initial_conditions * s.record);  // the points of one kappa
  bool on_lanes = false;
  if constexpr (std::is_same_v<Real, double>) on_lanes = s.lanes && lane_orbits_available();
  constexpr std::int64_t lane_trajectories = 64;
  const std::int64_t per_item = on_lanes ? std::max<std::int64_t>(1, lane_trajectories / s.initial_conditions) : 1;
  const std::int64_t items = (s.kappa.n + per_item - 1) / per_item;
  auto kappas = [&](std::int64_t item) {
    return std::pair{item * per_item, std::min(s.kappa.n, (item + 1) * per_item)};
  };
  shared_for(
      items, workers,
      [&](std::int64_t item) {
        const auto [k_begin, k_end] = kappas(item);
        if constexpr (std::is_same_v<Real, double>) {
          if (on_lanes) return brute_force_lanes(s, k_begin, k_end, d.points.data());
        }
        for (std::int64_t k = k_begin; k < k_end; ++k) {
          for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
            brute_force_trajectory(s, k, ic,
                                   &d.points[static_cast<std::size_t>((k * s.initial_conditions + ic) * s.record)]);
          }
        }
      },
      progress,
      [&](wire_writer& w, std::int64_t item) {
        const auto [k_begin, k_end] = kappas(item);
        for (std::size_t j = static_cast<std::size_t>(k_begin) * row; j < static_cast<std::size_t>(k_end) * row; ++j) {
          put(w, d.points[j]);
        }
      },
      [&](wire_reader& r, std::int64_t item) {
        const auto [k_begin, k_end] = kappas(item);
        for (std::size_t j = static_cast<std::size_t>(k_begin) * row; j < static_cast<std::size_t>(k_end) * row; ++j) {
          get(r, d.points[j]);
        }
      });
  return d;
}

}  // namespace chatter

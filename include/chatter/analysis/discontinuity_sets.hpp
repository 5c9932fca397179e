#pragma once
// The discontinuity sets of the paper's section 2: B^k = P^-k of the zero-velocity line,
// where P^k is discontinuous (states whose k-th next impact grazes), and F^k = P^k of it,
// where P^-k is discontinuous (states k impacts after a grazing one). Only the part of
// the line in the lift-off phase, tau in (tau_D, tau_A), has images: from w = 0 in S the
// ball sticks (forward) or has no unique past (backward). So both families are images
// of that segment, tracked with the curve tracker and split at their own discontinuities.
// B^k emanates from D = (tau_D, 0) (P^-1(D) = D), F^k from A = (tau_A, 0) (the flights
// from w = 0 just before tau_A are arbitrarily short); P^k(D) is the other end of F^k.
#include <cstdint>
#include <optional>
#include <vector>

#include "chatter/analysis/curve_tracker.hpp"
#include "chatter/analysis/invariant_manifold.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/iterate.hpp"
#include "chatter/sweep/parallel.hpp"

namespace chatter {

// P^k (forward) or P^-k (backward) of (tau, 0), tau in the lift-off phase of period 0.
template <real_number Real>
class zero_line_image {
 public:
  zero_line_image(const impact_map<Real>& map, direction d, int k) : map_(map), direction_(d), k_(k) {
    if (!map.phases().lifts_off) throw error("discontinuity sets: need kappa > 1 (a lift-off phase)");
    if (k < 1) throw error("discontinuity sets: k must be >= 1");
  }

  std::optional<impact_state<Real>> operator()(const Real& tau) const {
    // Phases the map snaps to D or A are not in the lift-off phase: from A the stick rule
    // would send the ball to P(tau_D, 0), far from the limit (tau_A, 0) of F^k.
    if (classify(map_.phases(), tau, tolerance<Real>::phase_snap(tau)) != phase_set::lift_off) return std::nullopt;
    const impact_state<Real> start{tau, Real(0)};
    const orbit_end<Real> end = direction_ == direction::forward
                                    ? iterate_periodic(forward_map<Real>{map_}, start, k_, ignore)
                                    : iterate_periodic(backward_map<Real>{map_}, start, k_, ignore);
    if (end.steps != k_) return std::nullopt;
    return end.state;
  }

 private:
  static void ignore(std::int64_t, const step_result<Real>&) {}
  impact_map<Real> map_;
  direction direction_;
  int k_;
};

// B^k (backward) or F^k (forward).
template <real_number Real>
tracked_curve<Real> discontinuity_set(const impact_map<Real>& map, direction d, int k, const curve_view& view = {},
                                      const tracking_settings& settings = {}) {
  const zero_line_image<Real> image(map, d, k);
  return track_curve<Real>(image, map.phases().tau_d, map.phases().tau_a, view, settings);
}

// What a figure of the discontinuity sets tracks: B^1..B^backward, F^1..F^forward and, with
// manifold_levels > 0, the invariant manifold from (tau_D, 0) that the sets cross.
struct discontinuity_request {
  int backward = 0;
  int forward = 0;
  int manifold_levels = 0;
  curve_view view;
  tracking_settings tracking;
};

template <real_number Real>
struct discontinuity_family {
  std::vector<tracked_curve<Real>> backward;  // B^k at index k - 1
  std::vector<tracked_curve<Real>> forward;   // F^k at index k - 1
  std::optional<tracked_curve<Real>> manifold;
};

// Every curve of the request as a job of its own on `threads` threads (the same curves for any
// thread count); progress(done, total) after each.
template <real_number Real, class Progress>
discontinuity_family<Real> discontinuity_sets(const impact_map<Real>& map, const discontinuity_request& request,
                                              unsigned threads, Progress&& progress) {
  if (request.backward < 0 || request.forward < 0 || request.manifold_levels < 0) {
    throw error("discontinuity sets: the counts of B^k, F^k and manifold levels must be >= 0");
  }
  discontinuity_family<Real> out;
  out.backward.resize(static_cast<std::size_t>(request.backward));
  out.forward.resize(static_cast<std::size_t>(request.forward));
  if (request.manifold_levels > 0) out.manifold.emplace();
  const std::int64_t backward = request.backward;
  const std::int64_t curves = backward + request.forward;
  const std::int64_t jobs = curves + (out.manifold ? 1 : 0);
  parallel_for(
      jobs, threads,
      [&](std::int64_t j) {
        if (j < backward) {
          out.backward[static_cast<std::size_t>(j)] =
              discontinuity_set(map, direction::backward, static_cast<int>(j + 1), request.view, request.tracking);
        } else if (j < curves) {
          out.forward[static_cast<std::size_t>(j - backward)] = discontinuity_set(
              map, direction::forward, static_cast<int>(j - backward + 1), request.view, request.tracking);
        } else {
          manifold_settings<Real> s;
          s.levels = request.manifold_levels;
          s.view = request.view;
          s.tracking = request.tracking;
          *out.manifold = invariant_manifold(map, s);
        }
      },
      [&](std::int64_t done) { progress(done, jobs); });
  return out;
}

}  // namespace chatter

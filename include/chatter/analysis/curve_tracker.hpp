#pragma once
// Adaptive tracking of a curve s -> image(s), s in [s0, s1], given pointwise: the image
// of a seed curve under some power of P or P^-1 (invariant manifolds, the sets B^k and
// F^k). In the spirit of Krauskopf and Osinga's growth of one-dimensional manifolds of
// maps (J. Comput. Phys. 146, 1998): points are inserted between consecutive images
// until they are closer than a step, turn by less than an angle and the image of the
// middle parameter lies on the segment, all measured in the units of the figure the
// curve is for. Unlike a smooth manifold, these images are
// discontinuous where an intermediate flight grazes (the sets F^1, B^1 ...): where
// the refinement reaches the resolution of s and the gap is still open, the curve is
// split into branches instead of drawing a false connection.
//
// The parameter is refined in the seed, so each point is computed from the seed
// directly (no interpolation error accumulates from level to level); the price is
// that s must resolve the stretching of the composed map, which double does for the
// tens of iterates the paper's figures need.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/model/state.hpp"
#include "chatter/real.hpp"

namespace chatter {

// The figure a curve is tracked for: distances are measured in units of its spans
// (tau in periods, w in units of w_span), and points above w_max lie outside it: a
// segment with both ends outside is neither refined nor drawn.
struct curve_view {
  double tau_span = 1;
  double w_span = 1;
  double w_max = std::numeric_limits<double>::infinity();
};

struct tracking_settings {
  double max_step = 2e-3;               // longest segment, in view units
  double max_angle = 0.3;               // largest turn between consecutive segments, radians
  double min_step = 2e-5;               // segments shorter than this are not refined for their angle
  int initial_points = 64;              // uniform samples of [s0, s1] before refinement
  std::int64_t max_points = 4'000'000;  // a budget: beyond it refinement stops (truncated)
  // The other budget: an image that is noise at the scale of max_step (too little precision
  // for the seed, say) is refined without emitting points; beyond this many calls it stops too.
  std::int64_t max_evaluations = 4'000'000;
  bool first_branch_only = false;  // stop at the first break (the border of a region, say)
  // Optional: called with the fraction of [s0, s1] tracked so far, as points are emitted.
  std::function<void(double)> progress;
};

template <real_number Real>
struct curve_point {
  Real s;                // seed parameter
  impact_state<Real> x;  // its image
};

template <real_number Real>
struct tracked_curve {
  // Continuous pieces in the order of s. Consecutive branches are separated by a
  // discontinuity of the image, a gap in its domain, or a stretch outside the view.
  std::vector<std::vector<curve_point<Real>>> branches;
  std::int64_t evaluations = 0;  // calls of image
  std::int64_t jumps = 0;        // splits at discontinuities of the image
  bool truncated = false;        // max_points or max_evaluations was reached: parts are coarser than asked

  std::int64_t points() const {
    std::int64_t n = 0;
    for (const auto& b : branches) n += static_cast<std::int64_t>(b.size());
    return n;
  }
};

namespace detail {

template <real_number Real, class Image>
class curve_tracker {
 public:
  curve_tracker(Image& image, const curve_view& view, const tracking_settings& s)
      : image_(image), view_(view), settings_(s), max_depth_(precision_bits<Real>() + 8) {}

  tracked_curve<Real> run(const Real& s0, const Real& s1) {
    if (!(s0 < s1)) throw error("curve tracker: the parameter interval must have s0 < s1");
    if (settings_.initial_points < 2) throw error("curve tracker: at least 2 initial points");
    if (!(settings_.max_step > 0 && settings_.min_step > 0 && settings_.max_angle > 0)) {
      throw error("curve tracker: steps and angle must be positive");
    }
    s0_ = s0;
    s1_ = s1;
    sample a = evaluate(s0);
    start_with(a);
    for (int i = 1; i < settings_.initial_points; ++i) {
      const Real s =
          i + 1 == settings_.initial_points ? s1 : Real(s0 + (s1 - s0) * Real(i) / Real(settings_.initial_points - 1));
      sample b = evaluate(s);
      refine(a, b, 0);
      if (done_) break;
      a = b;
    }
    if (!done_) close_branch();
    return std::move(curve_);
  }

 private:
  struct sample {
    Real s;
    std::optional<impact_state<Real>> x;
  };

  sample evaluate(const Real& s) {
    if (++curve_.evaluations >= settings_.max_evaluations) curve_.truncated = true;
    return {s, image_(s)};
  }

  bool outside(const impact_state<Real>& x) const { return static_cast<double>(x.w) > view_.w_max; }

  double dx(const impact_state<Real>& a, const impact_state<Real>& b) const {
    return static_cast<double>(b.tau - a.tau) / view_.tau_span;
  }
  double dy(const impact_state<Real>& a, const impact_state<Real>& b) const {
    return static_cast<double>(b.w - a.w) / view_.w_span;
  }
  double distance(const impact_state<Real>& a, const impact_state<Real>& b) const {
    return std::hypot(dx(a, b), dy(a, b));
  }
  double turn(const impact_state<Real>& a, const impact_state<Real>& m, const impact_state<Real>& b) const {
    const double ux = dx(a, m), uy = dy(a, m), vx = dx(m, b), vy = dy(m, b);
    return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  }

  // Distance from m to the segment a-b.
  double off_chord(const impact_state<Real>& a, const impact_state<Real>& m, const impact_state<Real>& b) const {
    const double bx = dx(a, b), by = dy(a, b), px = dx(a, m), py = dy(a, m);
    const double length_sq = bx * bx + by * by;
    const double t = length_sq > 0 ? std::clamp((px * bx + py * by) / length_sq, 0.0, 1.0) : 0.0;
    return std::hypot(px - t * bx, py - t * by);
  }

  void start_with(const sample& a) {
    if (a.x) current_.push_back({a.s, *a.x});
  }
  void close_branch() {
    if (current_.size() >= 2) {
      curve_.branches.push_back(std::move(current_));
      done_ = settings_.first_branch_only;
    }
    current_.clear();
  }
  void split_before(const sample& b) {
    close_branch();
    start_with(b);
  }
  void append(const sample& b) {
    if (!b.x) return close_branch();
    if (current_.empty() || !(current_.back().s < b.s)) return start_with(b);
    current_.push_back({b.s, *b.x});
    if (++emitted_ >= settings_.max_points) curve_.truncated = true;
    if (settings_.progress) settings_.progress(static_cast<double>((b.s - s0_) / (s1_ - s0_)));
  }

  // Emits the points of (a, b], refined; a has been emitted (or is missing).
  void refine(const sample& a, const sample& b, int depth) {
    if (done_ || (!a.x && !b.x)) return;
    const Real mid = (a.s + b.s) / 2;
    const bool at_resolution = depth >= max_depth_ || !(a.s < mid && mid < b.s);
    if (!a.x || !b.x) {  // the edge of the image's domain lies in between
      if (at_resolution || curve_.truncated) return b.x ? split_before(b) : close_branch();
      const sample m = evaluate(mid);
      refine(a, m, depth + 1);
      refine(m, b, depth + 1);
      return;
    }
    if (outside(*a.x) && outside(*b.x)) return split_before(b);
    const double gap = distance(*a.x, *b.x);
    if (curve_.truncated) return gap <= settings_.max_step ? append(b) : split_before(b);
    if (at_resolution) {
      if (gap <= settings_.max_step) return append(b);
      ++curve_.jumps;  // s cannot be refined further and the image still jumps
      return split_before(b);
    }
    // A segment is kept only once the image of its middle parameter has been seen to
    // lie next to it, so every drawn segment is checked (an image that jumps or makes
    // an excursion between its ends is refined, down to the resolution of s).
    const sample m = evaluate(mid);
    if (m.x && gap <= settings_.max_step && off_chord(*a.x, *m.x, *b.x) <= settings_.max_step / 4 &&
        (gap <= settings_.min_step || turn(*a.x, *m.x, *b.x) <= settings_.max_angle)) {
      append(b);
      return;
    }
    refine(a, m, depth + 1);
    refine(m, b, depth + 1);
  }

  Image& image_;
  curve_view view_;
  tracking_settings settings_;
  int max_depth_;
  tracked_curve<Real> curve_;
  std::vector<curve_point<Real>> current_;
  std::int64_t emitted_ = 0;
  bool done_ = false;
  Real s0_{}, s1_{};
};

}  // namespace detail

// Tracks s -> image(s) on [s0, s1]; image returns std::optional<impact_state<Real>>,
// empty where it is undefined (the map rests or escapes on the way).
template <real_number Real, class Image>
tracked_curve<Real> track_curve(Image&& image, const Real& s0, const Real& s1, const curve_view& view = {},
                                const tracking_settings& settings = {}) {
  detail::curve_tracker<Real, std::remove_reference_t<Image>> tracker(image, view, settings);
  return tracker.run(s0, s1);
}

}  // namespace chatter

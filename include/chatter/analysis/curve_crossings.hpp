#pragma once
// Where two tracked curves cross in the (tau mod 1, w) plane: the points H of the paper's
// section 6, where F^k meets B^j. The curves are taken as the polylines through their
// tracked points, so a crossing is as accurate as the tracking (a segment of length h
// deviates from the curve by about h^2 times its curvature). Segments are bucketed on a
// grid, so the cost grows with the points, not with their product.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "chatter/analysis/curve_tracker.hpp"

namespace chatter {

struct curve_crossing {
  double phase;  // tau mod 1 of the crossing
  double w;
  std::size_t branch_a;  // branches of the two curves the crossing lies on
  std::size_t branch_b;
  double s_a;  // seed parameters there (interpolated along the segment)
  double s_b;
};

namespace detail {

struct plane_segment {
  double x0, y0, x1, y1;  // phase (unwrapped by at most one period) and w
  double s0, s1;
  std::size_t branch;
};

// The segments of a curve in the reduced-phase plane; a segment that crosses a period
// boundary is kept twice, shifted by one period, so crossings next to the boundary count.
template <real_number Real>
std::vector<plane_segment> plane_segments(const tracked_curve<Real>& c) {
  std::vector<plane_segment> out;
  for (std::size_t b = 0; b < c.branches.size(); ++b) {
    const auto& branch = c.branches[b];
    for (std::size_t i = 1; i < branch.size(); ++i) {
      const double t0 = static_cast<double>(branch[i - 1].x.tau);
      const double x0 = t0 - std::floor(t0);
      const double x1 = x0 + (static_cast<double>(branch[i].x.tau) - t0);
      plane_segment seg{x0,
                        static_cast<double>(branch[i - 1].x.w),
                        x1,
                        static_cast<double>(branch[i].x.w),
                        static_cast<double>(branch[i - 1].s),
                        static_cast<double>(branch[i].s),
                        b};
      out.push_back(seg);
      if (x1 < 0 || x1 >= 1) {
        const double shift = x1 < 0 ? 1 : -1;
        seg.x0 += shift;
        seg.x1 += shift;
        out.push_back(seg);
      }
    }
  }
  return out;
}

}  // namespace detail

// Crossings of a and b. `cell` is the bucket size in phase and in units of w_span.
template <real_number Real>
std::vector<curve_crossing> curve_crossings(const tracked_curve<Real>& a, const tracked_curve<Real>& b,
                                            double w_span = 1, double cell = 1.0 / 256) {
  using detail::plane_segment;
  const std::vector<plane_segment> sa = detail::plane_segments(a);
  const std::vector<plane_segment> sb = detail::plane_segments(b);
  auto key = [](std::int64_t i, std::int64_t j) { return (i << 32) ^ (j & 0xffffffff); };
  auto cells = [&](const plane_segment& s, auto&& visit) {
    const auto i0 = static_cast<std::int64_t>(std::floor(std::min(s.x0, s.x1) / cell));
    const auto i1 = static_cast<std::int64_t>(std::floor(std::max(s.x0, s.x1) / cell));
    const auto j0 = static_cast<std::int64_t>(std::floor(std::min(s.y0, s.y1) / w_span / cell));
    const auto j1 = static_cast<std::int64_t>(std::floor(std::max(s.y0, s.y1) / w_span / cell));
    for (std::int64_t i = i0; i <= i1; ++i)
      for (std::int64_t j = j0; j <= j1; ++j) visit(key(i, j));
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  for (std::size_t n = 0; n < sa.size(); ++n) cells(sa[n], [&](std::int64_t k) { grid[k].push_back(n); });
  std::vector<curve_crossing> out;
  std::vector<std::size_t> seen;
  for (const plane_segment& q : sb) {
    seen.clear();
    cells(q, [&](std::int64_t k) {
      const auto it = grid.find(k);
      if (it != grid.end()) seen.insert(seen.end(), it->second.begin(), it->second.end());
    });
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    for (std::size_t n : seen) {
      const plane_segment& p = sa[n];
      // p0 + t (p1 - p0) = q0 + u (q1 - q0), t in [0, 1), u in [0, 1): half-open, so a
      // crossing at a shared point of two segments counts once.
      const double px = p.x1 - p.x0, py = p.y1 - p.y0, qx = q.x1 - q.x0, qy = q.y1 - q.y0;
      const double den = px * qy - py * qx;
      if (den == 0) continue;
      const double rx = q.x0 - p.x0, ry = q.y0 - p.y0;
      const double t = (rx * qy - ry * qx) / den;
      const double u = (rx * py - ry * px) / den;
      if (!(t >= 0 && t < 1 && u >= 0 && u < 1)) continue;
      const double x = p.x0 + t * px;
      if (x < 0 || x >= 1) continue;  // the shifted copy reports it
      out.push_back({x, p.y0 + t * py, p.branch, q.branch, p.s0 + t * (p.s1 - p.s0), q.s0 + u * (q.s1 - q.s0)});
    }
  }
  std::sort(out.begin(), out.end(), [](const curve_crossing& l, const curve_crossing& r) {
    return l.phase < r.phase || (l.phase == r.phase && l.w < r.w);
  });
  return out;
}

}  // namespace chatter

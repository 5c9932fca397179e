#include "chatter/analysis/return_map.hpp"

#include <algorithm>

#include "chatter/real_types.hpp"

namespace chatter {

threshold_place place_of(const decimal_parameter& kappa, const proven_threshold& kappa_hat) {
  // The bracket's ends are exact points; the grid point is enclosed finer than they are spaced.
  const precision_scope<ball> scope(static_cast<unsigned>(kappa_hat.digits + 10));
  const ball k = kappa.enclose();
  if (decide_less(kappa_hat.above, k) == decision::yes) return threshold_place::above;
  if (decide_less(k, kappa_hat.below) == decision::yes) return threshold_place::below;
  return threshold_place::inside;
}

std::string_view to_string(map_cell c) {
  switch (c) {
    case map_cell::returned:
      return "returned";
    case map_cell::no_return:
      return "no-return";
    case map_cell::undecided:
      return "undecided";
    case map_cell::below:
      return "below-threshold";
    case map_cell::inside:
      return "at-threshold";
  }
  return "?";
}

map_cell cell_of(threshold_place place, const proven_return& result) {
  if (place == threshold_place::below) return map_cell::below;
  if (place == threshold_place::inside) return map_cell::inside;
  if (!result.proven) return map_cell::undecided;
  return result.status == return_status::returned ? map_cell::returned : map_cell::no_return;
}

std::vector<threshold_place> places(const return_map_settings& s, const std::vector<proven_threshold>& kappa_hat) {
  std::vector<threshold_place> out;
  out.reserve(s.r.size() * s.kappa.size());
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    for (const decimal_parameter& k : s.kappa) out.push_back(place_of(k, kappa_hat.at(i)));
  }
  return out;
}

std::vector<std::int64_t> cells_above(const std::vector<threshold_place>& place) {
  std::vector<std::int64_t> out;
  for (std::size_t c = 0; c < place.size(); ++c) {
    if (place[c] == threshold_place::above) out.push_back(static_cast<std::int64_t>(c));
  }
  return out;
}

return_map_row row_summary(const return_map& m, std::size_t r, std::size_t kappa_count) {
  return_map_row row;
  std::vector<std::int64_t> R;
  for (std::size_t c = r * kappa_count; c < (r + 1) * kappa_count; ++c) {
    if (m.place.at(c) != threshold_place::above) continue;
    ++row.computed;
    switch (cell_of(m.place[c], m.cells[c])) {
      case map_cell::returned:
        ++row.returned;
        R.push_back(m.cells[c].R);
        break;
      case map_cell::no_return:
        ++row.no_return;
        break;
      default:
        ++row.undecided;
        break;
    }
  }
  if (!R.empty()) {
    std::sort(R.begin(), R.end());
    row.median_R = R[(R.size() - 1) / 2];
    row.max_R = R.back();
  }
  return row;
}

}  // namespace chatter

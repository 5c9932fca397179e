#pragma once
// The map of proven return numbers R(kappa, r) (design.md section 5) over a rectangular grid of
// decimal kappa and r. Its lower edge is the threshold kappa_hat(r), below which the detachment
// trajectory chatters at once: each r first gets kappa_hat's proven bracket
// (proven_threshold.hpp), and a cell is computed (proven_return_number.hpp) only where its kappa
// is proven above the bracket. The others are marked and not computed: below the bracket (where
// the trajectory chatters at once near kappa_hat, R = 0) or inside it.
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/proven_threshold.hpp"
#include "chatter/sweep/shared_sweep.hpp"

namespace chatter {

// Where a cell's kappa lies against its r's bracket of kappa_hat, decided on enclosures.
enum class threshold_place : std::int8_t { above, below, inside };

threshold_place place_of(const decimal_parameter& kappa, const proven_threshold& kappa_hat);

// What a cell of the map shows; the codes are those of the HDF5 file (io/return_map_hdf5.hpp).
enum class map_cell : std::int8_t {
  returned = 0,   // proven R
  no_return = 1,  // proven: none of the first R_max + 1 impacts is in the chattering region
  undecided = 2,  // computed; not decided within the ladder's last rung
  below = 3,      // kappa proven below kappa_hat(r): not computed
  inside = 4,     // kappa inside kappa_hat(r)'s bracket: not computed
};

std::string_view to_string(map_cell c);
map_cell cell_of(threshold_place place, const proven_return& result);

struct return_map_settings {
  std::vector<decimal_parameter> r;
  std::vector<decimal_parameter> kappa;  // each > 1
  std::int64_t max_return = 1000;
  precision_ladder ladder;
  int threshold_digits = 12;  // kappa_hat's bracket, relative width about 10^-digits
};

struct return_map {
  std::vector<proven_threshold> kappa_hat;  // by r index
  std::vector<threshold_place> place;       // by cell: r index * kappa count + kappa index
  std::vector<proven_return> cells;         // by cell; a default proven_return where not computed
};

// One r's row of the map summed up: its computed cells and how they ended; R's lower median and
// largest value over the returned ones (-1 if none).
struct return_map_row {
  std::int64_t computed = 0;
  std::int64_t returned = 0;
  std::int64_t no_return = 0;
  std::int64_t undecided = 0;
  std::int64_t median_R = -1;
  std::int64_t max_R = -1;
};

return_map_row row_summary(const return_map& m, std::size_t r, std::size_t kappa_count);

// The brackets of kappa_hat(r) on the workers; progress(done, total) after each r.
template <class Progress>
std::vector<proven_threshold> return_map_thresholds(const return_map_settings& s, const sweep_workers& workers,
                                                    Progress&& progress) {
  return proven_kappa_hat_sweep(s.r, s.threshold_digits, s.ladder.max_digits, workers, progress);
}

// Each cell's place against its r's bracket, and the indices of the cells above theirs.
std::vector<threshold_place> places(const return_map_settings& s, const std::vector<proven_threshold>& kappa_hat);
std::vector<std::int64_t> cells_above(const std::vector<threshold_place>& place);

// The whole map from the brackets: the computed cells are items of the workers' threads and
// processes (the same map for any count of either); progress(done, total) after each cell.
template <class Progress>
return_map proven_return_map(const return_map_settings& s, std::vector<proven_threshold> kappa_hat,
                             const sweep_workers& workers, Progress&& progress) {
  return_map m;
  m.place = places(s, kappa_hat);
  m.kappa_hat = std::move(kappa_hat);
  m.cells.resize(m.place.size());
  const std::vector<std::int64_t> todo = cells_above(m.place);
  const std::vector<proven_return> done = shared_results<proven_return>(
      static_cast<std::int64_t>(todo.size()), workers,
      [&](std::int64_t i) {
        const auto c = static_cast<std::size_t>(todo[static_cast<std::size_t>(i)]);
        return proven_return_number(s.kappa[c % s.kappa.size()], s.r[c / s.kappa.size()], s.max_return, s.ladder);
      },
      progress);
  for (std::size_t i = 0; i < todo.size(); ++i) m.cells[static_cast<std::size_t>(todo[i])] = done[i];
  return m;
}

}  // namespace chatter

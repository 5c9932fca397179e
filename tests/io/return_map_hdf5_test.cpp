#include "chatter/io/return_map_hdf5.hpp"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "chatter/error.hpp"

namespace chatter {
namespace {

hdf5_return_map two_by_three() {
  hdf5_return_map m;
  m.r = {0.5, 0.9};
  m.kappa = {1.2, 1.6, 2.0};
  m.kappa_hat_below = {1.4, 1.06};
  m.kappa_hat_above = {1.41, 1.07};
  m.cell = {3, 0, 1, 0, 2, 4};
  m.R = {-1, 12, -1, 3, -1, -1};
  m.period = {-1, 2, -1, 1, -1, -1};
  m.tau_inf = {std::nan(""), 0.25, std::nan(""), 1.5, std::nan(""), std::nan("")};
  m.digits = {0, 40, 900, 35, 20000, 0};
  m.attributes = {{"r_grid", "0.5:0.9:2"}};
  return m;
}

TEST(ReturnMapHdf5, RoundTrip) {
  const hdf5_return_map m = two_by_three();
  const std::string path = (std::filesystem::temp_directory_path() / "chatter_return_map_test.h5").string();
  write_hdf5(path, m);
  const hdf5_return_map back = read_hdf5_return_map(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.r, m.r);
  EXPECT_EQ(back.kappa, m.kappa);
  EXPECT_EQ(back.kappa_hat_below, m.kappa_hat_below);
  EXPECT_EQ(back.kappa_hat_above, m.kappa_hat_above);
  EXPECT_EQ(back.cell, m.cell);
  EXPECT_EQ(back.R, m.R);
  EXPECT_EQ(back.period, m.period);
  EXPECT_EQ(back.digits, m.digits);
  ASSERT_EQ(back.tau_inf.size(), m.tau_inf.size());
  for (std::size_t i = 0; i < m.tau_inf.size(); ++i) {
    EXPECT_EQ(std::isnan(back.tau_inf[i]), std::isnan(m.tau_inf[i])) << i;
    if (!std::isnan(m.tau_inf[i])) {
      EXPECT_EQ(back.tau_inf[i], m.tau_inf[i]) << i;
    }
  }
}

TEST(ReturnMapHdf5, RefusesDatasetsOfTheWrongSizeAndPathsItCannotUse) {
  hdf5_return_map m = two_by_three();
  m.R.pop_back();
  const std::string path = (std::filesystem::temp_directory_path() / "chatter_return_map_bad.h5").string();
  EXPECT_THROW(write_hdf5(path, m), error);
  EXPECT_FALSE(std::filesystem::exists(path));  // refused before the file is made
  EXPECT_THROW(write_hdf5("/nonexistent/dir/x.h5", two_by_three()), error);
  EXPECT_THROW(read_hdf5_return_map("/nonexistent/x.h5"), error);
}

}  // namespace
}  // namespace chatter

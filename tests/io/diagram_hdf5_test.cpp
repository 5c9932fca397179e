#include "chatter/io/diagram_hdf5.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "chatter/error.hpp"

namespace chatter {
namespace {

TEST(DiagramHdf5, RoundTrip) {
  hdf5_diagram d{{0.5, 1.0, 1.5}, 2, 4, {}, {}, {}, {}, {{"r", "0.8"}}, {}};
  for (int i = 0; i < 3 * 2 * 4; ++i) {
    d.flight_time.push_back(0.1 * i);
    d.phase.push_back(0.01 * i);
    d.w.push_back(1.0 / (1 + i));
    d.event.push_back(static_cast<std::int8_t>(i % 7));
  }
  const std::string path = (std::filesystem::temp_directory_path() / "chatter_diagram_test.h5").string();
  write_hdf5(path, d);
  const hdf5_diagram back = read_hdf5(path);
  EXPECT_EQ(back.kappa, d.kappa);
  EXPECT_EQ(back.initial_conditions, 2);
  EXPECT_EQ(back.record, 4);
  EXPECT_EQ(back.flight_time, d.flight_time);
  EXPECT_EQ(back.phase, d.phase);
  EXPECT_EQ(back.w, d.w);
  EXPECT_EQ(back.event, d.event);
  EXPECT_TRUE(back.proven.empty());  // a double diagram has no /proven
  d.proven = {1, 0, 1, 1, 0, 1};
  write_hdf5(path, d);
  EXPECT_EQ(read_hdf5(path).proven, d.proven);
  std::filesystem::remove(path);
  EXPECT_THROW(write_hdf5("/nonexistent/dir/x.h5", d), error);
  EXPECT_THROW(read_hdf5("/nonexistent/x.h5"), error);
}

}  // namespace
}  // namespace chatter

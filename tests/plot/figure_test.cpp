#include "chatter/plot/figure.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <cairo.h>
#include <gtest/gtest.h>

#include "chatter/error.hpp"

namespace chatter::plot {
namespace {

std::string temp(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

// Dark pixels of a PNG inside the rectangle (x0, y0)-(x1, y1).
long dark_pixels(const std::string& path, int x0, int y0, int x1, int y1) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  long n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const auto px = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
      const unsigned r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, b = px & 0xff;
      if (r + g + b < 3 * 200) ++n;
    }
  }
  cairo_surface_destroy(s);
  return n;
}

TEST(Figure, LineFigureDrawsInsideThePlotArea) {
  std::vector<double> x, y;
  for (int i = 0; i <= 400; ++i) {
    x.push_back(i / 40.0);
    y.push_back(std::sin(i / 40.0));
  }
  figure f("sine", {0, 10, "t"}, {-1.2, 1.2, "y"});
  f.line(x, y, {0, 0, 1}, 2.0, "sin");
  const std::string path = temp("chatter_figure_line.png");
  f.save(path);
  EXPECT_GT(dark_pixels(path, 120, 70, 1150, 700), 2000);  // the curve
  EXPECT_GT(dark_pixels(path, 0, 700, 1200, 800), 100);    // tick labels and the axis label
  std::filesystem::remove(path);
}

TEST(Figure, SinglePointsStayVisibleInADensityRaster) {
  std::vector<double> x(1000000, 0.5), y(1000000, 0.5);
  x.push_back(0.2);
  y.push_back(0.8);  // one lonely point among a million at one place
  figure f("density", {0, 1, "x"}, {0, 1, "y"});
  f.density(x, y);
  const std::string path = temp("chatter_figure_density.png");
  f.save(path);
  // x = 0.2 -> pixel 110 + 0.2 * 1050 = 320; y = 0.8 -> 60 + 0.2 * 650 = 190.
  EXPECT_GE(dark_pixels(path, 316, 186, 325, 195), 1);
  std::filesystem::remove(path);
}

TEST(Figure, CellsTileTheirAreaWithoutSeamsAndTheLegendGoesBeside) {
  // Four cells of 0.5 x 0.5 fill the unit square; with the legend beside, the plot area is
  // x 110 to 950 (1200 - 250) and y 60 to 710 (800 - 90).
  figure f("cells", {0, 1, "x"}, {0, 1, "y"});
  f.legend_beside();
  f.cells({0.25, 0.75, 0.25, 0.75}, {0.25, 0.25, 0.75, 0.75}, 0.5, 0.5, {0.1, 0.1, 0.4}, "cells");
  const std::string path = temp("chatter_figure_cells.png");
  f.save(path);
  const long area = (946 - 114) * (706 - 64);
  EXPECT_EQ(dark_pixels(path, 114, 64, 946, 706), area);  // every pixel inside, the middle lines too
  EXPECT_EQ(dark_pixels(path, 528, 64, 533, 706), 5 * (706 - 64));
  EXPECT_GT(dark_pixels(path, 960, 60, 1200, 120), 100);  // the legend's swatch and text, right of the frame
  std::filesystem::remove(path);
}

TEST(Figure, SvgHasTextAndPngOrSvgOnly) {
  figure f("title here", {0, 1, "kappa"}, {0, 1, "w"});
  f.points({0.5}, {0.5}, {1, 0, 0}, 3.0);
  const std::string path = temp("chatter_figure.svg");
  f.save(path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  EXPECT_GT(text.str().size(), 2000U);
  std::filesystem::remove(path);
  EXPECT_THROW(f.save(temp("chatter_figure.jpg")), error);
  EXPECT_THROW(figure("x", {1, 0, "a"}, {0, 1, "b"}), error);
}

TEST(Figure, NiceTicks) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> t = nice_ticks(0.3, 2.2, 6);
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t.front(), 0.5, 1e-12);  // about 6 ticks over 1.9: steps of 0.5
  EXPECT_NEAR(t[1] - t[0], 0.5, 1e-12);
}

}  // namespace
}  // namespace chatter::plot

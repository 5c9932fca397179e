#pragma once
// Figures as PNG or SVG (by the file's extension), drawn with Cairo: axes with
// ticks and labels, a title, lines, points, maps of cells and density rasters for
// diagrams with millions of points. The core library never includes this.
#include <array>
#include <string>
#include <vector>

namespace chatter::plot {

struct axis {
  double lo;
  double hi;
  std::string label;
};

using rgb = std::array<double, 3>;

class figure {
 public:
  figure(std::string title, axis x, axis y, int width = 1200, int height = 800);

  // A polyline through (x[i], y[i]); NaN breaks the line.
  void line(const std::vector<double>& x, const std::vector<double>& y, rgb color, double width = 1.5,
            std::string legend = {});
  // Dots of the given radius in pixels.
  void points(const std::vector<double>& x, const std::vector<double>& y, rgb color, double radius = 1.0,
              std::string legend = {});
  // Filled rectangles, width x height in axis units, centred on (x[i], y[i]): the cells of a map.
  void cells(const std::vector<double>& x, const std::vector<double>& y, double width, double height, rgb color,
             std::string legend = {});
  // The legend right of the plot area rather than inside it, for a plot area the layers fill.
  // Before density(), whose raster is the plot area.
  void legend_beside();
  // Counts of (x, y) on a pixel grid of the plot area, shaded darker with more points
  // (logarithmically), so that a single point stays visible among millions.
  void density(const std::vector<double>& x, const std::vector<double>& y);

  // Writes PNG (.png) or SVG (.svg) to `path`; throws chatter::error otherwise.
  void save(const std::string& path) const;

 private:
  struct layer {
    enum kind_t { kind_line, kind_points, kind_cells } kind;
    std::vector<double> x, y;
    rgb color;
    double size;  // line width, dot radius (pixels) or cell width (axis units)
    std::string legend;
    double height = 0;  // cell height (axis units)
  };
  std::string title_;
  axis x_, y_;
  int width_, height_;
  double right_margin_;
  std::vector<layer> layers_;
  std::vector<unsigned> counts_;  // density raster, plot-area pixels, row 0 at the top
  int raster_w_ = 0, raster_h_ = 0;
};

// Tick positions: 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace chatter::plot

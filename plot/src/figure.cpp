#include "chatter/plot/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include "chatter/error.hpp"

namespace chatter::plot {

namespace {

constexpr double left = 110, right_inside = 40, right_beside = 250, top = 60, bottom = 90;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < step * 1e-9) return "0";
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo)) return ticks;
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) ticks.push_back(t);
  return ticks;
}

figure::figure(std::string title, axis x, axis y, int width, int height)
    : title_(std::move(title)),
      x_(std::move(x)),
      y_(std::move(y)),
      width_(width),
      height_(height),
      right_margin_(right_inside) {
  if (!(x_.hi > x_.lo) || !(y_.hi > y_.lo)) throw error("figure: each axis needs lo < hi");
}

void figure::line(const std::vector<double>& x, const std::vector<double>& y, rgb color, double width,
                  std::string legend) {
  layers_.push_back({layer::kind_line, x, y, color, width, std::move(legend)});
}

void figure::points(const std::vector<double>& x, const std::vector<double>& y, rgb color, double radius,
                    std::string legend) {
  layers_.push_back({layer::kind_points, x, y, color, radius, std::move(legend)});
}

void figure::cells(const std::vector<double>& x, const std::vector<double>& y, double width, double height, rgb color,
                   std::string legend) {
  layers_.push_back({layer::kind_cells, x, y, color, width, std::move(legend), height});
}

void figure::legend_beside() { right_margin_ = right_beside; }

void figure::density(const std::vector<double>& x, const std::vector<double>& y) {
  raster_w_ = static_cast<int>(width_ - left - right_margin_);
  raster_h_ = static_cast<int>(height_ - top - bottom);
  counts_.assign(static_cast<std::size_t>(raster_w_) * static_cast<std::size_t>(raster_h_), 0);
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    const double u = (x[i] - x_.lo) / (x_.hi - x_.lo), v = (y[i] - y_.lo) / (y_.hi - y_.lo);
    if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) continue;
    const int px = std::min(raster_w_ - 1, static_cast<int>(u * raster_w_));
    const int py = std::min(raster_h_ - 1, static_cast<int>((1 - v) * raster_h_));
    ++counts_[static_cast<std::size_t>(py) * static_cast<std::size_t>(raster_w_) + static_cast<std::size_t>(px)];
  }
}

void figure::save(const std::string& path) const {
  const bool png = ends_with(path, ".png"), svg = ends_with(path, ".svg");
  if (!png && !svg) throw error("figure '" + path + "': the file must end in .png or .svg");
  cairo_surface_t* surface = png ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_)
                                 : cairo_svg_surface_create(path.c_str(), width_, height_);
  cairo_t* cr = cairo_create(surface);
  const double plot_w = width_ - left - right_margin_, plot_h = height_ - top - bottom;
  auto sx = [&](double x) { return left + (x - x_.lo) / (x_.hi - x_.lo) * plot_w; };
  auto sy = [&](double y) { return top + (1 - (y - y_.lo) / (y_.hi - y_.lo)) * plot_h; };

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  if (!counts_.empty()) {
    const unsigned most = *std::max_element(counts_.begin(), counts_.end());
    cairo_surface_t* raster = cairo_image_surface_create(CAIRO_FORMAT_RGB24, raster_w_, raster_h_);
    cairo_surface_flush(raster);
    unsigned char* data = cairo_image_surface_get_data(raster);
    const int stride = cairo_image_surface_get_stride(raster);
    const double scale = std::log1p(static_cast<double>(most > 0 ? most : 1));
    for (int py = 0; py < raster_h_; ++py) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(py) * stride);
      for (int px = 0; px < raster_w_; ++px) {
        const unsigned c =
            counts_[static_cast<std::size_t>(py) * static_cast<std::size_t>(raster_w_) + static_cast<std::size_t>(px)];
        // One point: mid grey, so it shows; the busiest pixel: black.
        const double shade = c == 0 ? 1.0 : 0.55 * (1 - std::log1p(static_cast<double>(c)) / scale);
        const auto g = static_cast<std::uint32_t>(255 * shade);
        row[px] = (g << 16) | (g << 8) | g;
      }
    }
    cairo_surface_mark_dirty(raster);
    cairo_set_source_surface(cr, raster, left, top);
    cairo_paint(cr);
    cairo_surface_destroy(raster);
  }

  cairo_save(cr);
  cairo_rectangle(cr, left, top, plot_w, plot_h);
  cairo_clip(cr);
  for (const layer& l : layers_) {
    cairo_set_source_rgb(cr, l.color[0], l.color[1], l.color[2]);
    if (l.kind == layer::kind_line) {
      cairo_set_line_width(cr, l.size);
      bool pen_down = false;
      for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
        if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) {
          pen_down = false;
          continue;
        }
        if (pen_down) {
          cairo_line_to(cr, sx(l.x[i]), sy(l.y[i]));
        } else {
          cairo_move_to(cr, sx(l.x[i]), sy(l.y[i]));
          pen_down = true;
        }
      }
      cairo_stroke(cr);
    } else if (l.kind == layer::kind_cells) {
      // Edges on whole pixels, outwards, without antialiasing: neighbouring cells overlap by at most
      // a pixel rather than leave a seam where their shared edge rounds two ways.
      cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
      for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
        const double x0 = std::floor(sx(l.x[i] - l.size / 2)), x1 = std::ceil(sx(l.x[i] + l.size / 2));
        const double y0 = std::floor(sy(l.y[i] + l.height / 2)), y1 = std::ceil(sy(l.y[i] - l.height / 2));
        cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
      }
      cairo_fill(cr);
      cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
    } else {
      for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
        cairo_arc(cr, sx(l.x[i]), sy(l.y[i]), l.size, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
  }
  cairo_restore(cr);

  // Frame, ticks, labels, title, legend.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, left, top, plot_w, plot_h);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 18);
  cairo_text_extents_t ext;
  const std::vector<double> xt = nice_ticks(x_.lo, x_.hi), yt = nice_ticks(y_.lo, y_.hi);
  const double x_step = xt.size() > 1 ? xt[1] - xt[0] : 1, y_step = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    cairo_move_to(cr, sx(t), top + plot_h);
    cairo_line_to(cr, sx(t), top + plot_h - 8);
    cairo_stroke(cr);
    const std::string s = tick_label(t, x_step);
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_move_to(cr, sx(t) - ext.width / 2, top + plot_h + 26);
    cairo_show_text(cr, s.c_str());
  }
  for (double t : yt) {
    cairo_move_to(cr, left, sy(t));
    cairo_line_to(cr, left + 8, sy(t));
    cairo_stroke(cr);
    const std::string s = tick_label(t, y_step);
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_move_to(cr, left - ext.width - 10, sy(t) + ext.height / 2);
    cairo_show_text(cr, s.c_str());
  }
  cairo_set_font_size(cr, 22);
  cairo_text_extents(cr, x_.label.c_str(), &ext);
  cairo_move_to(cr, left + plot_w / 2 - ext.width / 2, height_ - 30);
  cairo_show_text(cr, x_.label.c_str());
  cairo_save(cr);
  cairo_text_extents(cr, y_.label.c_str(), &ext);
  cairo_move_to(cr, 40, top + plot_h / 2 + ext.width / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, y_.label.c_str());
  cairo_restore(cr);
  cairo_set_font_size(cr, 20);
  cairo_text_extents(cr, title_.c_str(), &ext);
  cairo_move_to(cr, left + plot_w / 2 - ext.width / 2, 38);
  cairo_show_text(cr, title_.c_str());
  double legend_y = top + 26;
  const double legend_x = right_margin_ == right_inside ? left + plot_w - 190 : left + plot_w + 20;
  cairo_set_font_size(cr, 17);
  for (const layer& l : layers_) {
    if (l.legend.empty()) continue;
    cairo_set_source_rgb(cr, l.color[0], l.color[1], l.color[2]);
    cairo_rectangle(cr, legend_x, legend_y - 12, 24, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, legend_x + 32, legend_y);
    cairo_show_text(cr, l.legend.c_str());
    legend_y += 24;
  }

  cairo_destroy(cr);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (png) status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw error("figure '" + path + "': " + cairo_status_to_string(status));
}

}  // namespace chatter::plot

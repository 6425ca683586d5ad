// Top view of the floor: heatmap cells, obstacles, paths and points in mm, y up; axes, colour bar
// and legend around it.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "swarm/plot/svg.hpp"

namespace swarm::plot {
namespace {
constexpr double kLeft = 64.0, kTop = 34.0, kBottom = 48.0;
constexpr double kColourBarSpace = 110.0, kLegendSpace = 130.0;
}  // namespace

MapPlot::MapPlot(double min_x_mm, double min_y_mm, double max_x_mm, double max_y_mm,
                 MapOptions options)
    : min_x_(min_x_mm),
      min_y_(min_y_mm),
      max_x_(max_x_mm),
      max_y_(max_y_mm),
      options_(std::move(options)) {
  if (!(max_x_ > min_x_) || !(max_y_ > min_y_)) {
    throw std::invalid_argument("MapPlot: empty bounds");
  }
  left_ = kLeft;
  top_ = kTop;
  plot_w_ = options_.plot_width_px;
  scale_ = plot_w_ / (max_x_ - min_x_);
  plot_h_ = (max_y_ - min_y_) * scale_;
}

Eigen::Vector2d MapPlot::to_pixels(const Eigen::Vector2d& p) const {
  return {left_ + (p.x() - min_x_) * scale_, top_ + (max_y_ - p.y()) * scale_};
}

void MapPlot::heatmap(const ScalarGrid& grid, double lo, double hi) {
  if (grid.nx < 1 || grid.ny < 1 ||
      grid.values.size() != static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny)) {
    throw std::invalid_argument("MapPlot::heatmap: values do not match nx * ny");
  }
  if (!(hi > lo)) {
    const auto [mn, mx] = std::minmax_element(grid.values.begin(), grid.values.end());
    lo = *mn;
    hi = *mx > *mn ? *mx : *mn + 1.0;
  }
  auto colour_of = [&](double v) { return sequential_colour((v - lo) / (hi - lo)).hex(); };
  // Cells in grid units: the group's transform maps cell corner (ix - 0.5, iy - 0.5) to its pixel
  // position, y flipped, so the runs below are written in small integers.
  const Eigen::Vector2d o =
      to_pixels({grid.origin_x_mm - 0.5 * grid.step_x_mm, grid.origin_y_mm - 0.5 * grid.step_y_mm});
  // One path per colour, one subpath per run of equal colour along a row: a quantized map has a
  // few dozen colours and long runs, so the picture stays small (~15 bytes per run).
  std::vector<std::pair<std::string, std::string>> paths;  // (colour, path data), first-seen order
  auto path_of = [&paths](const std::string& colour) -> std::string& {
    for (auto& [c, d] : paths) {
      if (c == colour) return d;
    }
    return paths.emplace_back(colour, std::string()).second;
  };
  for (int iy = 0; iy < grid.ny; ++iy) {
    int run_start = 0;
    std::string run_colour = colour_of(grid.values[static_cast<std::size_t>(iy) * grid.nx]);
    for (int ix = 1; ix <= grid.nx; ++ix) {
      std::string c =
          ix < grid.nx ? colour_of(grid.values[static_cast<std::size_t>(iy) * grid.nx + ix]) : "";
      if (c == run_colour) continue;
      path_of(run_colour) += "M" + std::to_string(run_start) + " " + std::to_string(iy) + "h" +
                             std::to_string(ix - run_start) + "v1h-" +
                             std::to_string(ix - run_start) + "z";
      run_start = ix;
      run_colour = std::move(c);
    }
  }
  std::string g = "<clipPath id=\"map-area\"><rect x=\"" + number_text(left_) + "\" y=\"" +
                  number_text(top_) + "\" width=\"" + number_text(plot_w_) + "\" height=\"" +
                  number_text(plot_h_) +
                  "\"/></clipPath>\n<g clip-path=\"url(#map-area)\">"
                  "<g class=\"heatmap\" shape-rendering=\"crispEdges\" transform=\"translate(" +
                  number_text(o.x(), 3) + " " + number_text(o.y(), 3) + ") scale(" +
                  number_text(grid.step_x_mm * scale_, 5) + " " +
                  number_text(-grid.step_y_mm * scale_, 5) + ")\">\n";
  for (const auto& [colour, d] : paths) g += "<path fill=\"" + colour + "\" d=\"" + d + "\"/>\n";
  g += "</g></g>\n";
  layers_ += g;

  // Colour bar: 64 strips from lo (bottom) to hi (top), ticks at nice dBm values.
  SvgDocument bar(0, 0);
  const double bx = left_ + plot_w_ + 22.0, bw = 16.0, by = top_, bh = plot_h_;
  constexpr int strips = 64;
  for (int i = 0; i < strips; ++i) {
    const double t0 = static_cast<double>(i) / strips;
    bar.rect(bx, by + bh * (1.0 - (i + 1.0) / strips), bw, bh / strips + 0.5,
             sequential_colour(t0 + 0.5 / strips).hex(), "shape-rendering=\"crispEdges\"");
  }
  bar.rect(bx, by, bw, bh, "none", "stroke=\"#000000\" stroke-width=\"0.8\"");
  for (double t : nice_ticks(lo, hi, 8)) {
    const double y = by + bh * (1.0 - (t - lo) / (hi - lo));
    bar.line(bx + bw, y, bx + bw + 4, y, "#000000", 0.8);
    bar.text(bx + bw + 7, y + 4, number_text(t, 1), 11);
  }
  bar.text(bx + bw / 2 + 60, by + bh / 2, options_.colour_label, 12, "middle", 90);
  // Drawn into a scratch document whose elements are kept; svg() places them after the axes.
  colour_bar_ = bar.body();
}

void MapPlot::trajectory(const std::vector<Eigen::Vector2d>& path_mm, std::size_t robot,
                         std::string_view label) {
  if (path_mm.empty()) return;
  const std::string c = series_colour(robot).hex();
  SvgDocument d(0, 0);
  std::vector<Eigen::Vector2d> px;
  for (const auto& p : path_mm) px.push_back(to_pixels(p));
  std::string out = "<g class=\"trajectory\">\n";
  d.polyline(px, c, 1.6);
  for (const auto& p : px) d.circle(p.x(), p.y(), 1.8, c);
  d.circle(px.front().x(), px.front().y(), 5.5, "none", c, 2.0);  // start
  d.rect(px.back().x() - 4.5, px.back().y() - 4.5, 9, 9, c,
         "stroke=\"#000000\" stroke-width=\"0.8\"");  // end
  out += d.body() + "</g>\n";
  layers_ += out;
  if (!label.empty()) legend_.emplace_back(c, std::string(label));
}

void MapPlot::polygon(const std::vector<Eigen::Vector2d>& vertices_mm, std::string_view fill,
                      double opacity) {
  if (vertices_mm.size() < 3) return;
  std::vector<Eigen::Vector2d> px;
  for (const auto& p : vertices_mm) px.push_back(to_pixels(p));
  SvgDocument d(0, 0);
  d.polygon(px, fill, opacity, "#000000");
  layers_ += "<g class=\"obstacle\">" + d.body() + "</g>\n";
}

void MapPlot::boxes(const std::vector<std::array<double, 4>>& boxes_mm, std::string_view fill,
                    double opacity, std::string_view layer, std::string_view label) {
  if (boxes_mm.empty()) return;
  SvgDocument d(0, 0);
  for (const auto& box : boxes_mm) {
    // Clipped to the map's extent (a floor map may reach beyond the arena drawn).
    const std::array<double, 4> b = {std::max(box[0], min_x_), std::max(box[1], min_y_),
                                     std::min(box[2], max_x_), std::min(box[3], max_y_)};
    if (b[0] >= b[2] || b[1] >= b[3]) continue;
    const Eigen::Vector2d lo = to_pixels({b[0], b[3]});  // top-left in pixels (y flips)
    const Eigen::Vector2d hi = to_pixels({b[2], b[1]});
    // A third of a pixel of overlap: rows that meet exactly still leave a hairline seam in
    // renderers that round each box on its own.
    d.rect(lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y() + 0.35, fill);
  }
  layers_ += "<g class=\"" + escape_xml(layer) + "\" opacity=\"" + number_text(opacity) +
             "\" shape-rendering=\"crispEdges\">" + d.body() + "</g>\n";
  if (!label.empty()) legend_.emplace_back(std::string(fill), std::string(label));
}

void MapPlot::point(const Eigen::Vector2d& p_mm, Colour colour, double radius_px,
                    std::string_view label) {
  const Eigen::Vector2d p = to_pixels(p_mm);
  layers_ += "<circle cx=\"" + number_text(p.x()) + "\" cy=\"" + number_text(p.y()) + "\" r=\"" +
             number_text(radius_px) + "\" fill=\"" + colour.hex() +
             "\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
  if (!label.empty()) legend_.emplace_back(colour.hex(), std::string(label));
}

void MapPlot::star(const Eigen::Vector2d& p_mm, std::string_view label, double radius_px,
                   std::string_view fill) {
  const Eigen::Vector2d p = to_pixels(p_mm);
  SvgDocument d(0, 0);
  d.star(p.x(), p.y(), radius_px, fill, "#000000");
  layers_ += d.body();
  if (!label.empty()) legend_.emplace_back(std::string(fill), std::string(label));
}

std::string MapPlot::svg() const {
  const double legend_x = left_ + plot_w_ + (colour_bar_.empty() ? 16.0 : kColourBarSpace);
  const double width = legend_x + (legend_.empty() ? 0.0 : kLegendSpace) + 10.0;
  SvgDocument doc(width, top_ + plot_h_ + kBottom);
  if (!options_.title.empty()) doc.text(left_ + plot_w_ / 2, 20, options_.title, 14, "middle");
  doc.raw(layers_);
  doc.rect(left_, top_, plot_w_, plot_h_, "none", "stroke=\"#000000\" stroke-width=\"1\"");
  for (double t : nice_ticks(min_x_, max_x_, 6)) {
    const double x = to_pixels({t, min_y_}).x();
    doc.line(x, top_ + plot_h_, x, top_ + plot_h_ + 5, "#000000", 1);
    doc.text(x, top_ + plot_h_ + 18, number_text(t, 0), 11, "middle");
  }
  for (double t : nice_ticks(min_y_, max_y_, 6)) {
    const double y = to_pixels({min_x_, t}).y();
    doc.line(left_ - 5, y, left_, y, "#000000", 1);
    doc.text(left_ - 8, y + 4, number_text(t, 0), 11, "end");
  }
  doc.text(left_ + plot_w_ / 2, top_ + plot_h_ + 38, "x (mm)", 12, "middle");
  doc.text(16, top_ + plot_h_ / 2, "y (mm)", 12, "middle", -90);
  doc.raw(colour_bar_);
  double ly = top_ + 10;
  for (const auto& [colour, label] : legend_) {
    doc.rect(legend_x, ly - 8, 10, 10, colour, "stroke=\"#000000\" stroke-width=\"0.5\"");
    doc.text(legend_x + 14, ly + 1, label, 11);
    ly += 16;
  }
  return doc.str();
}

void MapPlot::save(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const std::string text = svg();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error(file.string() + ": cannot write SVG");
}

}  // namespace swarm::plot

#pragma once
// A small SVG writer for the project's pictures: RSSI heatmaps with a dBm colour bar and mm axes,
// robot trajectories (one colour per robot, start circle, end marker), obstacle polygons, the
// source as a star, and line charts (e.g. Gbest per iteration). Output is plain SVG 1.1 that
// browsers and rsvg-convert render. Depends only on the standard library and Eigen.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::plot {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  std::string hex() const;  ///< "#rrggbb"
  bool operator==(const Colour& o) const { return r == o.r && g == o.g && b == o.b; }
};
/// Perceptually ordered sequential scale (viridis), t clamped to [0, 1]: dark blue = weak, yellow =
/// strong.
Colour sequential_colour(double t);
/// Distinct colours for robots / series; cycles after 10.
Colour series_colour(std::size_t index);

/// Escapes &, <, >, " and ' for text and attribute values.
std::string escape_xml(std::string_view text);
/// Short fixed-point text for coordinates ("12.5", "-3", at most `decimals` decimals).
std::string number_text(double v, int decimals = 2);

/// An SVG document assembled as text. The helpers write one element each.
class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px);
  double width() const { return width_; }
  double height() const { return height_; }
  /// Appends raw SVG markup (must be well-formed).
  void raw(std::string markup);
  void rect(double x, double y, double w, double h, std::string_view fill,
            std::string_view extra_attributes = {});
  void line(double x1, double y1, double x2, double y2, std::string_view stroke,
            double width = 1.0);
  /// anchor: "start", "middle" or "end"; rotate_deg turns the text about its anchor point.
  void text(double x, double y, std::string_view content, double size_px = 12.0,
            std::string_view anchor = "start", double rotate_deg = 0.0);
  void polyline(const std::vector<Eigen::Vector2d>& pixels, std::string_view stroke,
                double width = 1.5);
  void polygon(const std::vector<Eigen::Vector2d>& pixels, std::string_view fill, double opacity,
               std::string_view stroke = "none");
  void circle(double cx, double cy, double r, std::string_view fill,
              std::string_view stroke = "none", double stroke_width = 1.0);
  /// Five-pointed star centred at (cx, cy) with outer radius r.
  void star(double cx, double cy, double r, std::string_view fill,
            std::string_view stroke = "#000");
  /// The elements written so far, without the document wrapper (to embed them elsewhere).
  const std::string& body() const { return body_; }
  /// The whole document, "<?xml ...?><svg ...>...</svg>".
  std::string str() const;
  /// Writes str() to a file; throws std::runtime_error naming the file if that fails.
  void save(const std::filesystem::path& file) const;

 private:
  double width_, height_;
  std::string body_;
};

/// Values on a regular grid: node (ix, iy) at origin + (ix * step_x, iy * step_y), row-major by y.
struct ScalarGrid {
  double origin_x_mm = 0.0, origin_y_mm = 0.0;
  double step_x_mm = 1.0, step_y_mm = 1.0;
  int nx = 0, ny = 0;
  std::vector<double> values;  ///< values[iy * nx + ix]
};

/// Samples any function of position (e.g. [&](auto& p) { return field.rssi_dbm(p); }) on the
/// grid of about step_mm spacing with nodes on all four edges of the rectangle.
ScalarGrid sample_grid(const std::function<double(const Eigen::Vector2d&)>& f, double min_x_mm,
                       double min_y_mm, double max_x_mm, double max_y_mm, double step_mm);

struct MapOptions {
  double plot_width_px = 560.0;  ///< width of the map area; the height follows the aspect ratio
  std::string title;
  std::string colour_label = "RSSI (dBm)";
};

/// A top view of the floor in mm (x to the right, y up), drawn over an optional heatmap.
class MapPlot {
 public:
  MapPlot(double min_x_mm, double min_y_mm, double max_x_mm, double max_y_mm,
          MapOptions options = {});
  /// Colours each node's cell (centred on the node, clipped to the map) by value in [lo, hi];
  /// draws the colour bar with its ticks. lo >= hi: the grid's own range.
  void heatmap(const ScalarGrid& grid, double lo = 0.0, double hi = 0.0);
  /// A robot's path: polyline with small vertex dots in series_colour(robot), a hollow circle at
  /// the start and a filled square at the end; a labelled entry in the legend if label is not
  /// empty.
  void trajectory(const std::vector<Eigen::Vector2d>& path_mm, std::size_t robot,
                  std::string_view label = {});
  /// An obstacle.
  void polygon(const std::vector<Eigen::Vector2d>& vertices_mm, std::string_view fill = "#444444",
               double opacity = 0.75);
  /// Axis-aligned boxes {min_x, min_y, max_x, max_y} in mm, filled without outline, as one layer
  /// of class `layer` (a floor map's cells, merged into runs); a legend entry if label is set.
  void boxes(const std::vector<std::array<double, 4>>& boxes_mm, std::string_view fill,
             double opacity, std::string_view layer, std::string_view label = {});
  void point(const Eigen::Vector2d& p_mm, Colour colour, double radius_px = 4.0,
             std::string_view label = {});
  /// The source (or any point of note) as a star.
  void star(const Eigen::Vector2d& p_mm, std::string_view label = "source", double radius_px = 9.0,
            std::string_view fill = "#ff2020");

  Eigen::Vector2d to_pixels(const Eigen::Vector2d& p_mm) const;
  /// The finished picture (axes, ticks, labels and legend drawn on top).
  std::string svg() const;
  void save(const std::filesystem::path& file) const;

 private:
  double min_x_, min_y_, max_x_, max_y_;
  MapOptions options_;
  double left_, top_, plot_w_, plot_h_, scale_;
  std::string layers_;  // heatmap, obstacles, paths, points in drawing order
  std::string colour_bar_;
  std::vector<std::pair<std::string, std::string>> legend_;  // (colour, label)
};

struct LineSeries {
  std::string name;
  std::vector<double> x, y;
};

/// Several series against shared axes, with nice ticks, axis labels and a legend.
class LineChart {
 public:
  LineChart(std::string title, std::string x_label, std::string y_label, double width_px = 640.0,
            double height_px = 400.0);
  /// x and y must have the same length (std::invalid_argument otherwise).
  void add_series(std::string name, std::vector<double> x, std::vector<double> y);
  /// y against 1, 2, 3, ... (e.g. iterations).
  void add_series(std::string name, std::vector<double> y);
  std::string svg() const;
  void save(const std::filesystem::path& file) const;

 private:
  std::string title_, x_label_, y_label_;
  double width_, height_;
  std::vector<LineSeries> series_;
};

/// About `target` round tick values ("1, 2, 5 x 10^k" steps) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// [lo, hi] widened to whole steps of nice_ticks(lo, hi, target), so an axis ends on a tick at or
/// beyond its data (nice_ticks() itself stops at the last tick inside the range). lo == hi: as is.
struct AxisRange {
  double lo, hi;
};
AxisRange nice_range(double lo, double hi, int target = 6);

}  // namespace swarm::plot

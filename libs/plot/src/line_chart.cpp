// Line charts: several series on shared, nicely ticked axes with a legend.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "swarm/plot/svg.hpp"

namespace swarm::plot {

LineChart::LineChart(std::string title, std::string x_label, std::string y_label, double width_px,
                     double height_px)
    : title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)),
      width_(width_px),
      height_(height_px) {}

void LineChart::add_series(std::string name, std::vector<double> x, std::vector<double> y) {
  if (x.size() != y.size())
    throw std::invalid_argument("LineChart::add_series: x and y differ in length");
  series_.push_back({std::move(name), std::move(x), std::move(y)});
}

void LineChart::add_series(std::string name, std::vector<double> y) {
  std::vector<double> x(y.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i + 1);
  add_series(std::move(name), std::move(x), std::move(y));
}

std::string LineChart::svg() const {
  constexpr double left = 70, top = 36, bottom = 52;
  // The legend's column is as wide as its longest name (about 6.5 px a character at 11 px).
  std::size_t longest = 0;
  for (const auto& s : series_) longest = std::max(longest, s.name.size());
  const double right = std::max(150.0, 40.0 + 6.5 * static_cast<double>(longest));
  const double pw = width_ - left - right, ph = height_ - top - bottom;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const auto& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
    }
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  if (x_hi == x_lo) x_hi = x_lo + 1;
  if (y_hi == y_lo) y_lo -= 0.5, y_hi += 0.5;
  // Extend the y range to whole ticks so lines never touch the frame.
  const AxisRange y_range = nice_range(y_lo, y_hi, 6);
  y_lo = y_range.lo;
  y_hi = y_range.hi;
  auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * pw; };
  auto py = [&](double y) { return top + (y_hi - y) / (y_hi - y_lo) * ph; };

  SvgDocument doc(width_, height_);
  if (!title_.empty()) doc.text(left + pw / 2, 22, title_, 14, "middle");
  for (double t : nice_ticks(y_lo, y_hi, 6)) {
    doc.line(left, py(t), left + pw, py(t), "#dddddd", 0.8);
    doc.text(left - 8, py(t) + 4, number_text(t, 3), 11, "end");
  }
  for (double t : nice_ticks(x_lo, x_hi, 8)) {
    doc.line(px(t), top + ph, px(t), top + ph + 5, "#000000", 1);
    doc.text(px(t), top + ph + 18, number_text(t, 3), 11, "middle");
  }
  doc.rect(left, top, pw, ph, "none", "stroke=\"#000000\" stroke-width=\"1\"");
  doc.text(left + pw / 2, height_ - 12, x_label_, 12, "middle");
  doc.text(18, top + ph / 2, y_label_, 12, "middle", -90);
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const auto& s = series_[k];
    const std::string c = series_colour(k).hex();
    std::vector<Eigen::Vector2d> pts;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.emplace_back(px(s.x[i]), py(s.y[i]));
    }
    doc.raw("<g class=\"series\">\n");
    doc.polyline(pts, c, 1.8);
    if (pts.size() <= 60) {
      for (const auto& p : pts) doc.circle(p.x(), p.y(), 2.2, c);
    }
    doc.raw("</g>\n");
    const double ly = top + 10 + 16.0 * static_cast<double>(k);
    doc.line(left + pw + 12, ly - 3, left + pw + 32, ly - 3, c, 2.5);
    doc.text(left + pw + 36, ly + 1, s.name, 11);
  }
  return doc.str();
}

void LineChart::save(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const std::string text = svg();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error(file.string() + ": cannot write SVG");
}

}  // namespace swarm::plot

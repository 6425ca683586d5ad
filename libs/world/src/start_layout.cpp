#include "start_layout.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

namespace swarm::world::detail {
namespace {

constexpr double kFacingIntoTheArena = M_PI / 2;

/// How many positions `spacing` apart fit on `length` with a body of `radius` at each end.
int positions_on(double length_mm, double radius_mm, double spacing_mm) {
  if (length_mm < 2.0 * radius_mm) return 0;
  // The tolerance keeps an exact fit (a length made for n robots) from losing one to rounding.
  return static_cast<int>(std::floor((length_mm - 2.0 * radius_mm) / spacing_mm + 1e-9)) + 1;
}

std::string area_text(const field::Bounds& a) {
  return fmt::format("{:g} x {:g} mm", a.width_mm(), a.height_mm());
}

}  // namespace

std::optional<std::vector<RobotSpec>> row_layout(int count, const field::Bounds& area,
                                                 double radius_mm, std::string& why) {
  const double step = area.width_mm() / (count + 1);
  if (step < 2.0 * radius_mm || area.height_mm() < 2.0 * radius_mm) {
    why = fmt::format(
        "a row of {} robots of radius {:g} mm does not fit in the start area ({}): neighbours "
        "would be {:.1f} mm apart (at least 2R = {:g} mm; give a grid layout or a larger area)",
        count, radius_mm, area_text(area), step, 2.0 * radius_mm);
    return std::nullopt;
  }
  // Along the bottom edge, facing into the arena, like robots lined up before a run.
  const double above = std::min(std::max(2.0 * radius_mm, 200.0), area.height_mm() / 2.0);
  std::vector<RobotSpec> robots;
  for (int i = 0; i < count; ++i) {
    RobotSpec r;
    r.id = static_cast<std::uint32_t>(i + 1);
    r.start_mm = {area.min_x_mm + step * (i + 1), area.min_y_mm + above};
    r.heading_rad = kFacingIntoTheArena;
    robots.push_back(r);
  }
  return robots;
}

std::optional<std::vector<RobotSpec>> grid_layout(int count, const field::Bounds& area,
                                                  double radius_mm, double spacing_mm,
                                                  std::string& why) {
  const int max_cols = positions_on(area.width_mm(), radius_mm, spacing_mm);
  const int max_rows = positions_on(area.height_mm(), radius_mm, spacing_mm);
  if (static_cast<long>(max_cols) * max_rows < count) {
    why = fmt::format(
        "a grid of spacing {:g} mm (2R + gap_mm) holds at most {} robots of radius {:g} mm in the "
        "start area ({})",
        spacing_mm, static_cast<long>(max_cols) * max_rows, radius_mm, area_text(area));
    return std::nullopt;
  }
  // As square as the area allows: the square's side, or more columns when the rows run out.
  const int square = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const int cols = std::min(max_cols, std::max(square, (count + max_rows - 1) / max_rows));
  const int rows = (count + cols - 1) / cols;
  const double x0 = 0.5 * (area.min_x_mm + area.max_x_mm) - 0.5 * (cols - 1) * spacing_mm;
  const double y0 = 0.5 * (area.min_y_mm + area.max_y_mm) - 0.5 * (rows - 1) * spacing_mm;
  std::vector<RobotSpec> robots;
  for (int i = 0; i < count; ++i) {
    RobotSpec r;
    r.id = static_cast<std::uint32_t>(i + 1);
    r.start_mm = {x0 + (i % cols) * spacing_mm, y0 + (i / cols) * spacing_mm};
    r.heading_rad = kFacingIntoTheArena;
    robots.push_back(r);
  }
  return robots;
}

std::optional<std::vector<RobotSpec>> floor_layout(
    int count, const field::Bounds& area, double radius_mm, double spacing_mm,
    const std::function<bool(const Eigen::Vector2d&)>& on_floor, std::string& why) {
  std::vector<RobotSpec> robots;
  for (double y = area.min_y_mm + radius_mm;
       y <= area.max_y_mm - radius_mm && static_cast<int>(robots.size()) < count; y += spacing_mm) {
    for (double x = area.min_x_mm + radius_mm;
         x <= area.max_x_mm - radius_mm && static_cast<int>(robots.size()) < count;
         x += spacing_mm) {
      if (!on_floor({x, y})) continue;
      RobotSpec r;
      r.id = static_cast<std::uint32_t>(robots.size() + 1);
      r.start_mm = {x, y};
      r.heading_rad = kFacingIntoTheArena;
      robots.push_back(r);
    }
  }
  if (static_cast<int>(robots.size()) < count) {
    why = fmt::format(
        "the start area ({}) holds {} of the {} robots of radius {:g} mm on the free floor",
        area_text(area), robots.size(), count, radius_mm);
    return std::nullopt;
  }
  return robots;
}

}  // namespace swarm::world::detail

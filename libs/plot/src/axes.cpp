#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarm/plot/svg.hpp"

namespace swarm::plot {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int k = 0; k <= 1000; ++k) {
    const double t = first + k * step;  // not accumulated, so no drift
    if (t > hi + step * 1e-9) break;
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

AxisRange nice_range(double lo, double hi, int target) {
  const auto ticks = nice_ticks(lo, hi, target);
  if (ticks.size() < 2) return {lo, hi};
  const double step = ticks[1] - ticks[0];
  // The same tolerance as nice_ticks(): a bound a rounding error past a tick stays on it.
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

ScalarGrid sample_grid(const std::function<double(const Eigen::Vector2d&)>& f, double min_x_mm,
                       double min_y_mm, double max_x_mm, double max_y_mm, double step_mm) {
  if (!(step_mm > 0.0) || !(max_x_mm > min_x_mm) || !(max_y_mm > min_y_mm)) {
    throw std::invalid_argument("sample_grid: empty rectangle or non-positive step");
  }
  ScalarGrid g;
  g.origin_x_mm = min_x_mm;
  g.origin_y_mm = min_y_mm;
  g.nx = std::max(2, static_cast<int>(std::ceil((max_x_mm - min_x_mm) / step_mm - 1e-9)) + 1);
  g.ny = std::max(2, static_cast<int>(std::ceil((max_y_mm - min_y_mm) / step_mm - 1e-9)) + 1);
  g.step_x_mm = (max_x_mm - min_x_mm) / (g.nx - 1);
  g.step_y_mm = (max_y_mm - min_y_mm) / (g.ny - 1);
  g.values.resize(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      g.values[static_cast<std::size_t>(iy) * g.nx + ix] =
          f({min_x_mm + g.step_x_mm * ix, min_y_mm + g.step_y_mm * iy});
    }
  }
  return g;
}

}  // namespace swarm::plot

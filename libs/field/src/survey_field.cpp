// From scattered survey samples to a regular-grid field: repeats averaged per spot, the grid filled
// by a k-nearest-neighbour estimator (Gaussian kernel by default), and cross-validation of it.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <string>

#include "spot_index.hpp"
#include "swarm/core/error.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/field/survey.hpp"

namespace swarm::field {

SurveySpots average_repeats(const SurveySamples& samples) {
  std::map<std::pair<double, double>, std::pair<double, int>> sums;
  for (std::size_t i = 0; i < samples.positions_mm.size(); ++i) {
    auto& [sum, count] = sums[{samples.positions_mm[i].x(), samples.positions_mm[i].y()}];
    sum += samples.rssi_dbm[i];
    ++count;
  }
  SurveySpots spots;
  for (const auto& [pos, acc] : sums) {
    spots.positions_mm.emplace_back(pos.first, pos.second);
    spots.mean_rssi_dbm.push_back(acc.first / acc.second);
    spots.sample_count.push_back(acc.second);
  }
  return spots;
}

ReadingNoise reading_noise_of(const SurveySamples& samples) {
  std::map<std::pair<double, double>, std::vector<double>> by_spot;
  for (std::size_t i = 0; i < samples.positions_mm.size(); ++i) {
    by_spot[{samples.positions_mm[i].x(), samples.positions_mm[i].y()}].push_back(
        samples.rssi_dbm[i]);
  }
  ReadingNoise noise;
  double squares = 0.0;
  int degrees = 0;
  for (const auto& [spot, readings] : by_spot) {
    const auto n = static_cast<int>(readings.size());
    if (n < 2) continue;
    const double mean = std::accumulate(readings.begin(), readings.end(), 0.0) / n;
    // A residual from its own spot's mean is smaller than the reading's noise by sqrt((n-1)/n).
    const double scale = std::sqrt(static_cast<double>(n) / (n - 1));
    for (const double r : readings) {
      squares += (r - mean) * (r - mean);
      noise.residuals_db.push_back((r - mean) * scale);
    }
    degrees += n - 1;
    ++noise.spots;
    noise.readings += n;
  }
  if (degrees > 0) noise.sd_db = std::sqrt(squares / degrees);
  return noise;
}

struct SpotInterpolator::Impl {
  SurveySpots spots;
  SurveyOptions options;
  detail::SpotIndex index;
  Impl(SurveySpots s, SurveyOptions o)
      : spots(std::move(s)), options(o), index(spots.positions_mm) {}
};

SpotInterpolator::SpotInterpolator(SurveySpots spots, SurveyOptions options) {
  if (options.neighbours < 1) {
    throw_input_error("survey options", "neighbours", "must be at least 1",
                      std::to_string(options.neighbours));
  }
  if (!(options.kernel_sigma_mm > 0.0)) {
    throw_input_error("survey options", "kernel_sigma_mm", "must be positive",
                      std::to_string(options.kernel_sigma_mm));
  }
  if (!(options.idw_power > 0.0)) {
    throw_input_error("survey options", "idw_power", "must be positive",
                      std::to_string(options.idw_power));
  }
  impl_ = std::make_unique<Impl>(std::move(spots), options);
}
SpotInterpolator::~SpotInterpolator() = default;
SpotInterpolator::SpotInterpolator(SpotInterpolator&&) noexcept = default;
SpotInterpolator& SpotInterpolator::operator=(SpotInterpolator&&) noexcept = default;
const SurveySpots& SpotInterpolator::spots() const { return impl_->spots; }

double SpotInterpolator::estimate(const Eigen::Vector2d& p, const Eigen::Vector2d& excluded_centre,
                                  double exclusion_radius_mm) const {
  const auto& opt = impl_->options;
  const auto& values = impl_->spots.mean_rssi_dbm;
  // Only called while building grids and in cross-validation, never in a PSO loop.
  thread_local std::vector<std::pair<double, int>> near;
  const int k = opt.method == Interpolation::kNearest ? 1 : opt.neighbours;
  impl_->index.k_nearest(p, k, excluded_centre, exclusion_radius_mm, near);
  if (near.empty()) return std::nan("");
  if (opt.method == Interpolation::kNearest) return values[near.front().second];
  // IDW's weight is infinite on a spot: it passes through it exactly.
  if (opt.method == Interpolation::kIdw && near.front().first < 1e-12)
    return values[near.front().second];
  double weight_sum = 0.0, value_sum = 0.0;
  if (opt.method == Interpolation::kIdw) {
    for (const auto& [d2, i] : near) {
      const double w = std::pow(d2, -0.5 * opt.idw_power);
      weight_sum += w;
      value_sum += w * values[i];
    }
  } else {
    // Weights relative to the nearest spot, so far-from-data points (where every absolute weight
    // would underflow) still get the kernel-weighted mean of their neighbours.
    const double inv_two_sigma2 = 1.0 / (2.0 * opt.kernel_sigma_mm * opt.kernel_sigma_mm);
    const double d2_min = near.front().first;
    for (const auto& [d2, i] : near) {
      const double w = std::exp(-(d2 - d2_min) * inv_two_sigma2);
      weight_sum += w;
      value_sum += w * values[i];
    }
  }
  return value_sum / weight_sum;
}

InterpolationError leave_one_out_error(const SurveySpots& spots, const SurveyOptions& options,
                                       double exclusion_radius_mm) {
  const SpotInterpolator interp(spots, options);
  InterpolationError err;
  double sq = 0.0, abs_sum = 0.0;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const auto& p = spots.positions_mm[i];
    // Radius 0 must still drop the spot itself: exclude anything closer than a hair.
    const double radius = std::max(exclusion_radius_mm, 1e-6);
    const double predicted = interp.estimate(p, p, radius);
    if (!std::isfinite(predicted)) continue;
    const double e = predicted - spots.mean_rssi_dbm[i];
    sq += e * e;
    abs_sum += std::abs(e);
    ++err.spots;
  }
  if (err.spots > 0) {
    err.rmse_db = std::sqrt(sq / static_cast<double>(err.spots));
    err.mae_db = abs_sum / static_cast<double>(err.spots);
  }
  return err;
}

namespace {

/// The sorted distinct values of one coordinate if they are evenly spaced (a regular grid axis).
std::optional<std::vector<double>> even_axis(std::vector<double> coords) {
  std::sort(coords.begin(), coords.end());
  coords.erase(std::unique(coords.begin(), coords.end()), coords.end());
  if (coords.size() < 2) return std::nullopt;
  const double step = (coords.back() - coords.front()) / static_cast<double>(coords.size() - 1);
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const double expected = coords.front() + step * static_cast<double>(i);
    if (std::abs(coords[i] - expected) > 1e-6 * std::max(1.0, step)) return std::nullopt;
  }
  return coords;
}

/// A complete regular grid of spots (one per node) as a GridField; nullopt if it is not one.
FieldPtr grid_as_is(const SurveySpots& spots, const std::string& description) {
  std::vector<double> xs, ys;
  for (const auto& p : spots.positions_mm) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  const auto ax = even_axis(xs);
  const auto ay = even_axis(ys);
  if (!ax || !ay || ax->size() * ay->size() != spots.size()) return nullptr;
  GridGeometry g;
  g.nx = static_cast<int>(ax->size());
  g.ny = static_cast<int>(ay->size());
  g.origin_x_mm = ax->front();
  g.origin_y_mm = ay->front();
  g.step_x_mm = (ax->back() - ax->front()) / (g.nx - 1);
  g.step_y_mm = (ay->back() - ay->front()) / (g.ny - 1);
  std::vector<double> values(spots.size());
  // Spots are sorted by (x, y), so spot i is node (i / ny, i % ny).
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const int ix = static_cast<int>(i) / g.ny;
    const int iy = static_cast<int>(i) % g.ny;
    values[static_cast<std::size_t>(iy) * g.nx + ix] = spots.mean_rssi_dbm[i];
  }
  return std::make_shared<GridField>(g, std::move(values), description);
}

std::string method_name(Interpolation m) {
  switch (m) {
    case Interpolation::kGaussianKernel:
      return "gaussian_kernel";
    case Interpolation::kIdw:
      return "idw";
    case Interpolation::kNearest:
      return "nearest";
  }
  return "?";
}

}  // namespace

namespace {
FieldPtr survey_grid(const SurveySamples& samples, const SurveyOptions& options);
}  // namespace

FieldPtr survey_field(const SurveySamples& samples, const SurveyOptions& options) {
  auto field = std::const_pointer_cast<Field>(survey_grid(samples, options));
  auto noise = std::make_shared<ReadingNoise>(reading_noise_of(samples));
  if (noise->spots > 0) static_cast<GridField&>(*field).set_reading_noise(std::move(noise));
  return field;
}

namespace {
FieldPtr survey_grid(const SurveySamples& samples, const SurveyOptions& options) {
  SurveySpots spots = average_repeats(samples);
  const std::string name = std::filesystem::path(samples.source).filename().string();
  const std::string counts = std::to_string(samples.rssi_dbm.size()) + " samples, " +
                             std::to_string(spots.size()) + " spots";
  if (options.use_regular_grid_as_is) {
    if (auto grid = grid_as_is(spots, "grid survey " + name + " (" + counts + ")")) return grid;
  }
  Bounds b{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : spots.positions_mm) {
    b.min_x_mm = std::min(b.min_x_mm, p.x());
    b.min_y_mm = std::min(b.min_y_mm, p.y());
    b.max_x_mm = std::max(b.max_x_mm, p.x());
    b.max_y_mm = std::max(b.max_y_mm, p.y());
  }
  const GridGeometry g = GridGeometry::spanning(b, options.grid_step_mm);
  const SpotInterpolator interp(std::move(spots), options);
  std::vector<double> values(static_cast<std::size_t>(g.nx) * g.ny);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      values[static_cast<std::size_t>(iy) * g.nx + ix] = interp.estimate(g.node_mm(ix, iy));
    }
  }
  std::string description = "survey " + name + " (" + counts + "; " + method_name(options.method) +
                            " on a " + std::to_string(g.nx) + "x" + std::to_string(g.ny) + " grid)";
  return std::make_shared<GridField>(g, std::move(values), std::move(description));
}
}  // namespace

FieldPtr load_survey(const std::filesystem::path& file, const SurveyOptions& options) {
  return survey_field(read_survey_csv(file), options);
}

}  // namespace swarm::field

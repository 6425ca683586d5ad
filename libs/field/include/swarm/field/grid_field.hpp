#pragma once
// A field stored as values on a regular grid and evaluated by bilinear interpolation. Every field
// that has to be fast (surveys, synthetic maps) is one of these: rssi_dbm() is a clamp, two
// floors and four loads, with no allocation and no virtual call inside.
#include <cstddef>
#include <string>
#include <vector>

#include "swarm/field/field.hpp"

namespace swarm::field {

/// Node layout of a regular grid: node (ix, iy) sits at origin + (ix * step_x, iy * step_y).
struct GridGeometry {
  double origin_x_mm = 0.0;
  double origin_y_mm = 0.0;
  double step_x_mm = 1.0;
  double step_y_mm = 1.0;
  int nx = 0;  ///< nodes along x (>= 2)
  int ny = 0;  ///< nodes along y (>= 2)

  Bounds bounds() const {
    return {origin_x_mm, origin_y_mm, origin_x_mm + step_x_mm * (nx - 1),
            origin_y_mm + step_y_mm * (ny - 1)};
  }
  Eigen::Vector2d node_mm(int ix, int iy) const {
    return {origin_x_mm + step_x_mm * ix, origin_y_mm + step_y_mm * iy};
  }
  /// The grid with about `step_mm` spacing that spans `b` exactly (the step is shrunk so that the
  /// last node lands on the far edge).
  static GridGeometry spanning(const Bounds& b, double step_mm);
};

/// GridField's bilinear interpolation over plain values: a pointer to the nodes and the numbers
/// the arithmetic needs. GridField::interpolate() is this very code; a hot loop copies one into a
/// local so that all of it stays in registers (through the field object every call reloads the
/// geometry, about 40 % of the lookup's instructions in a Monte-Carlo run).
struct GridLookup {
  const double* values;  ///< row-major nodes, values[iy * nx + ix]
  double origin_x_mm, origin_y_mm;
  double inv_step_x, inv_step_y;  ///< 1 / step
  double max_fx, max_fy;          ///< nx - 1, ny - 1
  int nx;
  int last_ix, last_iy;  ///< nx - 2, ny - 2: the last cell, which owns the far edge

  double operator()(const Eigen::Vector2d& p_mm) const {
    double fx = (p_mm.x() - origin_x_mm) * inv_step_x;
    double fy = (p_mm.y() - origin_y_mm) * inv_step_y;
    // Clamp to the bounds: outside, the nearest boundary point's value; NaN goes to 0 (it fails
    // the first test). Two steps, each one maxsd/minsd with no branch; the same values as
    // fx > 0 ? min(fx, max_fx) : 0, since 0 < max_fx.
    fx = fx > 0.0 ? fx : 0.0;
    fy = fy > 0.0 ? fy : 0.0;
    fx = fx < max_fx ? fx : max_fx;
    fy = fy < max_fy ? fy : max_fy;
    int ix = static_cast<int>(fx);
    int iy = static_cast<int>(fy);
    // The last cell owns the far edge.
    if (ix > last_ix) ix = last_ix;
    if (iy > last_iy) iy = last_iy;
    const double tx = fx - ix;
    const double ty = fy - iy;
    const double* row0 = values + static_cast<std::ptrdiff_t>(iy) * nx + ix;
    const double* row1 = row0 + nx;
    const double bottom = row0[0] + tx * (row0[1] - row0[0]);
    const double top = row1[0] + tx * (row1[1] - row1[0]);
    return bottom + ty * (top - bottom);
  }
};

class GridField final : public Field {
 public:
  /// values are row-major: values[iy * nx + ix]. Throws InputError on a size mismatch, fewer than
  /// 2 nodes along an axis, a non-positive step or a non-finite value (`what` names the source).
  GridField(GridGeometry geometry, std::vector<double> values, std::string description);

  double rssi_dbm(const Eigen::Vector2d& p_mm) const override { return interpolate(p_mm); }
  Bounds bounds() const override { return bounds_; }
  double max_dbm() const override { return max_dbm_; }
  Eigen::Vector2d argmax_mm() const override { return argmax_mm_; }
  std::string describe() const override { return description_; }
  const ReadingNoise* reading_noise() const override { return noise_.get(); }
  /// Attaches the reading noise measured where the grid came from (a survey).
  void set_reading_noise(std::shared_ptr<const ReadingNoise> noise) { noise_ = std::move(noise); }

  /// The same as rssi_dbm() but not virtual, for callers that hold a GridField.
  double interpolate(const Eigen::Vector2d& p_mm) const { return lookup()(p_mm); }
  /// The interpolation as a small value (see GridLookup), valid while this field lives.
  GridLookup lookup() const {
    return {values_.data(), geo_.origin_x_mm, geo_.origin_y_mm, inv_step_x_, inv_step_y_,
            max_fx_,        max_fy_,          geo_.nx,          geo_.nx - 2, geo_.ny - 2};
  }

  const GridGeometry& geometry() const { return geo_; }
  const std::vector<double>& values() const { return values_; }
  double node_value(int ix, int iy) const {
    return values_[static_cast<std::size_t>(iy) * geo_.nx + ix];
  }

 private:
  GridGeometry geo_;
  std::vector<double> values_;
  std::string description_;
  Bounds bounds_;
  double inv_step_x_ = 1.0;
  double inv_step_y_ = 1.0;
  double max_fx_ = 0.0;
  double max_fy_ = 0.0;
  double max_dbm_ = 0.0;
  Eigen::Vector2d argmax_mm_ = Eigen::Vector2d::Zero();
  std::shared_ptr<const ReadingNoise> noise_;
};

}  // namespace swarm::field

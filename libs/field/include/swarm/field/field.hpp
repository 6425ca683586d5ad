#pragma once
// An RSSI field: signal strength (dBm) as a function of position (mm) on the floor.
// One interface for measured surveys, the theoretical decay profile of the paper's eq. (1) and
// synthetic "measured-like" maps, so the PSO experiment tool, the tests and the rssi service's
// sim backend sample exactly the same thing.
#include <Eigen/Core>
#include <memory>
#include <string>

namespace swarm::field {

/// Axis-aligned rectangle in mm.
struct Bounds {
  double min_x_mm = 0.0;
  double min_y_mm = 0.0;
  double max_x_mm = 0.0;
  double max_y_mm = 0.0;

  double width_mm() const { return max_x_mm - min_x_mm; }
  double height_mm() const { return max_y_mm - min_y_mm; }
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= min_x_mm && p.x() <= max_x_mm && p.y() >= min_y_mm && p.y() <= max_y_mm;
  }
};

class Field {
 public:
  virtual ~Field() = default;
  /// RSSI in dBm at p (mm). Defined everywhere: outside bounds() the value at the nearest point of
  /// the bounds is returned. Must be cheap (it is called millions of times per experiment) and
  /// thread-safe (const, no hidden mutable state).
  virtual double rssi_dbm(const Eigen::Vector2d& p_mm) const = 0;
  /// The region where the field is defined; the search space of a PSO run on it.
  virtual Bounds bounds() const = 0;
  /// The strongest value of the field (dBm) and where it is; the reference a search is scored on.
  virtual double max_dbm() const = 0;
  virtual Eigen::Vector2d argmax_mm() const = 0;
  /// One line for logs and recordings, e.g. "survey flat-ble-a1.csv (3945 samples, 812 spots)".
  virtual std::string describe() const = 0;
};

using FieldPtr = std::shared_ptr<const Field>;

}  // namespace swarm::field

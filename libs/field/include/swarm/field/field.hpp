#pragma once
// An RSSI field: signal strength (dBm) as a function of position (mm) on the floor.
// One interface for measured surveys, the theoretical decay profile of the paper's eq. (1) and
// synthetic "measured-like" maps, so the PSO experiment tool, the tests and the rssi service's
// sim backend sample exactly the same thing.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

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

/// How much two readings taken at the same spot differ, measured from a survey's repeated spots:
/// the pooled within-spot standard deviation and the residuals behind it (reading minus its
/// spot's mean, scaled by sqrt(n / (n - 1)) so that their spread is that standard deviation), which
/// the empirical sensor model draws from (heavier tails than a Gaussian).
struct ReadingNoise {
  double sd_db = 0.0;
  int spots = 0;     ///< spots with two or more readings
  int readings = 0;  ///< readings at those spots
  std::vector<double> residuals_db;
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
  /// The measured reading noise of a survey field; null for a field that is a model (the default
  /// map, eq. (1), synthetic maps): it has no repeated readings to tell.
  virtual const ReadingNoise* reading_noise() const { return nullptr; }
};

using FieldPtr = std::shared_ptr<const Field>;

/// A search's estimate of the source judged with the field as the truth: the field's value there
/// and the estimate's distance from the field's strongest spot.
struct EstimateJudgement {
  double field_dbm = 0.0;
  double error_mm = 0.0;
};
/// Where a search should end: the field's strongest spot, or on a floor with walls the strongest
/// spot robots can reach.
struct StrongestSpot {
  double dbm = 0.0;
  Eigen::Vector2d at_mm = Eigen::Vector2d::Zero();
};
inline StrongestSpot strongest_spot(const Field& f) { return {f.max_dbm(), f.argmax_mm()}; }

inline EstimateJudgement judge_estimate(const Field& truth, const StrongestSpot& strongest,
                                        const Eigen::Vector2d& estimate) {
  return {truth.rssi_dbm(estimate), (estimate - strongest.at_mm).norm()};
}
inline EstimateJudgement judge_estimate(const Field& truth, const Eigen::Vector2d& estimate) {
  return judge_estimate(truth, strongest_spot(truth), estimate);
}

}  // namespace swarm::field

#include "swarm/field/theoretical.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "swarm/core/error.hpp"

namespace swarm::field {
namespace {

class TheoreticalField final : public Field {
 public:
  explicit TheoreticalField(const TheoreticalParams& p) : p_(p) {}
  double rssi_dbm(const Eigen::Vector2d& q) const override {
    const Eigen::Vector2d c{std::clamp(q.x(), p_.bounds.min_x_mm, p_.bounds.max_x_mm),
                            std::clamp(q.y(), p_.bounds.min_y_mm, p_.bounds.max_y_mm)};
    return theoretical_dbm(p_, (c - p_.source_mm).norm());
  }
  Bounds bounds() const override { return p_.bounds; }
  double max_dbm() const override { return p_.source_dbm; }
  Eigen::Vector2d argmax_mm() const override { return p_.source_mm; }
  std::string describe() const override {
    std::ostringstream out;
    out << "theoretical eq.(1): " << p_.source_dbm << " dBm at (" << p_.source_mm.x() << ", "
        << p_.source_mm.y() << ") mm, alpha " << p_.alpha << ", " << p_.bounds.width_mm() << " x "
        << p_.bounds.height_mm() << " mm";
    return out.str();
  }

 private:
  TheoreticalParams p_;
};

}  // namespace

double theoretical_dbm(const TheoreticalParams& p, double d_mm) {
  return p.source_dbm - 10.0 * p.alpha * std::log10(1.0 + d_mm / p.distance_unit_mm);
}

FieldPtr make_theoretical(const TheoreticalParams& p) {
  const char* where = "theoretical field";
  if (!(p.bounds.width_mm() > 0.0) || !(p.bounds.height_mm() > 0.0)) {
    throw_input_error(where, "bounds", "must have positive width and height");
  }
  if (!p.bounds.contains(p.source_mm)) {
    throw_input_error(where, "source_mm", "must lie inside the bounds");
  }
  if (!(p.alpha > 0.0) || !std::isfinite(p.alpha)) {
    throw_input_error(where, "alpha", "must be positive", std::to_string(p.alpha));
  }
  if (!(p.distance_unit_mm > 0.0) || !std::isfinite(p.distance_unit_mm)) {
    throw_input_error(where, "distance_unit_mm", "must be positive",
                      std::to_string(p.distance_unit_mm));
  }
  if (!std::isfinite(p.source_dbm)) throw_input_error(where, "source_dbm", "must be finite");
  return std::make_shared<TheoreticalField>(p);
}

}  // namespace swarm::field

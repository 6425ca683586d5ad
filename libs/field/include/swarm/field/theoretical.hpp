#pragma once
// The paper's theoretical decay profile, eq. (1): P_A = c P / (1 + d)^alpha, in dBm:
//   rssi(d) = source_dbm - 10 * alpha * log10(1 + d / distance_unit_mm)
// where source_dbm = 10 log10(c P / 1 mW) is the reading at the source (d = 0) and d is measured in
// distance_unit_mm (metres by default, the unit the "1 +" of eq. (1) implies). Smooth and unimodal:
// the easy case PSO is compared against.
#include "swarm/field/field.hpp"

namespace swarm::field {

struct TheoreticalParams {
  Bounds bounds{0.0, 0.0, 5000.0, 5000.0};
  Eigen::Vector2d source_mm{2500.0, 2500.0};
  double source_dbm = -28.0;         ///< 10 log10(cP) in dBm
  double alpha = 2.0;                ///< decay exponent of eq. (1)
  double distance_unit_mm = 1000.0;  ///< unit of d in eq. (1)
};

/// Evaluated in closed form (exact, ~20 ns: one log10). Throws InputError on empty bounds, a source
/// outside them, alpha <= 0 or a non-positive unit.
FieldPtr make_theoretical(const TheoreticalParams& params);

/// The closed form itself, for tests and plots: dBm at distance d_mm from the source.
double theoretical_dbm(const TheoreticalParams& params, double d_mm);

}  // namespace swarm::field

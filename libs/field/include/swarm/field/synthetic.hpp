#pragma once
// Synthetic "measured-like" RSSI maps: what an XBee survey of a lab floor looks like (the paper's
// Fig. 1), generated from a seed. Per grid node:
//   rssi = source_dbm - 10 n log10(1 + d / reference_distance)     log-distance trend
//        + S(x, y)    shadowing: Gaussian, sigma shadowing_sigma_db, correlation length L_s
//        + F(x, y)    small-scale fading: Gaussian in dB, sigma fading_sigma_db, length L_f
// then rounded to whole dBm (XBee reports integer RSSI), every node farther than
// source_plateau_radius_mm from the source capped at source_dbm - source_margin_db, and the nodes
// within it set to source_dbm: the source area is the unique strongest region (one plateau). The
// field between nodes is bilinear (GridField), so a search's Gbest is continuous although the map's
// node values are integers. A correlation length is the distance at which the correlation has
// fallen to 1/e; the correlated fields are white noise convolved with a Gaussian kernel and scaled
// back to the stated sigma.
#include <cstdint>

#include "swarm/field/field.hpp"
#include "swarm/field/local_maxima.hpp"

namespace swarm::field {

struct SyntheticMapParams {
  Bounds bounds{0.0, 0.0, 5000.0, 5000.0};
  /// Snapped to the nearest grid node (the source is read at a node so it stays the maximum).
  Eigen::Vector2d source_mm{2500.0, 2500.0};
  double source_dbm = -28.0;
  double path_loss_exponent = 4.0;        ///< n of the log-distance trend
  double reference_distance_mm = 1000.0;  ///< d0 in 10 n log10(1 + d/d0)
  double shadowing_sigma_db = 2.0;
  double shadowing_correlation_mm = 500.0;
  double fading_sigma_db = 2.0;
  double fading_correlation_mm = 150.0;  ///< 0: independent per node
  double grid_step_mm = 50.0;
  bool quantize_to_whole_dbm = true;
  double source_margin_db = 1.0;  ///< every node off the source plateau at least this much below
  /// Nodes within this distance of the source all read source_dbm: the reading saturates near
  /// the source (in the paper's testbed the source hangs 20 cm above the floor, so within 150 mm
  /// of its foot point the trend falls by less than 1 dB, the XBee's resolution), and a swarm
  /// that reaches the source area gets exactly the source value (the paper's avgGbest 28.000).
  /// 0: the source is a single node.
  double source_plateau_radius_mm = 150.0;
  std::uint64_t seed = 1;
};

/// Throws InputError naming a bad parameter (empty bounds, source outside, negative sigma, ...).
FieldPtr make_synthetic(const SyntheticMapParams& params);

/// The parameters of default_map(): 5 m x 5 m, source in the centre at -28 dBm, the roughness
/// documented in docs/field.md, a fixed seed.
SyntheticMapParams default_map_params();
/// make_synthetic(default_map_params()), built once and shared (thread-safe).
FieldPtr default_map();

}  // namespace swarm::field

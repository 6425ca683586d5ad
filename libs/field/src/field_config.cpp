#include "swarm/field/field_config.hpp"

#include <algorithm>
#include <limits>

#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/field/theoretical.hpp"

namespace swarm::field {
namespace {

FieldPtr survey_from(const ConfigNode& n, const std::filesystem::path& base_dir) {
  n.reject_unknown_keys(
      {"type", "file", "grid_step_mm", "method", "neighbours", "kernel_sigma_mm", "idw_power"});
  SurveyOptions o;
  std::filesystem::path file = n.string("file", std::nullopt);
  if (file.is_relative()) file = base_dir / file;
  o.grid_step_mm = n.number("grid_step_mm", o.grid_step_mm, 1.0, 1000.0);
  const std::string method =
      n.string("method", "gaussian_kernel", {"gaussian_kernel", "idw", "nearest"});
  o.method = method == "idw"       ? Interpolation::kIdw
             : method == "nearest" ? Interpolation::kNearest
                                   : Interpolation::kGaussianKernel;
  o.neighbours = static_cast<int>(n.integer("neighbours", o.neighbours, 1, 256));
  o.kernel_sigma_mm = n.number("kernel_sigma_mm", o.kernel_sigma_mm, 1.0, 1e5);
  o.idw_power = n.number("idw_power", o.idw_power, 0.1, 10.0);
  return load_survey(file, o);
}

FieldPtr synthetic_from(const ConfigNode& n) {
  n.reject_unknown_keys({"type", "seed", "width_mm", "height_mm", "source_x_mm", "source_y_mm",
                         "source_dbm", "path_loss_exponent", "reference_distance_mm",
                         "shadowing_sigma_db", "shadowing_correlation_mm", "fading_sigma_db",
                         "fading_correlation_mm", "grid_step_mm", "quantize", "source_margin_db",
                         "source_plateau_radius_mm"});
  SyntheticMapParams p = default_map_params();
  p.seed = static_cast<std::uint64_t>(n.integer("seed", static_cast<std::int64_t>(p.seed), 0,
                                                std::numeric_limits<std::int64_t>::max()));
  p.bounds.max_x_mm = n.number("width_mm", p.bounds.width_mm(), 100.0, 1e6);
  p.bounds.max_y_mm = n.number("height_mm", p.bounds.height_mm(), 100.0, 1e6);
  p.source_mm.x() = n.number("source_x_mm", p.bounds.max_x_mm / 2, 0.0, p.bounds.max_x_mm);
  p.source_mm.y() = n.number("source_y_mm", p.bounds.max_y_mm / 2, 0.0, p.bounds.max_y_mm);
  p.source_dbm = n.number("source_dbm", p.source_dbm, -150.0, 30.0);
  p.path_loss_exponent = n.number("path_loss_exponent", p.path_loss_exponent, 0.0, 10.0);
  p.reference_distance_mm = n.number("reference_distance_mm", p.reference_distance_mm, 1.0, 1e6);
  p.shadowing_sigma_db = n.number("shadowing_sigma_db", p.shadowing_sigma_db, 0.0, 30.0);
  p.shadowing_correlation_mm =
      n.number("shadowing_correlation_mm", p.shadowing_correlation_mm, 0.0, 1e5);
  p.fading_sigma_db = n.number("fading_sigma_db", p.fading_sigma_db, 0.0, 30.0);
  p.fading_correlation_mm = n.number("fading_correlation_mm", p.fading_correlation_mm, 0.0, 1e5);
  p.grid_step_mm = n.number("grid_step_mm", p.grid_step_mm, 1.0, 1000.0);
  p.quantize_to_whole_dbm = n.boolean("quantize", p.quantize_to_whole_dbm);
  p.source_margin_db = n.number("source_margin_db", p.source_margin_db, 0.01, 100.0);
  p.source_plateau_radius_mm = n.number("source_plateau_radius_mm", p.source_plateau_radius_mm, 0.0,
                                        0.25 * std::min(p.bounds.max_x_mm, p.bounds.max_y_mm));
  return make_synthetic(p);
}

FieldPtr theoretical_from(const ConfigNode& n) {
  n.reject_unknown_keys({"type", "width_mm", "height_mm", "source_x_mm", "source_y_mm",
                         "source_dbm", "alpha", "distance_unit_mm"});
  TheoreticalParams p;
  p.bounds.max_x_mm = n.number("width_mm", p.bounds.width_mm(), 100.0, 1e6);
  p.bounds.max_y_mm = n.number("height_mm", p.bounds.height_mm(), 100.0, 1e6);
  p.source_mm.x() = n.number("source_x_mm", p.bounds.max_x_mm / 2, 0.0, p.bounds.max_x_mm);
  p.source_mm.y() = n.number("source_y_mm", p.bounds.max_y_mm / 2, 0.0, p.bounds.max_y_mm);
  p.source_dbm = n.number("source_dbm", p.source_dbm, -150.0, 30.0);
  p.alpha = n.number("alpha", p.alpha, 0.01, 10.0);
  p.distance_unit_mm = n.number("distance_unit_mm", p.distance_unit_mm, 1.0, 1e6);
  return make_theoretical(p);
}

}  // namespace

FieldPtr field_from_config(const ConfigNode& node, const std::filesystem::path& base_dir) {
  if (!node.is_object()) node.fail("", "a field must be a JSON object with a \"type\"");
  const std::string type =
      node.string("type", std::nullopt, {"default", "survey", "synthetic", "theoretical"});
  if (type == "default") {
    node.reject_unknown_keys({"type"});
    return default_map();
  }
  if (type == "survey") return survey_from(node, base_dir);
  if (type == "synthetic") return synthetic_from(node);
  return theoretical_from(node);
}

}  // namespace swarm::field

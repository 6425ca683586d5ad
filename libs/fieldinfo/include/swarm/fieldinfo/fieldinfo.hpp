#pragma once
// The logic of swarm-fieldinfo: open a field by name, summarize it, draw it, cross-validate a
// survey's interpolation.
#include <filesystem>
#include <string>

#include "swarm/field/field.hpp"

namespace swarm::fieldinfo {

/// "default" (the default synthetic map), "theoretical" (eq. (1) with default parameters), a
/// .json file holding one field object (swarm::field::field_from_config, paths relative to the
/// file), or a survey CSV. Bad input is an InputError.
field::FieldPtr open_field(const std::string& spec);

/// Several lines: description, bounds, max and argmax, local maxima count at step_mm and the
/// strongest few of them, mean value on the edges.
std::string summary(const field::Field& f, double step_mm);

/// The field as an SVG heatmap (dBm colour bar, mm axes), the argmax as a star and, with
/// mark_maxima, every other local maximum as a small white dot.
std::string render_svg(const field::Field& f, const std::string& title, double step_mm,
                       bool mark_maxima);

/// Leave-one-out (and leave-a-250-mm-disc-out) RMSE/MAE of the three survey interpolators, one
/// line each, for a survey CSV.
std::string cross_validation_report(const std::filesystem::path& survey_csv);

}  // namespace swarm::fieldinfo

// swarm-fieldinfo: summarize an RSSI field, draw it, export it as a grid CSV.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>

#include "swarm/core/error.hpp"
#include "swarm/field/grid_csv.hpp"
#include "swarm/fieldinfo/fieldinfo.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Summarize an RSSI field (bounds, maximum, local maxima), draw it as SVG, write it as a grid "
      "CSV."};
  std::string spec = "default";
  std::string svg_file, csv_file, title;
  double step_mm = 50.0;
  bool mark_maxima = false, loo = false;
  app.add_option("field", spec, "'default', 'theoretical', a field .json or a survey .csv")
      ->capture_default_str();
  app.add_option("--step", step_mm, "grid spacing (mm) for maxima, picture and CSV")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--svg", svg_file, "write the field as an SVG heatmap to this file");
  app.add_option("--title", title, "title of the SVG picture (default: the field's description)");
  app.add_flag("--mark-maxima", mark_maxima, "mark every local maximum in the picture");
  app.add_option("--csv", csv_file, "write the field as a regular-grid survey CSV to this file");
  app.add_flag("--loo", loo,
               "print the survey interpolators' cross-validation error (survey CSV only)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (loo) {
      std::fputs(swarm::fieldinfo::cross_validation_report(spec).c_str(), stdout);
      return 0;
    }
    const auto field = swarm::fieldinfo::open_field(spec);
    std::fputs(swarm::fieldinfo::summary(*field, step_mm).c_str(), stdout);
    if (!svg_file.empty()) {
      std::ofstream out(svg_file, std::ios::binary | std::ios::trunc);
      out << swarm::fieldinfo::render_svg(*field, title.empty() ? field->describe() : title,
                                          step_mm, mark_maxima);
      if (!out) swarm::throw_input_error(svg_file, "", "cannot be written");
    }
    if (!csv_file.empty()) swarm::field::write_grid_csv(*field, csv_file, step_mm);
  } catch (const swarm::InputError& e) {
    std::fprintf(stderr, "swarm-fieldinfo: error: %s\n", e.what());
    return swarm::kExitBadInput;
  }
  return 0;
}

#include "swarm/fieldinfo/fieldinfo.hpp"

#include <cstdio>
#include <sstream>

#include "swarm/core/config.hpp"
#include "swarm/field/field_config.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/field/theoretical.hpp"
#include "swarm/plot/svg.hpp"

namespace swarm::fieldinfo {

field::FieldPtr open_field(const std::string& spec) {
  if (spec == "default") return field::default_map();
  if (spec == "theoretical") return field::make_theoretical({});
  const std::filesystem::path path(spec);
  if (path.extension() == ".json") {
    return field::field_from_config(ConfigNode::load_file(path), path.parent_path());
  }
  return field::load_survey(path);
}

namespace {
std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}
}  // namespace

std::string summary(const field::Field& f, double step_mm) {
  const field::Bounds b = f.bounds();
  std::ostringstream out;
  out << f.describe() << "\n";
  out << fmt("bounds: x %.1f .. %.1f mm, y %.1f .. %.1f mm\n", b.min_x_mm, b.max_x_mm, b.min_y_mm,
             b.max_y_mm);
  out << fmt("max: %.2f dBm at (%.1f, %.1f) mm\n", f.max_dbm(), f.argmax_mm().x(),
             f.argmax_mm().y());
  // What sensor.noise_db "auto" takes: how much two readings at one spot differ.
  if (const field::ReadingNoise* noise = f.reading_noise()) {
    out << fmt("reading noise: %.2f dB (", noise->sd_db) << noise->spots
        << " spots with repeated readings, " << noise->readings << " readings)\n";
  }
  const auto maxima = field::find_local_maxima(f, step_mm);
  out << "local maxima (" << step_mm << " mm grid): " << maxima.size() << "; strongest:";
  for (std::size_t i = 0; i < maxima.size() && i < 8; ++i) {
    out << fmt(" %.0f@(%.0f,%.0f)", maxima[i].value_dbm, maxima[i].position_mm.x(),
               maxima[i].position_mm.y());
  }
  const field::GridGeometry g = field::GridGeometry::spanning(b, step_mm);
  double edge = 0.0;
  int n = 0;
  for (int ix = 0; ix < g.nx; ++ix) {
    edge += f.rssi_dbm(g.node_mm(ix, 0)) + f.rssi_dbm(g.node_mm(ix, g.ny - 1));
    n += 2;
  }
  for (int iy = 1; iy + 1 < g.ny; ++iy) {
    edge += f.rssi_dbm(g.node_mm(0, iy)) + f.rssi_dbm(g.node_mm(g.nx - 1, iy));
    n += 2;
  }
  out << fmt("\nmean on the edges: %.1f dBm\n", edge / n);
  return out.str();
}

std::string render_svg(const field::Field& f, const std::string& title, double step_mm,
                       bool mark_maxima) {
  const field::Bounds b = f.bounds();
  plot::MapPlot map(b.min_x_mm, b.min_y_mm, b.max_x_mm, b.max_y_mm, {560.0, title, "RSSI (dBm)"});
  map.heatmap(plot::sample_grid([&](const Eigen::Vector2d& p) { return f.rssi_dbm(p); }, b.min_x_mm,
                                b.min_y_mm, b.max_x_mm, b.max_y_mm, step_mm));
  if (mark_maxima) {
    const auto maxima = field::find_local_maxima(f, step_mm);
    for (std::size_t i = 1; i < maxima.size(); ++i) {
      map.point(maxima[i].position_mm, {255, 255, 255}, 2.5, i == 1 ? "local maximum" : "");
    }
  }
  map.star(f.argmax_mm(), "maximum " + plot::number_text(f.max_dbm(), 1) + " dBm");
  return map.svg();
}

std::string cross_validation_report(const std::filesystem::path& survey_csv) {
  const auto spots = field::average_repeats(field::read_survey_csv(survey_csv));
  field::SurveyOptions kernel;
  field::SurveyOptions idw;
  idw.method = field::Interpolation::kIdw;
  idw.neighbours = 8;
  field::SurveyOptions nearest;
  nearest.method = field::Interpolation::kNearest;
  const std::pair<const char*, field::SurveyOptions> methods[] = {
      {"gaussian_kernel k=16 sigma=150mm", kernel}, {"idw k=8 p=2", idw}, {"nearest", nearest}};
  std::ostringstream out;
  out << survey_csv.filename().string() << ": " << spots.size() << " spots\n";
  for (double radius : {0.0, 250.0}) {
    for (const auto& [name, options] : methods) {
      const auto e = field::leave_one_out_error(spots, options, radius);
      char buf[200];
      std::snprintf(buf, sizeof buf, "  exclusion %3.0f mm  %-34s RMSE %.2f dB  MAE %.2f dB\n",
                    radius, name, e.rmse_db, e.mae_db);
      out << buf;
    }
  }
  return out.str();
}

}  // namespace swarm::fieldinfo

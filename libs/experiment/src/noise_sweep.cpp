#include "swarm/experiment/noise_sweep.hpp"

#include <cstdio>
#include <ostream>

#include "swarm/plot/svg.hpp"

namespace swarm::experiment {

void print_sweep_table(std::ostream& out, const std::vector<SweepSeries>& series,
                       double tolerance_db) {
  if (series.empty()) return;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "Noise sweep: runs whose estimate lies where the true field is within %.2g dB of "
                "its maximum (estimate's mean distance from the strongest spot, mm)\n",
                tolerance_db);
  out << buf;
  std::string header;
  std::snprintf(buf, sizeof buf, "%4s  %-36s", "set", "parameters");
  header = buf;
  for (const double db : series.front().noise_db) {
    std::snprintf(buf, sizeof buf, " %15s", (plot::number_text(db, 2) + " dB").c_str());
    header += buf;
  }
  out << header << "\n" << std::string(header.size(), '-') << "\n";
  for (const auto& s : series) {
    std::string label = s.label.size() > 36 ? s.label.substr(0, 33) + "..." : s.label;
    std::snprintf(buf, sizeof buf, "%4d  %-36s", s.set_id, label.c_str());
    out << buf;
    for (const auto& m : s.summary) {
      std::snprintf(buf, sizeof buf, " %6.1f%% (%5.0f)", 100.0 * m.success_rate,
                    m.avg_estimate_error_mm);
      out << buf;
    }
    out << "\n";
  }
  out << "\n";
}

void save_sweep_svg(const std::vector<SweepSeries>& series, const std::string& title,
                    const std::filesystem::path& file) {
  plot::LineChart chart(title, "noise per reading (dB, standard deviation)",
                        "runs judged a success by the true field (%)", 900.0, 460.0);
  for (const auto& s : series) {
    std::vector<double> percent;
    for (const auto& m : s.summary) percent.push_back(100.0 * m.success_rate);
    chart.add_series("set " + std::to_string(s.set_id) + ": " + s.label, s.noise_db, percent);
  }
  chart.save(file);
}

}  // namespace swarm::experiment

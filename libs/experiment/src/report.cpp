#include "swarm/experiment/report.hpp"

#include <cstdarg>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>

#include "swarm/map/map_file.hpp"

namespace swarm::experiment {
namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

}  // namespace

void print_table(std::ostream& out, const FileOutcome& outcome) {
  const ExperimentFile& file = *outcome.file;
  bool any_paper = false, any_sensor = false;
  for (const auto& s : outcome.sets) {
    any_paper = any_paper || s.set->paper.has_value();
    any_sensor = any_sensor || s.set->sensor != nullptr;
  }
  out << file.title << "  [" << file.path.string() << "]\n";
  out << "field: " << file.field->describe() << " (max " << format("%.2f", file.field->max_dbm())
      << " dBm)\n";
  if (file.obstacles && file.obstacles->floor()) {
    out << "floor: " << file.obstacles->floor()->yaml_path.string() << " ("
        << file.obstacles->floor()->digest << ")\n";
    for (const auto& s : outcome.sets) {
      if (!s.set->strongest) continue;
      // Every set of a file keeps the same clearance, so they share the spot: print it once.
      out << format("judged at the strongest reachable spot: %.2f dBm at (%.0f, %.0f) mm\n",
                    s.set->strongest->dbm, s.set->strongest->at_mm.x(),
                    s.set->strongest->at_mm.y());
      break;
    }
  }
  for (const auto& s : outcome.sets) {
    if (s.set->sensor == nullptr) continue;
    out << "sensor of set " << s.set->id << ": " << sensor::describe(s.set->sensor->config())
        << format(" (%.2f dB a reading)", s.set->sensor->noise_db()) << "\n";
  }
  // success: the true field at the estimate within the tolerance of the maximum; Gb-ok: the
  // paper's criterion on Gbest (the best reading); estErr: the estimate's distance from the
  // strongest spot.
  std::string header =
      format("%4s  %-44s %6s %9s %9s %7s %10s %8s %7s %7s", "set", "parameters", "runs", "avgGbest",
             "stdGbest", "avgI", "avgTotalD", "success", "Gb-ok", "estErr");
  if (any_sensor) header += format(" %9s %8s", "readings", "sim s");
  header += format(" %8s", "seconds");
  if (any_paper) {
    header += format("  | %9s %9s %7s %10s", "paper:Gb", "stdGb", "avgI", "avgTotalD");
  }
  out << header << "\n" << std::string(header.size(), '-') << "\n";
  for (const auto& s : outcome.sets) {
    const SetSummary& m = s.summary;
    std::string label = s.set->label;
    if (label.size() > 44) label = label.substr(0, 41) + "...";
    out << format("%4d  %-44s %6d %9.4f %9.4f %7.3f %10.0f %7.1f%% %6.1f%% %7.0f", s.set->id,
                  label.c_str(), m.runs, m.avg_gbest_db, m.std_gbest_db, m.avg_iterations,
                  m.avg_total_distance_mm, 100.0 * m.success_rate, 100.0 * m.gbest_success_rate,
                  m.avg_estimate_error_mm);
    if (any_sensor) {
      out << (m.avg_readings >= 0 ? format(" %9.1f %8.1f", m.avg_readings, m.avg_duration_s)
                                  : format(" %9s %8s", "-", "-"));
    }
    out << format(" %8.3f", m.seconds);
    if (s.set->paper) {
      const PaperRow& p = *s.set->paper;
      out << format("  | %9.4f %9.4g %7.3f %10.0f", p.avg_gbest, p.std_gbest, p.avg_iterations,
                    p.avg_total_distance_mm);
    }
    out << "\n";
  }
  out << "\n";
}

nlohmann::json to_json(const SetOutcome& outcome) {
  const SetSummary& m = outcome.summary;
  nlohmann::json out = {{"set", outcome.set->id},
                        {"runs", m.runs},
                        {"avg_gbest", m.avg_gbest_db},
                        {"std_gbest", m.std_gbest_db},
                        {"avg_iterations", m.avg_iterations},
                        {"avg_total_distance_mm", m.avg_total_distance_mm},
                        {"success_rate", m.success_rate},
                        {"gbest_success_rate", m.gbest_success_rate},
                        {"avg_estimate_error_mm", m.avg_estimate_error_mm},
                        {"seconds", m.seconds}};
  // Measured with a sensor model only (null without: the paper's sets read the field exactly).
  out["avg_readings"] = m.avg_readings >= 0 ? nlohmann::json(m.avg_readings) : nlohmann::json();
  out["avg_duration_s"] =
      m.avg_duration_s >= 0 ? nlohmann::json(m.avg_duration_s) : nlohmann::json();
  if (outcome.set->sensor) out["noise_db"] = outcome.set->sensor->noise_db();
  // Only sets with obstacles carry it, so obstacle-free output is unchanged.
  if (outcome.set->planning) out["obstacle_strategy"] = outcome.set->obstacle_strategy;
  if (const auto& best = outcome.set->strongest) {
    out["strongest_reachable"] = {
        {"dbm", best->dbm}, {"x_mm", best->at_mm.x()}, {"y_mm", best->at_mm.y()}};
  }
  return out;
}

nlohmann::json to_json(const std::vector<FileOutcome>& outcomes) {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& f : outcomes) {
    for (const auto& s : f.sets) all.push_back(to_json(s));
  }
  return all;
}

}  // namespace swarm::experiment

#include "swarm/recorder/export_survey.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/dds/topics.hpp"
#include "swarm/recording/recording.hpp"

namespace swarm::recorder {
namespace {

struct Sample {
  double x_mm, y_mm, rssi_dbm;
};

// The run's field, as the launcher recorded it in the run's configuration ("" when unknown).
std::string field_of(const swarm::recording::RunRow& run) {
  if (run.config_json.empty()) return "";
  const auto j = nlohmann::json::parse(run.config_json, nullptr, false);
  if (j.is_discarded() || !j.contains("resolved_world")) return "";
  const auto& world = j["resolved_world"];
  if (!world.is_object() || !world.contains("field")) return "";
  return world["field"].dump();
}

std::string choose_run(const swarm::recording::Recording& rec, const ExportOptions& options) {
  if (!options.run_id.empty()) return options.run_id;
  const auto runs = rec.runs();
  if (runs.size() > 1) {
    throw_input_error(options.recording.string(), "--run",
                      "holds " + std::to_string(runs.size()) + " runs; name one");
  }
  return runs.empty() ? "" : runs.front().run_id;
}

}  // namespace

std::int64_t export_survey(const ExportOptions& options) {
  if (options.out.empty()) throw_input_error("-o", "", "--format survey needs an output file");
  swarm::recording::Recording rec(options.recording, swarm::recording::Recording::Mode::kReadOnly);
  const std::string run_id = choose_run(rec, options);
  const swarm::dds::TopicSpec* rssi = &swarm::dds::topics::kRssi;
  std::vector<Sample> samples;
  std::set<std::string> sources;
  rec.for_each_message(run_id, {rssi->name}, [&](const swarm::recording::MessageRow& r) {
    const auto j = nlohmann::json::parse(r.payload_json, nullptr, false);
    if (j.is_discarded()) return;
    const double x = j["position"].value("x_mm", NAN), y = j["position"].value("y_mm", NAN);
    const double v = j.value("rssi_dbm", NAN);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(v)) return;
    samples.push_back({x, y, v});
    sources.insert(j.value("source", ""));
  });
  if (samples.empty()) {
    throw_input_error(options.recording.string(), run_id.empty() ? "rssi" : "run " + run_id,
                      "has no RSSI samples (topic " + std::string(rssi->name) + ")");
  }
  std::string field;
  for (const auto& run : rec.runs()) {
    if (run.run_id == run_id) field = field_of(run);
  }
  std::ofstream out(options.out);
  if (!out) throw_input_error(options.out.string(), "", "cannot be written");
  out << "# RSSI samples of run " << run_id << " from " << options.recording.filename().string()
      << " (swarm-recorder export --format survey), one row per sample.\n";
  std::string names;
  for (const auto& s : sources) names += (names.empty() ? "" : ", ") + s;
  out << "# Source: rssi backend " << names;
  if (!field.empty()) out << "; field " << field;
  out << ".\nx_mm,y_mm,rssi_dbm\n";
  out.precision(17);
  for (const auto& s : samples) out << s.x_mm << ',' << s.y_mm << ',' << s.rssi_dbm << '\n';
  if (!out) throw std::runtime_error("cannot write " + options.out.string());
  return static_cast<std::int64_t>(samples.size());
}

}  // namespace swarm::recorder

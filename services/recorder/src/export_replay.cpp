#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "swarm/core/error.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/recorder/export_survey.hpp"
#include "swarm/recorder/recorder.hpp"
#include "swarm/recording/recording.hpp"

namespace swarm::recorder {
namespace {

std::string csv_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<std::string> full_topic_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    const auto* spec = swarm::dds::find_topic(n);
    if (!spec) throw_input_error("--topic", "", "unknown topic", n);
    out.push_back(spec->name);
  }
  return out;
}

}  // namespace

std::int64_t export_run(const ExportOptions& options) {
  if (options.format == "mcap") return export_mcap(options);
  if (options.format == "survey") return export_survey(options);
  if (options.format != "json" && options.format != "csv") {
    throw_input_error("--format", "", "must be json, csv, mcap or survey", options.format);
  }
  swarm::recording::Recording recording(options.recording,
                                        swarm::recording::Recording::Mode::kReadOnly);
  const auto topics = full_topic_names(options.topics);
  std::ofstream file;
  if (!options.out.empty()) {
    file.open(options.out);
    if (!file) throw_input_error(options.out.string(), "", "cannot be written");
  }
  std::ostream& out = options.out.empty() ? std::cout : file;
  if (options.format == "csv") {
    out << "id,topic,run_id,robot_id,source_stamp_ns,receive_stamp_ns,payload_json\n";
  }
  std::int64_t n = 0;
  recording.for_each_message(options.run_id, topics, [&](const swarm::recording::MessageRow& r) {
    ++n;
    if (options.format == "csv") {
      out << r.id << ',' << r.topic << ',' << r.run_id << ','
          << (r.robot_id ? std::to_string(*r.robot_id) : "") << ',' << r.source_stamp_ns << ','
          << r.receive_stamp_ns << ',' << csv_quote(r.payload_json) << '\n';
    } else {
      nlohmann::json j{{"id", r.id},
                       {"topic", r.topic},
                       {"run_id", r.run_id},
                       {"source_stamp_ns", r.source_stamp_ns},
                       {"receive_stamp_ns", r.receive_stamp_ns},
                       {"data", nlohmann::json::parse(r.payload_json)}};
      if (r.robot_id) j["robot_id"] = *r.robot_id;
      out << j.dump() << '\n';
    }
  });
  return n;
}

std::int64_t replay(const ReplayOptions& options, const swarm::service::CommonOptions& common) {
  if (options.speed < 0)
    throw_input_error("--speed", "", "must be >= 0", std::to_string(options.speed));
  swarm::recording::Recording recording(options.recording,
                                        swarm::recording::Recording::Mode::kReadOnly);
  const auto topics = full_topic_names(options.topics);
  std::vector<swarm::recording::MessageRow> rows;
  recording.for_each_message(options.run_id, topics,
                             [&](const swarm::recording::MessageRow& r) { rows.push_back(r); });
  if (rows.empty()) {
    spdlog::warn("nothing to replay in {}", options.recording.string());
    return 0;
  }
  swarm::dds::Participant participant(
      swarm::service::participant_options(common, 0, "swarm-recorder-replay"));
  std::map<std::string, std::unique_ptr<swarm::dds::DynamicWriter>> writers;
  for (const auto& r : rows) {
    if (writers.count(r.topic)) continue;
    const auto* spec = swarm::dds::find_topic(r.topic);
    if (!spec) continue;  // a topic this build does not know: skipped, reported below
    writers[r.topic] = std::make_unique<swarm::dds::DynamicWriter>(participant, *spec);
  }
  // Give subscribers a moment to match, or the first samples of volatile topics are lost.
  swarm::dds::wait_until(
      [&] {
        for (const auto& [t, w] : writers) {
          if (w->matched() == 0) return false;
        }
        return true;
      },
      std::chrono::milliseconds(static_cast<int>(options.wait_for_subscribers_s * 1000)));

  std::int64_t written = 0, skipped = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t t0 = rows.front().receive_stamp_ns;
  for (const auto& r : rows) {
    if (swarm::Shutdown::requested()) break;
    if (options.speed > 0) {
      const auto due = start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                   static_cast<double>(r.receive_stamp_ns - t0) / options.speed));
      std::this_thread::sleep_until(due);
    }
    auto it = writers.find(r.topic);
    if (it == writers.end() || !it->second->write_cdr(r.payload_cdr)) {
      ++skipped;
      continue;
    }
    ++written;
  }
  if (skipped) spdlog::warn("replay: {} message(s) could not be replayed", skipped);
  // Let reliable writers deliver what is still in flight before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return written;
}

}  // namespace swarm::recorder

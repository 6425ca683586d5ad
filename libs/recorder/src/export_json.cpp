#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>

#include "swarm/core/error.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/raw_reader.hpp"
#include "swarm/recorder/export.hpp"
#include "swarm/recorder/export_survey.hpp"
#include "swarm/recorder/topic_names.hpp"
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

}  // namespace

std::vector<std::string> full_topic_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    const auto* spec = swarm::dds::find_topic(n);
    if (!spec) throw_input_error("--topic", "", "unknown topic", n);
    out.push_back(spec->name);
  }
  return out;
}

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
      out << swarm::dds::json_line(j) << '\n';
    }
  });
  return n;
}

}  // namespace swarm::recorder

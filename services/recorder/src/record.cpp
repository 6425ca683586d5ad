#include <deque>
#include <memory>
#include <mutex>

#include <spdlog/spdlog.h>

#include "swarm/core/shutdown.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/recorder/recorder.hpp"
#include "swarm/recording/recording.hpp"
#include "swarm/service/health.hpp"

namespace swarm::recorder {
namespace {

/// Samples arrive on DDS threads; the SQLite file is written by the main loop only.
class Inbox {
 public:
  void push(swarm::recording::MessageRow row) {
    std::lock_guard<std::mutex> lock(mutex_);
    rows_.push_back(std::move(row));
  }
  std::vector<swarm::recording::MessageRow> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<swarm::recording::MessageRow> out;
    out.swap(rows_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<swarm::recording::MessageRow> rows_;
};

swarm::recording::MessageRow to_row(const swarm::dds::DynamicSample& s, const char* type_name) {
  swarm::recording::MessageRow row;
  row.topic = *s.topic;
  row.type_name = type_name;
  const auto& j = s.json;
  if (auto h = j.find("header"); h != j.end() && h->is_object()) {
    row.run_id = h->value("run_id", "");
  }
  if (auto id = j.find("robot_id"); id != j.end() && id->is_number_integer()) {
    row.robot_id = id->get<std::int64_t>();
  }
  row.source_stamp_ns = s.source_stamp_ns;
  row.receive_stamp_ns = s.receive_stamp_ns;
  row.writer_guid = s.writer_guid;
  row.payload_json = j.dump();
  row.payload_cdr = s.cdr;
  return row;
}

}  // namespace

RecordSummary record(const RecorderConfig& config, const swarm::service::CommonOptions& options) {
  auto log = spdlog::default_logger();
  std::string run_id = swarm::service::resolve_run_id(options, config.run_id);
  if (run_id.empty()) run_id = swarm::service::make_run_id("rec");
  std::filesystem::path file = config.output;
  if (file.empty()) {
    std::filesystem::create_directories("recordings");
    file = std::filesystem::path("recordings") / (run_id + ".sqlite");
  }

  auto po = swarm::service::participant_options(options, config.domain, "swarm-recorder");
  swarm::dds::Participant participant(po);

  // The file is created only once DDS is up, so a bad start leaves nothing behind.
  swarm::recording::Recording recording(file, swarm::recording::Recording::Mode::Create);
  swarm::recording::RunRow run;
  run.run_id = run_id;
  run.started_ns = swarm::service::wall_ns();
  run.software_version = swarm::service::software_version();
  run.git_commit = swarm::service::git_revision();
  recording.upsert_run(run);

  Inbox inbox;
  std::vector<std::unique_ptr<swarm::dds::DynamicReader>> readers;
  for (const auto& spec : swarm::dds::all_topics()) {
    if (!config.topics.empty()) {
      bool wanted = false;
      for (const auto& t : config.topics) wanted = wanted || t == spec.name;
      if (!wanted) continue;
    }
    const char* type_name = spec.type_name;
    readers.push_back(std::make_unique<swarm::dds::DynamicReader>(
        participant, spec, [&inbox, type_name](const swarm::dds::DynamicSample& s) {
          inbox.push(to_row(s, type_name));
        }));
    recording.topic_id(spec.name, spec.type_name);
  }
  // The recorder reads rt/swarm/health dynamically; its own health goes out through a participant
  // of its own, since one participant holds one type support per topic.
  po.name = "swarm-recorder-health";
  swarm::dds::Participant health_participant(po);
  swarm::service::HealthReporter health(health_participant, "recorder", "", run_id);
  log->info("recording {} topic(s) on domain {} into {}", readers.size(), po.domain_id,
            file.string());
  health.set(swarm::service::HealthLevel::Ok, "recording to " + file.string());

  auto flush = [&] {
    auto rows = inbox.take();
    for (const auto& row : rows) {
      // Provenance published by the launcher goes into the runs table as well.
      if (row.topic == swarm::dds::topics::kRunConfig.name) {
        auto j = nlohmann::json::parse(row.payload_json);
        swarm::recording::RunRow r;
        r.run_id = row.run_id;
        r.started_ns = j["header"].value("stamp_ns", std::int64_t{0});
        r.seed = j.value("seed", std::uint64_t{0});
        r.software_version = j.value("software_version", "");
        r.git_commit = j.value("git_commit", "");
        r.host = j.value("host", "");
        r.config_json = j.value("config_json", "");
        recording.upsert_run(r);
      }
    }
    recording.insert(rows);
    health.count_in(rows.size());
  };

  swarm::Deadline deadline(options.duration_s);
  const auto batch = std::chrono::milliseconds(config.batch_ms);
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    swarm::Shutdown::wait_for(deadline.remaining(batch));
    flush();
  }
  readers.clear();  // no more samples after this point
  flush();
  recording.end_run(run_id, swarm::service::wall_ns());
  RecordSummary summary{file, recording.counts_by_topic()};
  std::int64_t total = 0;
  for (const auto& [topic, n] : summary.counts) total += n;
  log->info("stopped: {} message(s) in {}", total, file.string());
  return summary;
}

}  // namespace swarm::recorder
